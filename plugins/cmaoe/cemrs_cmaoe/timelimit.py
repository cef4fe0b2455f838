"""The answer's wall-clock bound, ``time_limit`` (issue 14): the core's ``Deadline``.

Every completion the search asks for runs through ``Deadline.run``: under the core's
``paths_deadline``, and not used when it returns after the deadline (it may have been cut
short by it). The planner's own search is bounded by its options.
"""

from __future__ import annotations

from cemrs_core.plugin import Deadline, OutOfTime

__all__ = ["Deadline", "OutOfTime", "bound"]


def bound(deadline: Deadline) -> str:
    """The bound as ``stats.bound_reason`` words it (a ``key=value``: --verify reads no number)."""
    return f"time_limit={deadline.limit:g} s reached"
