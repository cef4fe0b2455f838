"""CMAoE's options, settable from the command line as ``--explainer-opt key=value``."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from cemrs_core.plugin import DEFAULTS


class CmaoeOptions(BaseModel):
    """Bounds of the search for S'. Within them the search is exact (see the docs)."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    style: Literal["detailed", "paper"] = Field(
        "detailed", description=("detailed: the operator's wording; paper: the baseline's wording in the "
                                 "CE-MRS paper (\"Error in foil. Cannot Run\" when no solution satisfies P)"))

    max_repairs: int | None = Field(
        None, ge=0,
        description=("most allocation entries the search may change beyond those P fixes "
                     "(default: no limit); a bound makes the answer 'bounded'"),
    )
    max_schedules: int = Field(
        5000, ge=1,
        description="most candidate allocations handed to the planner's scheduler",
    )
    max_allocations: int = Field(
        2_000_000, ge=1,
        description="most coalitions whose coverage is tested (with Q and Y*) while enumerating",
    )
    time_limit: float = Field(
        DEFAULTS.answer_time_limit, gt=0, le=DEFAULTS.max_time_limit,
        description=("wall-clock seconds for the whole answer, the planner's completions included: "
                     "past it the search stops as at a bound, with the best S' found so far; an answer "
                     "refused when P's direct application itself was not completed in time"),
    )
