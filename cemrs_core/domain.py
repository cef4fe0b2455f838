"""The problem domain D = <Q, phi, T, Y*> and its map, as read from a scenario file.

Models are immutable: an edit (a corrected speed, trait or requirement) makes a new
``Domain`` with ``with_speed`` / ``with_trait`` / ``with_requirement``, so a solution
never silently refers to a domain that changed under it.
"""

from __future__ import annotations

import math
import re
from functools import cached_property
from typing import Annotated, Any, Literal

import networkx as nx
import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    PrivateAttr,
    SerializationInfo,
    SerializerFunctionWrapHandler,
    StrictBool,
    ValidationInfo,
    field_validator,
    model_serializer,
    model_validator,
)

from cemrs_core.errors import ScenarioError
from cemrs_core.geometry import Point, point_in_polygon, segment_hits_polygon
from cemrs_core.gridmap import OccupancyGrid, grid_reference, load_grid_ref

NAME_RE = re.compile(r"^[A-Za-z][A-Za-z0-9_-]*$")


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _finite(value: float, what: str) -> float:
    if not math.isfinite(value):
        raise ValueError(f"{what} must be finite, got {value}")
    return value


class PolygonObstacle(_Model):
    polygon: list[tuple[float, float]] = Field(min_length=3)

    def points(self) -> list[Point]:
        return list(self.polygon)


