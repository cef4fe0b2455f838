"""A solution S = <A, sigma, M>: allocation, schedule and motion plans.

Serialised with pydantic to the JSON contract of ``docs/reference/json.md`` (times in
seconds, distances in metres). Causes of infeasibility live in ``cemrs_core.model.causes``.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING, Any, TypedDict

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from cemrs_core.model.causes import Cause
from cemrs_core.model.domain import Domain

XY = tuple[float, float]


class PlanStats(TypedDict, total=False):
    """``Solution.stats``: what the planner measured, in the order it measured it (the JSON's).

    The keys here are the ones read back, by cemrs or by another plugin. A planner's own
    counters go in a TypedDict of its own that extends this one (``class
    ItagsStats(PlanStats, total=False)``), so that a misspelt key is a type error. Every
    ``*_seconds`` key is left out with ``--no-timings``."""

    plan_seconds: float  # the whole call, as the planner measured it (cemrs measures it otherwise)
    check_seconds: float  # cemrs checking S against the timing semantics
    time_limit_reached: bool  # the wall clock, not the input alone, shaped the answer
    search_limit: str  # the planner's own limit that stopped its search ("time", "nodes", ...)
    search_limit_value: float  # that limit's value
    schedule_optimal: bool  # the schedule of the allocation is proven optimal (CMAoE reads it)


if TYPE_CHECKING:
    _Stats = PlanStats
else:  # a plain dict to pydantic, which would validate a TypedDict's keys into its own order
    _Stats = dict[str, Any]


class Allocation:
    """Which robots work each task: the coalition C_m of every task m.

    Immutable and hashable, so planners may use it as a search node key. Coalitions are
    kept in the domain's robot order, so equal allocations compare and print alike.
    """

    __slots__ = ("_coalitions", "_hash")

    def __init__(self, coalitions: Mapping[str, Iterable[str]], domain: Domain) -> None:
        index = domain.robot_index
        for task, robots in coalitions.items():
            if task not in domain.task_index:
                raise KeyError(f"unknown task '{task}'")
            for r in robots:
                if r not in index:
                    raise KeyError(f"unknown robot '{r}'")
        self._coalitions: dict[str, tuple[str, ...]] = {
            t.name: tuple(sorted(set(coalitions.get(t.name, ())), key=index.__getitem__))
            for t in domain.tasks
        }
        self._hash = hash(tuple(self._coalitions.items()))

    @classmethod
    def empty(cls, domain: Domain) -> Allocation:
        return cls({}, domain)

    @classmethod
    def from_matrix(cls, matrix: np.ndarray, domain: Domain) -> Allocation:
        return cls(
            {t.name: [domain.robots[n].name for n in np.flatnonzero(matrix[m])]
             for m, t in enumerate(domain.tasks)},
            domain,
        )

    def matrix(self, domain: Domain) -> np.ndarray:
        """The M x N 0/1 matrix A (tasks x robots)."""
        a = np.zeros((len(domain.tasks), len(domain.robots)), dtype=np.int8)
        for task, robots in self._coalitions.items():
            for r in robots:
                a[domain.task_index[task], domain.robot_index[r]] = 1
        return a

    def coalition(self, task: str) -> tuple[str, ...]:
        return self._coalitions[task]

    def tasks_of(self, robot: str) -> list[str]:
        return [t for t, c in self._coalitions.items() if robot in c]

    def with_robot(self, task: str, robot: str, domain: Domain) -> Allocation:
        c = dict(self._coalitions)
        c[task] = (*c[task], robot)
        return Allocation(c, domain)

    def without_robot(self, task: str, robot: str, domain: Domain) -> Allocation:
        c = dict(self._coalitions)
        c[task] = tuple(r for r in c[task] if r != robot)
        return Allocation(c, domain)

    def as_dict(self) -> dict[str, list[str]]:
        return {t: list(c) for t, c in self._coalitions.items()}

    def items(self) -> Iterable[tuple[str, tuple[str, ...]]]:
        return self._coalitions.items()

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Allocation) and self._coalitions == other._coalitions

    def __hash__(self) -> int:
        return self._hash

    def __repr__(self) -> str:
        inner = ", ".join(f"{t}: [{', '.join(c)}]" for t, c in self._coalitions.items())
        return f"Allocation({inner})"


class _Out(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


class TaskPlan(_Out):
    """When a task runs and the motion of its coalition from origin to destination."""

    start: float
    finish: float
    duration: float
    path: list[XY]
    length: float


class Leg(_Out):
    """One travel leg of a robot, ending at the origin of ``to_task``.

    ``from_`` (JSON ``from``) is where the robot was, ``to`` the task's origin; it departs
    when the robot finished its previous task and arrives ``length`` / its speed later.
    """

    to_task: str
    from_: XY = Field(alias="from")
    to: XY
    path: list[XY]
    length: float
    depart: float
    arrive: float


class RobotPlan(_Out):
    """One robot's part of S: its ``route`` (tasks in the order it works them), its robot
    makespan (the finish of its last task, 0 without tasks) and one travel leg per task."""

    route: list[str]
    makespan: float
    legs: list[Leg]


class Solution(_Out):
    """``S = <A, sigma, M>``. An infeasible solution carries its causes and no schedule.

    ``allocation`` maps each task to its coalition; ``tasks`` holds each task's times and
    own motion, ``robots`` each robot's route and legs. ``causes`` (JSON key
    ``infeasibility``) lists why the solution is infeasible, empty when it is feasible;
    ``stats`` is what the planner measured (``PlanStats``), left out of ``to_json()``.
    """

    feasible: bool
    makespan: float | None
    allocation: dict[str, list[str]]
    tasks: dict[str, TaskPlan] = Field(default_factory=dict)
    robots: dict[str, RobotPlan] = Field(default_factory=dict)
    # JSON key "infeasibility" (the stable contract); in code, the list of causes.
    causes: list[Cause] = Field(default_factory=list, alias="infeasibility")
    # How the planner got here (seconds, node counts); printed beside, not inside, the solution.
    stats: _Stats = Field(default_factory=PlanStats, exclude=True)

    def alloc(self, domain: Domain) -> Allocation:
        return Allocation(self.allocation, domain)

    def task_time(self, task: str) -> float:
        return self.tasks[task].duration

    def robot_makespan(self, robot: str) -> float:
        return self.robots[robot].makespan if robot in self.robots else 0.0

    def to_json(self) -> dict[str, Any]:
        return self.model_dump(mode="json", by_alias=True)


def task_order(solution: Solution, eps: float = 1e-6) -> list[tuple[str, str]]:
    """Every pair (a, b) of tasks where a finishes before b starts (within ``eps`` seconds)."""
    tasks = sorted(solution.tasks.items())
    return [(a, b) for a, pa in tasks for b, pb in tasks if a != b and pa.finish <= pb.start + eps]


PlanShape = tuple[bool, tuple[tuple[str, frozenset[str]], ...], frozenset[tuple[str, str]]]


def plan_shape(solution: Solution) -> PlanShape:
    """What an operator compares of two plans: feasibility, the coalitions and the task order
    (not the exact times, which any change of a speed moves)."""
    coalitions = tuple(sorted((t, frozenset(c)) for t, c in solution.allocation.items()))
    return solution.feasible, coalitions, frozenset(task_order(solution))
