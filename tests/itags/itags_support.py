"""Small hand-made domains for the ITAGS tests (free maps unless obstacles are given), and
the planner's tables of a domain."""

from __future__ import annotations

from typing import Any

from cemrs_core.plugin import Domain
from cemrs_itags.motion.planner import MotionPlanner
from cemrs_itags.options import ItagsOptions
from cemrs_itags.tables import Tables, build_tables


def domain(
    robots: list[tuple[str, str, tuple[float, float]]],
    tasks: list[dict[str, Any]],
    types: dict[str, dict[str, Any]] | None = None,
    precedence: list[tuple[str, str]] | None = None,
    obstacles: list[dict[str, Any]] | None = None,
    bounds: tuple[float, float, float, float] = (0, 0, 100, 100),
    traits: list[str] | None = None,
) -> Domain:
    """A domain from (name, type, start) robots and task dicts (``requires`` default a: 1)."""
    types = types or {"slow": {"speed": 1, "traits": {"a": 1}}, "fast": {"speed": 2, "traits": {"a": 1}}}
    return Domain.model_validate({
        "traits": traits or ["a"],
        "map": {"bounds": list(bounds), "obstacles": obstacles or []},
        "robot_types": types,
        "robots": [{"name": n, "type": t, "start": list(s)} for n, t, s in robots],
        "tasks": [{"requires": {"a": 1}, **t} for t in tasks],
        "precedence": [list(p) for p in precedence or []],
    })


def tables_of(d: Domain) -> Tables:
    """The planner's tables of ``d`` with the default options and seed 0."""
    return build_tables(d, MotionPlanner(d.map, 0, ItagsOptions()))
