"""Field types of the models: real numbers within the physical ranges of ``cemrs_core.base.limits``."""

from __future__ import annotations

from collections.abc import Callable
from typing import Annotated, Any

from pydantic import AfterValidator, Strict

from cemrs_core.base.limits import MAX_AMOUNT, MAX_COORD, MAX_DURATION, MAX_SPEED, MIN_SPEED


def _range(lo: float, hi: float, unit: str) -> Callable[[float], float]:
    shown = f"{lo:g}..{hi:g}" + (f" {unit}" if unit else "")

    def check(value: float) -> float:
        if not lo <= value <= hi:  # NaN fails too
            raise ValueError(f"must be a number in {shown}, got {value:g}")
        return float(value)
    return check


def bounded(lo: float, hi: float, unit: str = "") -> Any:
    """A float field: a real number (no boolean, no string), finite, within lo..hi."""
    return Annotated[float, Strict(), AfterValidator(_range(lo, hi, unit))]


Speed = bounded(MIN_SPEED, MAX_SPEED, "m/s")
Coordinate = bounded(-MAX_COORD, MAX_COORD, "m")
Length = bounded(0.0, 2 * MAX_COORD, "m")
Duration = bounded(0.0, MAX_DURATION, "s")
Amount = bounded(0.0, MAX_AMOUNT)
