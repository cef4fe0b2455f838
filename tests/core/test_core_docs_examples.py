"""The user guide's and the README's sessions are real: each `$ cemrs ...` block prints what it shows."""

from __future__ import annotations

import shlex
from pathlib import Path

import pytest
from conftest import ROOT, run_cli


def sessions(path: Path) -> list[tuple[str, list[str]]]:
    """(command, expected output lines) for every fenced block that starts with `$ cemrs`."""
    out: list[tuple[str, list[str]]] = []
    blocks = path.read_text().split("```")
    for block in blocks[1::2]:
        lines = block.strip("\n").splitlines()
        if lines and lines[0].startswith("$ cemrs "):
            out.append((lines[0][2:], [ln for ln in lines[1:] if ln.strip() and ln.strip() != "..."]))
    return out


GUIDE = sessions(ROOT / "docs" / "user-guide.md") + sessions(ROOT / "README.md")


def test_the_guide_has_sessions() -> None:
    assert len(GUIDE) >= 4


@pytest.mark.parametrize("command,expected", GUIDE, ids=[c for c, _ in GUIDE])
def test_guide_session_prints_what_the_guide_shows(command: str, expected: list[str]) -> None:
    result = run_cli(*shlex.split(command)[1:])
    assert result.returncode == 0, result.stderr
    printed = result.stdout.splitlines()
    for line in expected:
        assert line in printed, f"{command!r} no longer prints {line!r}"
