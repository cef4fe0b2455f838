"""Registers the exact planner as planner ``exact`` (entry point ``exact = "cemrs_exact.plugin"``)."""

from __future__ import annotations

from typing import Any

from cemrs_core.plugin import PlannerMaker, PlannerSpec, hookimpl

__all__ = ["cemrs_planners"]


def _make(options: Any, seed: int, planners: PlannerMaker) -> Any:
    from cemrs_exact.planner import ExactPlanner  # OR-tools loads only when planning

    # options: an ExactOptions, validated by the plugin manager
    return ExactPlanner(options, seed, planners=planners)


@hookimpl
def cemrs_planners() -> list[PlannerSpec]:
    return [PlannerSpec(
        name="exact",
        description=(
            "exact: one CP-SAT model of coalitions, orders and times, started from the itags plan, "
            "anytime, with its proven gap"
        ),
        factory=_make,
        options="cemrs_exact.options:ExactOptions",
        uses_planners=True,  # its hint, the itags plan by default
    )]
