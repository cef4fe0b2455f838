"""The answer's wall-clock bound (issue 14): every planner call for a foil runs under it.

``TimedPlanner`` runs each ``plan`` and ``complete`` under the core's ``paths_deadline``, so
a huge map's paths stop at the explainer's deadline even inside a planner that sets its
own, and raises ``OutOfTime`` once the deadline has passed: a result that arrives late may
have been cut short by it (ITAGS then names its own ``search_limit``), so it is not used.
A planner's own search is bounded by its own options; the explainer cannot stop it midway.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence

from cemrs_core.plugin import Allocation, CemrsError, Domain, PathsTimeout, Planner, Solution, paths_deadline

TIME_LIMIT = 60.0  # s, the default of the explainer option ``time_limit``
MAX_TIME_LIMIT = 86_400.0  # s, as the planners' time_limit


class OutOfTime(Exception):
    """The answer's time limit passed; ``str()`` says so with the limit."""

    def __init__(self, limit: float) -> None:
        self.limit = limit
        # written key=value, as a setting: --verify reads no number in it
        super().__init__(f"stopped at its time limit (time_limit={limit:g} s)")


class Deadline:
    """``limit`` seconds from now."""

    def __init__(self, limit: float) -> None:
        self.limit = limit
        self.at = time.perf_counter() + limit

    def passed(self) -> bool:
        return time.perf_counter() > self.at

    def check(self) -> None:
        """Raise ``OutOfTime`` once the deadline has passed (a loop's cheap test)."""
        if self.passed():
            raise OutOfTime(self.limit)


class TimedPlanner:
    """``planner`` with every call under ``deadline`` (see the module docstring)."""

    def __init__(self, planner: Planner, deadline: Deadline) -> None:
        self.planner, self.deadline = planner, deadline

    def plan(self, domain: Domain) -> Solution:
        return self._call(lambda: self.planner.plan(domain))

    def complete(self, domain: Domain, allocation: Allocation,
                 orders: Sequence[tuple[str, str]] | None = None) -> Solution:
        return self._call(lambda: self.planner.complete(domain, allocation, orders))

    def _call(self, call: Callable[[], Solution]) -> Solution:
        self.deadline.check()
        try:
            with paths_deadline(self.deadline.at):
                out = call()
        except (CemrsError, PathsTimeout):  # a planner that lets PathsTimeout out: its guard names it
            if self.deadline.passed():
                raise OutOfTime(self.deadline.limit) from None
            raise
        self.deadline.check()
        return out
