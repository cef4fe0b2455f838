"""The explainer's options, ``--explainer-opt key=value``."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from cemrs_core.plugin import DEFAULTS

TIME_LIMIT = DEFAULTS.answer_time_limit  # s, the default of ``time_limit``


class CemrsOptions(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    style: Literal["detailed", "paper"] = Field(
        "detailed", description="detailed: travel, waiting and what held a task too; paper: Table III's wording only")
    nearest: bool = Field(
        True, description=("for an infeasible foil, also find the nearest feasible plan that keeps the "
                           "questions and compare it with S (worded in the detailed style)"))
    time_limit: float = Field(
        TIME_LIMIT, gt=0, le=DEFAULTS.max_time_limit,
        description=("wall-clock seconds for the whole answer, the planner calls for the foil and the "
                     "nearest plan included: out of time before S' the answer is refused; during the "
                     "nearest plan's search, the nearest found so far"))
