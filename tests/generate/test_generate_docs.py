"""docs/generate.md is real: its session prints what it shows, its Python runs, and its table
of families is the registry's."""

from __future__ import annotations

import re
import shlex

from conftest import ROOT, run_cli

from cemrs_core.app import FAMILIES

PAGE = (ROOT / "docs" / "generate.md").read_text(encoding="utf-8")


def blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", PAGE, flags=re.S)


def test_the_session_prints_what_the_page_shows(tmp_path) -> None:
    [session] = blocks("console")
    commands = [line[2:] for line in session.splitlines() if line.startswith("$ ")]
    shown = [line for line in session.splitlines() if line.startswith("cemrs: ") or line == "..."]
    printed: list[str] = []
    for command in commands:
        r = run_cli(*shlex.split(command)[1:], cwd=tmp_path)
        assert r.returncode == 0, r.stderr
        printed += r.stderr.splitlines()
    head, tail = shown[:shown.index("...")], shown[shown.index("...") + 1:]
    assert printed[:len(head)] == head and printed[-len(tail):] == tail


def test_the_python_example_runs_and_its_comments_hold(tmp_path, monkeypatch) -> None:
    [code] = blocks("python")
    monkeypatch.chdir(tmp_path)
    scope: dict[str, object] = {}
    exec(compile(code, "docs/generate.md", "exec"), scope)  # noqa: S102 - the page's own example
    assert scope["d"].name == "chains-10x20-seed3"  # type: ignore[attr-defined]
    assert sorted(p.name for p in (tmp_path / "out" / "maps").iterdir()) == ["grid-4x7-seed0.pgm",
                                                                            "grid-4x7-seed0.yaml"]
    assert "grid: maps/grid-4x7-seed0.yaml" in (tmp_path / "out" / "grid-4x7-seed0.yaml").read_text()
    assert FAMILIES["rare"].files(10, 20, 0) == ["rare-10x20-seed0.yaml"]


def test_the_table_lists_every_family_with_its_smallest_size_and_a_section() -> None:
    rows = re.findall(r"^\| \[`([a-z]+)`\]\(#[a-z]+\) \| [^|]+ \| (\d+x\d+) \|", PAGE, flags=re.M)
    assert rows == [(f.name, f"{f.min_robots}x{f.min_tasks}") for f in FAMILIES.values()]
    for name in FAMILIES:
        assert f"\n### `{name}`\n" in PAGE
