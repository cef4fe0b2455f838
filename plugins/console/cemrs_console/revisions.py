"""D's history in one session: its edits, its revisions and the plan S kept for each.

A revision numbers D by its content: the D a session loads is revision 0, each D the
session has not had before the next number, and a D it had before (an undo, a redo, a
value set back) that D's number again. Every answer and diagnosis is bound to the revision
and the plan it was computed on, so a page can tell which are out of date; plans are kept
by revision, planner and seed, so coming back to a D already planned brings its S back
without planning again. Both are rebuilt from the session's events on replay, so they
survive a restart with nothing stored of their own.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from typing import Any

from cemrs_core.plugin import Domain, Solution


def domain_key(domain: Domain) -> str:
    """D's content as one string (a grid map is dumped as its file's name: its cells count here)."""
    grid = domain.map.occupancy
    return domain.model_dump_json() + (grid.digest if grid is not None else "")


def solution_id(solution: Solution) -> str:
    """A short name of S by its content: two plans with the same allocation, times and paths share it."""
    text = json.dumps(solution.to_json(), sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:12]


@dataclass(frozen=True)
class EditMade:
    entry: str
    before: float
    after: float
    at: float

    def to_json(self) -> dict[str, Any]:
        return {"entry": self.entry, "before": self.before, "after": self.after, "at": self.at}


@dataclass(frozen=True)
class Kept:
    """A plan S as the session had it for one revision of D."""

    solution: Solution
    planner: str
    seed: int
    adopted: int | None = None  # the answer (its event number) whose S' became S


class Revisions:
    def __init__(self) -> None:
        self._numbers: dict[str, int] = {}
        self._plans: dict[tuple[int, str, int], Kept] = {}

    def number(self, domain: Domain) -> int:
        """D's revision: its number when the session had this D before, else the next one."""
        return self._numbers.setdefault(domain_key(domain), len(self._numbers))

    def keep(self, revision: int, kept: Kept) -> None:
        self._plans[(revision, kept.planner, kept.seed)] = kept

    def planned(self, revision: int, planner: str, seed: int) -> Kept | None:
        """The last plan this planner and seed gave (or an adoption made) for the revision, if any."""
        return self._plans.get((revision, planner, seed))
