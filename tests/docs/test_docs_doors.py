"""docs/plugins.md lists the stable names of both doors, exactly those each door exports.

A plugin author reads the page, not the door's source: a name added to a door and not to
the page, or a name on the page that the door no longer exports, fails here.
"""

from __future__ import annotations

import importlib
import re

import pytest
from conftest import ROOT

PAGE = ROOT / "docs" / "plugins.md"
DOORS = ["cemrs_core.plugin", "cemrs_core.app"]


def listed(door: str) -> list[str]:
    """The names in the second column of the tables under the door's heading."""
    text = PAGE.read_text(encoding="utf-8")
    heading = f"### `{door}`"
    assert text.count(heading) == 1, f"docs/plugins.md has no single heading for {door}"
    section = text.split(heading, 1)[1].split("\n#", 1)[0]
    rows = [line.split("|") for line in section.splitlines() if line.startswith("|") and "---" not in line]
    names = [name for row in rows[1:] for name in re.findall(r"`([A-Za-z_][A-Za-z0-9_]*)`", row[2])]
    assert names, f"no names listed under {heading}"
    return names


@pytest.mark.parametrize("door", DOORS)
def test_the_page_lists_every_name_the_door_exports_and_no_other(door: str) -> None:
    names = listed(door)
    exported = set(importlib.import_module(door).__all__)
    assert sorted(exported - set(names)) == [], f"{door} exports these, docs/plugins.md does not list them"
    assert sorted(set(names) - exported) == [], f"docs/plugins.md lists these under {door}, it does not export them"


@pytest.mark.parametrize("door", DOORS)
def test_each_name_is_listed_once(door: str) -> None:
    names = listed(door)
    assert sorted({n for n in names if names.count(n) > 1}) == []
