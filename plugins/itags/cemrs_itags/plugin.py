"""Registers ITAGS as planner ``itags`` (entry point ``itags = "cemrs_itags.plugin"``).

The same module also carries the hooks of the package's other parts (the grstapse
scenario reader), since the entry point names this one module.
"""

from __future__ import annotations

from typing import Any

from cemrs_core import PlannerSpec, hookimpl
from cemrs_itags.options import ItagsOptions
from cemrs_itags.planner import ItagsPlanner
from cemrs_itags.readers import cemrs_scenario_readers

__all__ = ["cemrs_planners", "cemrs_scenario_readers"]


def _make(options: Any, seed: int) -> ItagsPlanner:
    if not isinstance(options, ItagsOptions):
        options = ItagsOptions.model_validate(options or {})
    return ItagsPlanner(options, seed)


@hookimpl
def cemrs_planners() -> list[PlannerSpec]:
    return [PlannerSpec(
        name="itags",
        description=(
            "ITAGS: greedy best-first allocation search with TETAQ, exact CP-SAT schedules, "
            "OMPL motion plans"
        ),
        factory=_make,
        options=ItagsOptions,
    )]
