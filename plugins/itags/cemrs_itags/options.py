"""The planner's options, settable from the command line as ``--planner-opt key=value``."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator

from cemrs_core.plugin import DEFAULTS

# Upper limits (issue 14): every option stays a finite number a planner can turn into
# an integer or a time budget; the lower limits are on each field.
LIMITS: dict[str, float] = {
    "w_apr": 1e6, "w_nsq": 1e6, "node_budget": 10**7, "goal_nodes": 10**6, "time_limit": DEFAULTS.max_time_limit,
    "improve_seconds": 3_600, "improve_chains": 16, "default_plan_effort": 10**5, "default_plan_solver": 3_600,
    "scheduler_time_limit": 3_600, "scheduler_resolution": 60, "motion_time_limit": 3_600,
    "motion_restarts": 100, "raster_cells": 10**7, "roadmap_milestones": 10**5,
}


class ItagsOptions(BaseModel):
    """Every knob of ITAGS. Values given as strings (from the CLI) are converted."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    w_apr: float = Field(0.5, ge=0, description="weight of APR (trait shortfall) in TETAQ")
    w_nsq: float = Field(0.5, ge=0, description="weight of NSQ (schedule quality) in TETAQ")
    node_budget: int = Field(
        20000, gt=0, description="most search nodes to expand before giving up the search"
    )
    goal_nodes: int = Field(
        50,
        ge=0,
        description=(
            "after the first goal is popped, expand up to this many more nodes, "
            "shortest planned makespan first, and return the goal of least makespan found "
            "(0: plain ITAGS, the first goal popped)"
        ),
    )
    time_limit: float = Field(
        60.0, gt=0, description="wall-clock seconds of the whole call, the map's shortest paths and the search included"
    )
    improve_seconds: float = Field(
        1.2,
        ge=0,
        description=(
            "work spent improving the searched allocation by local search, in seconds of the "
            "development machine converted to schedule evaluations and CP-SAT deterministic "
            "seconds (machine independent: the same input gives the same plan under any "
            "load); 0: the search's allocation as it is"
        ),
    )
    improve_chains: int = Field(
        2,
        ge=1,
        description=(
            "independent chains of the improvement phase, each with improve_seconds of work, "
            "run side by side in forked processes (one after another where the system cannot "
            "fork: the same plan, later); the even ones start from the searched allocation, "
            "the odd ones from the default plan; the shortest plan wins (problems of at most "
            "10 tasks, which CP-SAT takes whole, use one)"
        ),
    )
    default_plan_effort: int = Field(
        5,
        ge=0,
        description=(
            "list schedules per task and robot (at most 4 robots counted) spent improving "
            "the default plan that completes partial allocations for NSQ"
        ),
    )
    default_plan_solver: float = Field(
        0.1,
        ge=0,
        description=(
            "CP-SAT effort (deterministic seconds) spent on the default plan: the best "
            "allocation it finds over all allocations, hinted with the local-search plan, "
            "replaces that plan when its list schedule is better (0: local search only)"
        ),
    )
    default_plan_solver_arcs: int = Field(
        1500,
        ge=0,
        description=(
            "largest CP-SAT model (robot-task arcs: per robot, the square of the tasks it can "
            "do) built for the default plan; building and presolving a larger one costs more "
            "than its deterministic seconds say (6x12 problems have about 860, 10x20 4000)"
        ),
    )
    scheduler_time_limit: float = Field(
        5.0,
        gt=0,
        description=(
            "effort bound of the exact CP-SAT scheduler, in CP-SAT deterministic seconds "
            "(machine independent, so the same input always gives the same schedule)"
        ),
    )
    scheduler_resolution: float = Field(
        0.001, gt=0, description="seconds per integer time unit inside the CP-SAT model"
    )
    exact_paths: bool = Field(
        True,
        description=(
            "on polygon maps, the exact shortest paths of the core's visibility graph "
            "(ShortestPaths, shared with every planner); false: OMPL's PRM* and RRT-Connect, "
            "as grid maps always are"
        ),
    )
    motion_time_limit: float = Field(
        2.0, gt=0, description="wall-clock seconds OMPL may take to find one path"
    )
    motion_restarts: int = Field(
        3,
        ge=1,
        description="independently seeded OMPL runs per blocked query; the shortest path wins",
    )
    raster_cells: int = Field(
        20000,
        ge=100,
        description=(
            "cells of the free-space raster used to detect unreachable points before "
            "calling OMPL on polygon maps (passages narrower than one cell may count as "
            "closed); a grid map uses its own cells"
        ),
    )
    roadmap_milestones: int = Field(
        300,
        ge=10,
        description=(
            "milestones of the PRM* roadmap grown once per map (a count, not a time, so "
            "the roadmap is the same on every machine)"
        ),
    )

    @field_validator("*")
    @classmethod
    def _at_most(cls, value: Any, info: ValidationInfo) -> Any:
        top = LIMITS.get(info.field_name or "")
        if top is not None and not isinstance(value, bool) and value > top:
            raise ValueError(f"must be at most {top:g}, got {value:g}")
        if info.field_name == "scheduler_resolution" and value < 1e-6:
            raise ValueError(f"must be at least 1e-06, got {value:g}")  # finer overflows CP-SAT's integers
        return value
