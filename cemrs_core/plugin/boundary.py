"""The error boundary between cemrs and its plugins.

Every call into a plugin runs inside ``guard``: an exception that is not already a
``CemrsError`` reaches the user as one line naming the plugin (``planner 'x' failed: ...``);
the CLI shows the traceback with ``--debug``. A planner is wrapped whole in a
``CheckedPlanner``: every ``plan`` and ``complete`` call is guarded, must return a
``Solution``, and that solution is checked against the timing semantics
(``cemrs_core.model.check``) before anyone uses it, unless the check is off (``--no-check``).
"""

from __future__ import annotations

import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

from cemrs_core.base.errors import CemrsError, PluginError

if TYPE_CHECKING:  # the manager imports guard at start-up; the models load when a planner runs
    from cemrs_core.model.domain import Domain
    from cemrs_core.model.solution import Allocation, Solution


@contextmanager
def guard(kind: str, name: str, during: str = "") -> Iterator[None]:
    """Re-raise anything but a CemrsError as ``PluginError("planner 'x' failed: ...")``
    (``failed in complete:`` with ``during``: which of its calls failed)."""
    try:
        yield
    except CemrsError:
        raise
    except (KeyboardInterrupt, SystemExit):
        raise
    except Exception as exc:  # the plugin boundary: any failure becomes one clear line
        where = f" in {during}" if during else ""
        raise PluginError(f"{kind} '{name}' failed{where}: {type(exc).__name__}: {exc}") from exc


class CheckedPlanner:
    """A planner behind the error boundary, whose every solution is checked."""

    def __init__(self, inner: Any, name: str, check: bool = True) -> None:
        self.inner, self.name, self.check = inner, name, check

    def plan(self, domain: Domain) -> Solution:
        start = time.perf_counter()
        with guard("planner", self.name, "plan"):
            solution = self.inner.plan(domain)
        solution = self._accept(solution, "plan", domain, ())
        solution.stats.setdefault("plan_seconds", time.perf_counter() - start)
        return solution

    def complete(
        self, domain: Domain, allocation: Allocation, orders: Sequence[tuple[str, str]] | None = None
    ) -> Solution:
        with guard("planner", self.name, "complete"):
            solution = self.inner.complete(domain, allocation, orders)
        solution = self._accept(solution, "complete", domain, tuple(orders or ()))
        if self.check and solution.feasible and solution.alloc(domain) != allocation:
            raise PluginError(f"planner '{self.name}' changed the allocation it was asked to complete: "
                              f"{allocation!r} became {solution.alloc(domain)!r}; --no-check skips this check")
        return solution

    def _accept(self, solution: Any, call: str, domain: Domain, orders: tuple[tuple[str, str], ...]) -> Solution:
        from cemrs_core.model.check import check_solution
        from cemrs_core.model.solution import Solution

        if not isinstance(solution, Solution):
            raise PluginError(f"planner '{self.name}' returned {type(solution).__name__} from {call}, not a Solution")
        if self.check:
            start = time.perf_counter()
            problems = check_solution(domain, solution, orders)
            spent = time.perf_counter() - start
            solution.stats["check_seconds"] = solution.stats.get("check_seconds", 0.0) + spent
            if problems:
                more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
                raise PluginError(f"planner '{self.name}' broke the timing semantics in {call}: "
                                  f"{problems[0]}{more}; --no-check skips this check")
        return solution
