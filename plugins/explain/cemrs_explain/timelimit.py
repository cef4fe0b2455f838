"""The answer's wall-clock bound (issue 14): every planner call for a foil runs under it.

``TimedPlanner`` makes each ``plan`` and ``complete`` through the core's ``Deadline.run``:
under ``paths_deadline``, and ``OutOfTime`` once the deadline has passed, since a result
that arrives late may have been cut short by it (ITAGS then names its own ``search_limit``).
"""

from __future__ import annotations

from collections.abc import Sequence

from cemrs_core.plugin import Allocation, Deadline, Domain, OutOfTime, Planner, Solution
from cemrs_explain.options import TIME_LIMIT

__all__ = ["TIME_LIMIT", "Deadline", "OutOfTime", "TimedPlanner"]


class TimedPlanner:
    """``planner`` with every call under ``deadline`` (see the module docstring)."""

    def __init__(self, planner: Planner, deadline: Deadline) -> None:
        self.planner, self.deadline = planner, deadline

    def plan(self, domain: Domain) -> Solution:
        return self.deadline.run(lambda: self.planner.plan(domain))

    def complete(self, domain: Domain, allocation: Allocation,
                 orders: Sequence[tuple[str, str]] | None = None) -> Solution:
        return self.deadline.run(lambda: self.planner.complete(domain, allocation, orders))
