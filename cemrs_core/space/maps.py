"""The map of a domain: bounds with polygon obstacles, an occupancy grid, or free space.

Planners ask a map only two things, ``is_free(p)`` and ``segment_free(a, b)``, so every
kind of map serves every motion planner.
"""

from __future__ import annotations

import math
from functools import cached_property
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    PrivateAttr,
    SerializationInfo,
    SerializerFunctionWrapHandler,
    StrictBool,
    Tag,
    ValidationInfo,
    field_validator,
    model_serializer,
    model_validator,
)

from cemrs_core.base.errors import ScenarioError
from cemrs_core.base.fields import Coordinate, Length
from cemrs_core.base.limits import MAX_CORNERS, MAX_OBSTACLES
from cemrs_core.space.geometry import Point, point_in_polygon, segment_hits_polygon
from cemrs_core.space.grid import OccupancyGrid, grid_reference, load_grid_ref

XY = tuple[Coordinate, Coordinate]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _finite(value: float, what: str) -> float:
    if not math.isfinite(value):
        raise ValueError(f"{what} must be finite, got {value}")
    return value


class PolygonObstacle(_Model):
    """An obstacle given by its corners, at least three (x, y) points in metres."""

    polygon: list[XY] = Field(min_length=3, max_length=MAX_CORNERS)

    def points(self) -> list[Point]:
        return list(self.polygon)


class RectObstacle(_Model):
    """An axis-aligned rectangular obstacle: ``rect`` is x, y (lower-left corner), width, height."""

    rect: tuple[Coordinate, Coordinate, Length, Length]  # x, y, width, height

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


def _obstacle_kind(value: Any) -> str:
    """A mapping with ``rect`` is a rectangle, any other a polygon: so an error speaks of
    the kind the user wrote, not of both."""
    if isinstance(value, RectObstacle) or (isinstance(value, dict) and "rect" in value):
        return "RectObstacle"
    return "PolygonObstacle"


# The tags are the class names, which the loader's error paths leave out.
_ObstacleField = Annotated[
    Annotated[PolygonObstacle, Tag("PolygonObstacle")] | Annotated[RectObstacle, Tag("RectObstacle")],
    Discriminator(_obstacle_kind),
]


class Map(_Model):
    """The map, in one of three kinds (metres):

    - polygon map: ``bounds`` and polygonal / rectangular ``obstacles``;
    - grid map: ``grid``, a ROS map_server YAML (path as written in the scenario,
      resolved against the scenario's folder, given as validation context
      ``{"base_dir": ...}``); ``bounds`` are the image's extent;
    - free space: ``free: true`` with ``bounds`` (or simply bounds and no obstacles).
    """

    bounds: tuple[Coordinate, Coordinate, Coordinate, Coordinate]  # xmin, ymin, xmax, ymax
    obstacles: list[_ObstacleField] = Field(default_factory=list, max_length=MAX_OBSTACLES)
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
