"""The answer's wall-clock bound, ``time_limit`` (issue 14).

Every completion the search asks for runs under the core's ``paths_deadline``, so a huge
map's paths stop at the deadline even inside a planner that sets its own; a completion
that returns after the deadline may have been cut short by it (ITAGS then names its own
``search_limit``), so it is not used. The planner's own search is bounded by its options.
(The CE-MRS explainer has the same few lines: a plugin imports no other plugin.)
"""

from __future__ import annotations

import time
from collections.abc import Callable

from cemrs_core.plugin import CemrsError, PathsTimeout, Solution, paths_deadline


class OutOfTime(Exception):
    """The deadline passed."""


class Deadline:
    """``limit`` seconds from now."""

    def __init__(self, limit: float) -> None:
        self.limit = limit
        self.at = time.perf_counter() + limit

    @property
    def bound(self) -> str:
        """The bound as ``stats.bound_reason`` words it (a ``key=value``: --verify reads no number)."""
        return f"time_limit={self.limit:g} s reached"

    def passed(self) -> bool:
        return time.perf_counter() > self.at

    def check(self) -> None:
        if self.passed():
            raise OutOfTime

    def run(self, call: Callable[[], Solution]) -> Solution:
        """``call()`` under the deadline; ``OutOfTime`` when it passed before or during it."""
        self.check()
        try:
            with paths_deadline(self.at):
                out = call()
        except (CemrsError, PathsTimeout):  # a planner that lets PathsTimeout out: its guard names it
            if self.passed():
                raise OutOfTime from None
            raise
        self.check()
        return out
