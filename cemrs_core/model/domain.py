"""The problem domain D = <Q, phi, T, Y*> and its map, as read from a scenario file.

Models are immutable: an edit (a corrected speed, trait or requirement) makes a new
``Domain`` with ``with_speed`` / ``with_trait`` / ``with_requirement``, so a solution
never silently refers to a domain that changed under it.
"""

from __future__ import annotations

import math
import re
from functools import cached_property
from typing import TYPE_CHECKING, Literal

import numpy as np
from pydantic import Field, StrictBool, model_validator

from cemrs_core.model.cycles import find_cycle

if TYPE_CHECKING:  # networkx is imported when a network is first needed: a fast start for --help
    import networkx as nx
from cemrs_core.base.fields import Amount, Coordinate, Duration, Speed
from cemrs_core.base.limits import (
    MAX_NAME,
    MAX_PRECEDENCE,
    MAX_ROBOT_TYPES,
    MAX_ROBOTS,
    MAX_TASKS,
    MAX_TRAITS,
)
from cemrs_core.space.maps import Map, Obstacle, PolygonObstacle, RectObstacle, _Model

__all__ = ["Domain", "Map", "Obstacle", "PolygonObstacle", "RectObstacle", "Robot", "RobotType", "Task"]

NAME_RE = re.compile(r"^[A-Za-z][A-Za-z0-9_-]*$")


Point = tuple[Coordinate, Coordinate]


class RobotType(_Model):
    """A kind of robot: its ``speed`` phi (m/s, > 0), its ``traits`` (amount of each trait,
    >= 0; a trait left out is 0) and whether it is ``aerial`` (flies over obstacles).

    Q and phi are per type: every robot of the type has this trait vector and speed.
    """

    speed: Speed
    traits: dict[str, Amount] = Field(default_factory=dict)
    aerial: StrictBool = False  # flies over obstacles: its paths are straight lines


class Robot(_Model):
    """One robot: a unique ``name``, its robot ``type`` and its ``start`` point (x, y) in metres."""

    name: str
    type: str
    start: Point


class Task(_Model):
    """One task: a unique ``name``, a free ``kind`` label, an ``origin`` and an optional
    ``destination`` (metres), a static work ``duration`` w (seconds, >= 0) and ``requires``,
    the amount of each trait it needs (>= 0; a trait left out is 0)."""

    name: str
    kind: str = "task"
    origin: Point
    destination: Point | None = None
    duration: Duration = 0.0
    requires: dict[str, Amount] = Field(default_factory=dict)

    @property
    def end(self) -> tuple[float, float]:
        """Where the task finishes: its destination, or its origin when it has none."""
        return self.destination if self.destination is not None else self.origin


