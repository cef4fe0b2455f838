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
from collections.abc import Callable, Iterator
from typing import TypeVar

from cemrs_core.base.errors import CemrsError

T = TypeVar("T")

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


class OutOfTime(Exception):
    """A caller's own time limit (``Deadline``) passed; ``str()`` says so with the limit,
    written ``key=value`` as a setting, so that ``--verify`` reads no number in it."""

    def __init__(self, limit: float) -> None:
        self.limit = limit
        super().__init__(f"stopped at its time limit (time_limit={limit:g} s)")


class Deadline:
    """``limit`` seconds from now: an explainer's bound on one answer.

    ``run`` makes one planner call under it: inside ``paths_deadline`` (so a huge map's
    paths and ITAGS's search stop there, even in a planner that sets its own limit), and
    ``OutOfTime`` when the deadline passed before or during the call, since a result that
    arrives late may have been cut short by it and is not used.
    """

    def __init__(self, limit: float) -> None:
        self.limit = limit
        self.at = time.perf_counter() + limit

    def passed(self) -> bool:
        return time.perf_counter() > self.at

    def check(self) -> None:
        """Raise ``OutOfTime`` once the deadline has passed (a loop's cheap test)."""
        if self.passed():
            raise OutOfTime(self.limit)

    def run(self, call: Callable[[], T]) -> T:
        self.check()
        try:
            with paths_deadline(self.at):
                out = call()
        except (CemrsError, PathsTimeout):  # a planner that lets PathsTimeout out: its guard names it
            if self.passed():
                raise OutOfTime(self.limit) from None
            raise
        self.check()
        return out
