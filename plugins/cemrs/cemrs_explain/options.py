"""The explainer's options, ``--explainer-opt key=value``."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class CemrsOptions(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    style: Literal["detailed", "paper"] = Field(
        "detailed", description="detailed: travel, waiting and what held a task too; paper: Table III's wording only")
    nearest: bool = Field(
        True, description=("for an infeasible foil, also find the nearest feasible plan that keeps the "
                           "questions and compare it with S (worded in the detailed style)"))