class Domain(_Model):
    """The domain ``D = <Q, phi, T, Y*>`` and its map: a scenario file, validated.

    ``traits`` orders the columns of ``Q`` (robots x traits) and ``Y`` (tasks x traits);
    ``precedence`` holds the pairs (a, b) of the task network T: a finishes before b
    starts. Validation checks names, known traits and types, a T without cycles, and that
    every start, origin and destination lies in the map's free space. Lists keep the
    scenario's order, which is the order of robots and tasks everywhere (matrices,
    coalitions, factors).
    """

    format: Literal[1] = 1
    name: str = "scenario"
    traits: list[str] = Field(min_length=1, max_length=MAX_TRAITS)
    map: Map
    robot_types: dict[str, RobotType] = Field(max_length=MAX_ROBOT_TYPES)
    robots: list[Robot] = Field(min_length=1, max_length=MAX_ROBOTS)
    tasks: list[Task] = Field(min_length=1, max_length=MAX_TASKS)
    precedence: list[tuple[str, str]] = Field(default_factory=list, max_length=MAX_PRECEDENCE)

    @model_validator(mode="after")
    def _check(self) -> Domain:
        _check_names("traits", self.traits)
        _check_names("robot_types", list(self.robot_types))
        _check_names("robots", [r.name for r in self.robots])
        _check_names("tasks", [t.name for t in self.tasks])
        known = set(self.traits)
        for tname, rt in self.robot_types.items():
            for k in rt.traits:
                if k not in known:
                    raise ValueError(f"robot_types.{tname}: unknown trait '{k}'; traits: {', '.join(self.traits)}")
        for i, r in enumerate(self.robots):
            if r.type not in self.robot_types:
                raise ValueError(
                    f"robots[{i}] ({r.name}): unknown robot type '{r.type}'; "
                    f"robot_types: {', '.join(self.robot_types)}"
                )
        for t in self.tasks:
            for k in t.requires:
                if k not in known:
                    raise ValueError(
                        f"tasks.{t.name}: unknown trait '{k}' in requires; traits: {', '.join(self.traits)}"
                    )
        names = {t.name for t in self.tasks}
        for i, (a, b) in enumerate(self.precedence):
            for n in (a, b):
                if n not in names:
                    raise ValueError(f"precedence[{i}] [{a}, {b}]: unknown task '{n}'")
            if a == b:
                raise ValueError(f"precedence[{i}] [{a}, {b}]: a task cannot precede itself")
        cycle = find_cycle(self.precedence)
        if cycle:
            raise ValueError(f"precedence: cycle {' -> '.join(cycle)}")
        for r in self.robots:
            self._check_point(f"robots.{r.name}.start", r.start)
        for t in self.tasks:
            self._check_point(f"tasks.{t.name}.origin", t.origin)
            if t.destination is not None:
                self._check_point(f"tasks.{t.name}.destination", t.destination)
        return self

    def _check_point(self, owner: str, p: tuple[float, float]) -> None:
        if not all(math.isfinite(c) for c in p):
            raise ValueError(f"{owner} {list(p)} is not finite")
        if not self.map.in_bounds(p):
            raise ValueError(f"{owner} {list(p)} lies outside the map bounds {list(self.map.bounds)}")
        if not self.map.is_free(p):
            raise ValueError(f"{owner} {list(p)} lies inside an obstacle")

    def __eq__(self, other: object) -> bool:
        # Field-wise: the cached numpy views in __dict__ must not take part.
        return isinstance(other, Domain) and self.model_dump() == other.model_dump()

    __hash__ = None  # type: ignore[assignment]  # mutable-looking dicts inside: not hashable

    # --- derived, read-only views -------------------------------------------------
    @cached_property
    def robot_index(self) -> dict[str, int]:
        return {r.name: i for i, r in enumerate(self.robots)}

    @cached_property
    def task_index(self) -> dict[str, int]:
        return {t.name: i for i, t in enumerate(self.tasks)}

    @cached_property
    def trait_index(self) -> dict[str, int]:
        return {u: i for i, u in enumerate(self.traits)}

    @cached_property
    def Q(self) -> np.ndarray:  # noqa: N802 - the paper's name
        """Robot trait matrix, N x U (a robot's row is its type's trait vector)."""
        q = np.array([self.type_vector(r.type) for r in self.robots], dtype=float)
        q.setflags(write=False)
        return q

    @cached_property
    def phi(self) -> np.ndarray:
        """Robot speeds, N (m/s)."""
        v = np.array([self.robot_types[r.type].speed for r in self.robots], dtype=float)
        v.setflags(write=False)
        return v

    @cached_property
    def Y(self) -> np.ndarray:  # noqa: N802 - the paper's Y*
        """Desired trait matrix, M x U."""
        y = np.array([[t.requires.get(u, 0.0) for u in self.traits] for t in self.tasks], dtype=float)
        y.setflags(write=False)
        return y

    @cached_property
    def network(self) -> nx.DiGraph:
        """The task network T: every task a node, every precedence pair an edge."""
        import networkx as nx

        g = nx.DiGraph()
        g.add_nodes_from(t.name for t in self.tasks)
        g.add_edges_from(self.precedence)
        return nx.freeze(g)

    def type_vector(self, type_name: str) -> list[float]:
        """The trait vector of a robot type, in the order of ``traits``."""
        traits = self.robot_types[type_name].traits
        return [float(traits.get(u, 0.0)) for u in self.traits]

    def robot(self, name: str) -> Robot:
        """The robot called ``name``."""
        return self.robots[self.robot_index[name]]

    def task(self, name: str) -> Task:
        """The task called ``name``."""
        return self.tasks[self.task_index[name]]

    # --- edits (each returns a new, re-validated domain) -------------------------
    def with_speed(self, type_name: str, speed: float) -> Domain:
        """A copy with robot type ``type_name`` moving at ``speed`` (m/s)."""
        data = self.model_dump()
        data["robot_types"][type_name]["speed"] = speed
        return Domain.model_validate(data)

    def with_trait(self, type_name: str, trait: str, value: float) -> Domain:
        """A copy in which robot type ``type_name`` has ``value`` of ``trait``."""
        data = self.model_dump()
        data["robot_types"][type_name]["traits"][trait] = value
        return Domain.model_validate(data)

    def with_requirement(self, task: str, trait: str, value: float) -> Domain:
        """A copy in which ``task`` requires ``value`` of ``trait``."""
        data = self.model_dump()
        data["tasks"][self.task_index[task]]["requires"][trait] = value
        return Domain.model_validate(data)


def _check_names(section: str, names: list[str]) -> None:
    seen: set[str] = set()
    for n in names:
        if len(n) > MAX_NAME:
            raise ValueError(f"{section}: name '{n[:20]}...' has {len(n)} characters; at most {MAX_NAME}")
        if not NAME_RE.match(n):
            raise ValueError(f"{section}: name '{n}' must match [A-Za-z][A-Za-z0-9_-]*")
        if n in seen:
            raise ValueError(f"{section}: duplicate name '{n}'")
        seen.add(n)
