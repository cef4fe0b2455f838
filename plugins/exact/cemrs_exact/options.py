"""The exact planner's options, settable from the command line as ``--planner-opt key=value``.

Upper limits as ITAGS has them (issue 14): a time is at most a day (an hour for a foil's
ordering), and ``resolution`` at least 1e-6 s, since finer units overflow CP-SAT's
integers on a long horizon.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

from cemrs_core.plugin import DEFAULTS


class ExactOptions(BaseModel):
    """Every knob of the exact planner. Values given as strings (from the CLI) are converted."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    time_limit: float = Field(
        30.0, gt=0, le=DEFAULTS.max_time_limit,
        description=(
            "wall-clock seconds for the whole call, the map's shortest paths and the hint "
            "included (a foil's completion too); CP-SAT gets what they leave (a result then "
            "depends on the machine's speed and load)"
        ),
    )
    deterministic_time: float = Field(
        20.0, gt=0, le=86_400,
        description=(
            "CP-SAT effort bound in its deterministic seconds (machine independent): when it "
            "stops the solver before time_limit, the same input gives the same plan anywhere"
        ),
    )
    workers: int = Field(
        2, ge=1,
        description=(
            "CP-SAT subsolvers, interleaved in one thread so that the search stays "
            "deterministic (more: a broader portfolio, each one slower)"
        ),
    )
    hint: str = Field(
        "itags",
        description="the planner whose plan CP-SAT starts from ('' for none: CP-SAT alone)",
    )
    complete_time_limit: float = Field(
        5.0, gt=0, le=3_600,
        description="wall-clock seconds CP-SAT may spend ordering a foil's fixed allocation (within time_limit)"
    )
    complete_deterministic_time: float = Field(
        2.0, gt=0, le=3_600, description="CP-SAT deterministic seconds for ordering a foil's fixed allocation"
    )
    resolution: float = Field(
        0.01, ge=1e-6, le=60,
        description=(
            "seconds per integer time unit in the model; times are rounded down there, so "
            "its bound stays a lower bound, and every reported time is exact"
        ),
    )
