"""Registers ITAGS as planner ``itags`` (entry point ``itags = "cemrs_itags.plugin"``).

The same module also carries the hooks of the package's other parts, since the entry
point names this one module: the grstapse scenario reader ``itags`` and its command
``cemrs import-itags``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from cemrs_core.plugin import PlannerSpec, ScenarioReaderSpec, SubcommandSpec, hookimpl
from cemrs_itags.fileimport.readers import SPEC as READER

if TYPE_CHECKING:  # listing the plugins imports no options model and no planner
    from cemrs_itags.options import ItagsOptions
    from cemrs_itags.planner import ItagsPlanner

__all__ = ["cemrs_planners", "cemrs_scenario_readers", "cemrs_subcommands"]


def _make(options: ItagsOptions, seed: int) -> ItagsPlanner:
    """``options``: validated by the plugin manager against ``ItagsOptions``."""
    from cemrs_itags.planner import ItagsPlanner  # OMPL and OR-tools load only when planning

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
        options="cemrs_itags.options:ItagsOptions",
    )]


@hookimpl
def cemrs_scenario_readers() -> list[ScenarioReaderSpec]:
    return [READER]


@hookimpl
def cemrs_subcommands() -> list[SubcommandSpec]:
    return [SubcommandSpec(name="import-itags", description="convert an ITAGS (grstapse) problem file",
                           command="cemrs_itags.fileimport.command:import_itags_cmd")]
