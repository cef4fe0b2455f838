"""A caller's deadline for path searches (``paths_deadline``), and the time it leaves.

A planner with a time limit must not spend minutes on the visibility graph of a huge map:
``ShortestPaths`` calls ``check_deadline`` between blocks of its work, so the limit holds
there too. A context variable carries it, so no signature between the planner and the
path solver has to change. A block inside another keeps the earlier of the two deadlines,
so an explainer's time limit holds through the planner calls it makes, even a planner that
sets its own (ITAGS and exact do).
"""

from __future__ import annotations

import contextlib
import contextvars
import time
from collections.abc import Iterator

_DEADLINE: contextvars.ContextVar[float | None] = contextvars.ContextVar("cemrs_paths_deadline", default=None)


class PathsTimeout(Exception):
    """Finding paths passed the deadline of ``paths_deadline``; nothing half-built is cached."""


@contextlib.contextmanager
def paths_deadline(deadline: float | None) -> Iterator[None]:
    """Path searches in this block stop with ``PathsTimeout`` once ``time.perf_counter()``
    passes ``deadline`` (None: no deadline of its own), or an enclosing block's deadline
    if that is earlier: an inner block never extends an outer one."""
    outer = _DEADLINE.get()
    if outer is not None and (deadline is None or outer < deadline):
        deadline = outer
    token = _DEADLINE.set(deadline)
    try:
        yield
    finally:
        _DEADLINE.reset(token)


def check_deadline() -> None:
    deadline = _DEADLINE.get()
    if deadline is not None and time.perf_counter() > deadline:
        raise PathsTimeout("the paths were not found within the time limit")


def time_left() -> float | None:
    """Seconds until the innermost ``paths_deadline`` (negative once past it; None: none
    is set). A planner's own work (a search, a solver's wall-clock cap) asks it to stop in
    time with the best it has, where ``check_deadline`` would throw the work away."""
    deadline = _DEADLINE.get()
    return None if deadline is None else deadline - time.perf_counter()