class RectObstacle(_Model):
    rect: tuple[float, float, float, float]  # x, y, width, height

    @field_validator("rect")
    @classmethod
    def _positive(cls, v: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
        if v[2] <= 0 or v[3] <= 0:
            raise ValueError(f"rect width and height must be > 0, got {v[2]} x {v[3]}")
        return v

    def points(self) -> list[Point]:
        x, y, w, h = self.rect
        return [(x, y), (x + w, y), (x + w, y + h), (x, y + h)]


Obstacle = PolygonObstacle | RectObstacle


class Map(_Model):
    """The map, in one of three kinds (metres):

    - polygon map: ``bounds`` and polygonal / rectangular ``obstacles``;
    - grid map: ``grid``, a ROS map_server YAML (path as written in the scenario,
      resolved against the scenario's folder, given as validation context
      ``{"base_dir": ...}``); ``bounds`` are the image's extent;
    - free space: ``free: true`` with ``bounds`` (or simply bounds and no obstacles).
    """

    bounds: tuple[float, float, float, float]  # xmin, ymin, xmax, ymax
    obstacles: list[Obstacle] = Field(default_factory=list)
    grid: str | None = None
    free: StrictBool = False

    _grid: OccupancyGrid | None = PrivateAttr(default=None)

    @model_validator(mode="before")
    @classmethod
    def _grid_bounds(cls, data: Any, info: ValidationInfo) -> Any:
        """A grid map's bounds are the image's extent, read from the map file."""
        if not isinstance(data, dict) or data.get("grid") is None:
            return data
        if not isinstance(data["grid"], str):
            raise ValueError(f"grid: expected the path of a map_server YAML, got {data['grid']!r}")
        for key in ("bounds", "obstacles", "free"):
            if data.get(key):
                raise ValueError(f"a grid map takes no {key} (they come from the map file)")
        return {**data, "bounds": _load_grid(data["grid"], info).bounds}

    @field_validator("bounds")
    @classmethod
    def _ordered(cls, v: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
        if not all(math.isfinite(c) for c in v) or v[2] <= v[0] or v[3] <= v[1]:
            raise ValueError(f"bounds must be [xmin, ymin, xmax, ymax] with max > min, got {list(v)}")
        return v

    @model_validator(mode="after")
    def _kind(self, info: ValidationInfo) -> Map:
        if self.grid is not None:
            self._grid = _load_grid(self.grid, info)  # cached: the same object as above
        elif self.free and self.obstacles:
            raise ValueError("a free-space map (free: true) takes no obstacles")
        return self

    @model_serializer(mode="wrap")
    def _dump(self, handler: SerializerFunctionWrapHandler, info: SerializationInfo) -> Any:
        data = handler(self)
        if self._grid is None or not isinstance(data, dict):
            return data
        data.pop("bounds", None)
        data.pop("obstacles", None)
        data.pop("free", None)
        assert self._grid.source is not None
        data["grid"] = grid_reference(self._grid.source, self.grid or "", (info.context or {}).get("base_dir"))
        return data

    @property
    def kind(self) -> Literal["polygon", "grid", "free"]:
        if self._grid is not None:
            return "grid"
        return "polygon" if self.obstacles else "free"

    @property
    def occupancy(self) -> OccupancyGrid | None:
        """The occupancy grid of a grid map (None for the other kinds)."""
        return self._grid

    @property
    def cell_size(self) -> float | None:
        """Metres per cell of a grid map: the resolution a motion validity check needs."""
        return self._grid.resolution if self._grid is not None else None

    @cached_property
    def _occ(self) -> OccupancyGrid | None:
        return self._grid  # a plain attribute afterwards: private ones are slow to read

    @cached_property
    def polygons(self) -> list[list[Point]]:
        return [o.points() for o in self.obstacles]

    @cached_property
    def _boxes(self) -> list[tuple[float, float, float, float]]:
        return [
            (min(p[0] for p in poly), min(p[1] for p in poly),
             max(p[0] for p in poly), max(p[1] for p in poly))
            for poly in self.polygons
        ]

    def in_bounds(self, p: Point) -> bool:
        x0, y0, x1, y1 = self.bounds
        return x0 <= p[0] <= x1 and y0 <= p[1] <= y1

    def is_free(self, p: Point) -> bool:
        """Inside the bounds and outside (not touching) every obstacle / in a free cell."""
        grid = self._occ
        if grid is not None:
            return grid.is_free(p)
        if not self.in_bounds(p):
            return False
        for (bx0, by0, bx1, by1), poly in zip(self._boxes, self.polygons, strict=True):
            if bx0 <= p[0] <= bx1 and by0 <= p[1] <= by1 and point_in_polygon(p, poly):
                return False
        return True

    def segment_free(self, a: Point, b: Point) -> bool:
        """True when the straight segment ab stays in free space."""
        grid = self._occ
        if grid is not None:
            return grid.segment_free(a, b)
        if not (self.in_bounds(a) and self.in_bounds(b)):
            return False
        lo_x, hi_x = min(a[0], b[0]), max(a[0], b[0])
        lo_y, hi_y = min(a[1], b[1]), max(a[1], b[1])
        for (bx0, by0, bx1, by1), poly in zip(self._boxes, self.polygons, strict=True):
            if bx1 < lo_x or bx0 > hi_x or by1 < lo_y or by0 > hi_y:
                continue
            if segment_hits_polygon(a, b, poly):
                return False
        return True


def _load_grid(ref: str, info: ValidationInfo | None) -> OccupancyGrid:
    try:
        return load_grid_ref(ref, (info.context or {}).get("base_dir") if info is not None else None)
    except ScenarioError as exc:
        raise ValueError(f"grid {ref}: {exc}") from None


class RobotType(_Model):
    speed: float
    traits: dict[str, float] = Field(default_factory=dict)
    aerial: bool = False  # flies over obstacles: its paths are straight lines

    @field_validator("speed")
    @classmethod
    def _speed(cls, v: float) -> float:
        _finite(v, "speed")
        if v <= 0:
            raise ValueError(f"speed must be > 0, got {v}")
        return v

    @field_validator("traits")
    @classmethod
    def _traits(cls, v: dict[str, float]) -> dict[str, float]:
        for k, x in v.items():
            _finite(x, f"trait {k}")
            if x < 0:
                raise ValueError(f"trait {k} must be >= 0, got {x}")
        return v


class Robot(_Model):
    name: str
    type: str
    start: tuple[float, float]


class Task(_Model):
    name: str
    kind: str = "task"
    origin: tuple[float, float]
    destination: tuple[float, float] | None = None
    duration: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 0.0
    requires: dict[str, float] = Field(default_factory=dict)

    @field_validator("requires")
    @classmethod
    def _requires(cls, v: dict[str, float]) -> dict[str, float]:
        for k, x in v.items():
            _finite(x, f"requirement {k}")
            if x < 0:
                raise ValueError(f"requirement {k} must be >= 0, got {x}")
        return v

    @property
    def end(self) -> tuple[float, float]:
        """Where the task finishes: its destination, or its origin when it has none."""
        return self.destination if self.destination is not None else self.origin


class Domain(_Model):
    format: Literal[1] = 1
    name: str = "scenario"
    traits: list[str] = Field(min_length=1)
    map: Map
    robot_types: dict[str, RobotType]
    robots: list[Robot] = Field(min_length=1)
    tasks: list[Task] = Field(min_length=1)
    precedence: list[tuple[str, str]] = Field(default_factory=list)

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
        graph = nx.DiGraph(list(self.precedence))
        try:
            cycle = nx.find_cycle(graph)
        except nx.NetworkXNoCycle:
            cycle = None
        if cycle:
            path = " -> ".join([e[0] for e in cycle] + [cycle[0][0]])
            raise ValueError(f"precedence: cycle {path}")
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
        g = nx.DiGraph()
        g.add_nodes_from(t.name for t in self.tasks)
        g.add_edges_from(self.precedence)
        return nx.freeze(g)

    def type_vector(self, type_name: str) -> list[float]:
        traits = self.robot_types[type_name].traits
        return [float(traits.get(u, 0.0)) for u in self.traits]

    def robot(self, name: str) -> Robot:
        return self.robots[self.robot_index[name]]

    def task(self, name: str) -> Task:
        return self.tasks[self.task_index[name]]

    def unmeetable(self) -> list[tuple[str, str, float, float]]:
        """(task, trait, required, whole team provides) for requirements no team can meet."""
        total = self.Q.sum(axis=0)
        out = []
        for m, t in enumerate(self.tasks):
            for u, trait in enumerate(self.traits):
                if self.Y[m, u] > total[u] + 1e-9:
                    out.append((t.name, trait, float(self.Y[m, u]), float(total[u])))
        return out

    # --- edits (each returns a new, re-validated domain) -------------------------
    def with_speed(self, type_name: str, speed: float) -> Domain:
        data = self.model_dump()
        data["robot_types"][type_name]["speed"] = speed
        return Domain.model_validate(data)

    def with_trait(self, type_name: str, trait: str, value: float) -> Domain:
        data = self.model_dump()
        data["robot_types"][type_name]["traits"][trait] = value
        return Domain.model_validate(data)

    def with_requirement(self, task: str, trait: str, value: float) -> Domain:
        data = self.model_dump()
        data["tasks"][self.task_index[task]]["requires"][trait] = value
        return Domain.model_validate(data)


def _check_names(section: str, names: list[str]) -> None:
    seen: set[str] = set()
    for n in names:
        if not NAME_RE.match(n):
            raise ValueError(f"{section}: name '{n}' must match [A-Za-z][A-Za-z0-9_-]*")
        if n in seen:
            raise ValueError(f"{section}: duplicate name '{n}'")
        seen.add(n)
