"""The user guide's and the README's sessions are real: each `$ cemrs ...` block prints what it shows."""

from __future__ import annotations

import shlex
from pathlib import Path

import pytest
from conftest import ROOT, run_cli


def sessions(path: Path) -> list[tuple[str, list[str]]]:
    """(command, expected output lines) for every fenced block that starts with `$ cemrs`;
    a line ``...`` stands for lines left out."""
    out: list[tuple[str, list[str]]] = []
    blocks = path.read_text().split("```")
    for block in blocks[1::2]:
        lines = block.strip("\n").splitlines()
        if lines and lines[0].startswith("$ cemrs "):
            out.append((lines[0][2:], [ln.strip() if ln.strip() == "..." else ln for ln in lines[1:] if ln.strip()]))
    return out


GUIDE = sessions(ROOT / "docs" / "user-guide.md") + sessions(ROOT / "README.md")


def test_the_guide_has_sessions() -> None:
    assert len(GUIDE) >= 4


@pytest.mark.parametrize("command,expected", GUIDE, ids=[c for c, _ in GUIDE])
def test_guide_session_prints_what_the_guide_shows(command: str, expected: list[str]) -> None:
    result = run_cli(*shlex.split(command)[1:])
    assert result.returncode == 0, result.stderr
    printed = [ln for ln in result.stdout.splitlines() if ln.strip()]
    at = 0  # every line, in order, unless a "..." line says some are left out
    gap = False
    for line in expected:
        if line == "...":
            gap = True
            continue
        found = printed.index(line, at) if line in printed[at:] else -1
        assert found >= 0, f"{command!r} no longer prints {line!r} (after what the block shows before it)"
        assert gap or found == at, f"{command!r} prints {printed[at]!r} before {line!r}: mark left-out lines with ..."
        at, gap = found + 1, False
    assert gap or at == len(printed), f"{command!r} prints {printed[at]!r} after what it shows: end with ..."
