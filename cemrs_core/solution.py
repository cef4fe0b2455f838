"""A solution S = <A, sigma, M>: allocation, schedule and motion plans, and why one may fail.

Serialised with pydantic to the JSON contract of ``shared/spec/cli.md`` (times in
seconds, distances in metres).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from cemrs_core.domain import Domain

XY = tuple[float, float]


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


class TraitDeficit(_Out):
    """Task not covered: the coalition provides less of a trait than the task requires."""

    kind: Literal["trait_deficit"] = "trait_deficit"
    task: str
    trait: str
    required: float
    provided: float
    coalition: list[str]


class EmptyCoalition(_Out):
    """Task not covered because no robot is assigned to it at all."""

    kind: Literal["empty_coalition"] = "empty_coalition"
    task: str


class PrecedenceViolation(_Out):
    """An ordering asked for contradicts the task network (or the orders form a cycle)."""

    kind: Literal["precedence"] = "precedence"
    before: str
    after: str
    cycle: list[str] | None = None  # the tasks of the cycle, when orders close one


class NoMotionPlan(_Out):
    """A robot cannot reach a point it would have to travel to."""

    kind: Literal["no_motion_plan"] = "no_motion_plan"
    robot: str
    from_: XY = Field(alias="from")
    to: XY
    task: str | None = None


Infeasibility = Annotated[
    TraitDeficit | EmptyCoalition | PrecedenceViolation | NoMotionPlan, Field(discriminator="kind")
]


class TaskPlan(_Out):
    """When a task runs and the motion of its coalition from origin to destination."""

    start: float
    finish: float
    duration: float
    path: list[XY]
    length: float


class Leg(_Out):
    """One travel leg of a robot, ending at the origin of ``to_task``."""

    to_task: str
    from_: XY = Field(alias="from")
    to: XY
    path: list[XY]
    length: float
    depart: float
    arrive: float


class RobotPlan(_Out):
    route: list[str]
    makespan: float
    legs: list[Leg]


class Solution(_Out):
    """S = <A, sigma, M>. An infeasible solution carries its reasons and no schedule."""

    feasible: bool
    makespan: float | None
    allocation: dict[str, list[str]]
    tasks: dict[str, TaskPlan] = Field(default_factory=dict)
    robots: dict[str, RobotPlan] = Field(default_factory=dict)
    infeasibility: list[Infeasibility] = Field(default_factory=list)
    # How the planner got here (seconds, node counts); printed beside, not inside, the solution.
    stats: dict[str, Any] = Field(default_factory=dict, exclude=True)

    def alloc(self, domain: Domain) -> Allocation:
        return Allocation(self.allocation, domain)

    def task_time(self, task: str) -> float:
        return self.tasks[task].duration

    def robot_makespan(self, robot: str) -> float:
        return self.robots[robot].makespan if robot in self.robots else 0.0

    def to_json(self) -> dict[str, Any]:
        return self.model_dump(mode="json", by_alias=True)


def describe_reason(reason: TraitDeficit | EmptyCoalition | PrecedenceViolation | NoMotionPlan) -> str:
    """One plain sentence for an infeasibility reason (what ``cemrs plan`` prints)."""
    if isinstance(reason, TraitDeficit):
        return (f"{reason.task} needs {reason.trait} {reason.required:g} but "
                f"[{', '.join(reason.coalition)}] provide {reason.provided:g}")
    if isinstance(reason, EmptyCoalition):
        return f"{reason.task} has no robot assigned"
    if isinstance(reason, PrecedenceViolation):
        return f"{reason.before} must finish before {reason.after} starts"
    return f"{reason.robot} has no path from {list(reason.from_)} to {list(reason.to)}"


def task_order(solution: Solution, eps: float = 1e-6) -> list[tuple[str, str]]:
    """Every pair (a, b) of tasks where a finishes before b starts (within ``eps`` seconds)."""
    tasks = sorted(solution.tasks.items())
    return [(a, b) for a, pa in tasks for b, pb in tasks if a != b and pa.finish <= pb.start + eps]
