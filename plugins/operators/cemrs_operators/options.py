"""The operators' options, set as ``cemrs study --operator NAME:key=value,...``.

The human's defaults are a plausible simulated person, not fitted to the paper's study
(whose participants fixed 62.7% of the injected errors with CE-MRS and made 1.33
extraneous corrections on average): it misses one wrong value in five each time one is
shown, and slips on one answer in ten. ``docs/operators.md`` gives the reasoning.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

DEFAULT_PATIENCE = 20
DEFAULT_NOTICE = 0.8
DEFAULT_EXTRANEOUS = 0.1
# Off by default: a diagnosis does not depend on the explainer, so it would blur a comparison of explainers.
_DIAGNOSE_HELP = ("after a foil whose answer shows no wrong value, consult cemrs diagnose on the same foil "
                  "(on D itself when S is infeasible) and read the values it names (false: explanations only, "
                  "so that a study compares explainers alone)")
_PATIENCE_HELP = ("most foils the operator asks in one scenario before it gives up (its own limit; the study "
                  "harness's budget caps every operator alike, and whichever is smaller ends the asking)")


class ExpectantOptions(BaseModel):
    """The expectant operator notices every wrong value shown to it and changes nothing else."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    patience: int = Field(DEFAULT_PATIENCE, ge=0, description=_PATIENCE_HELP)
    diagnose: bool = Field(False, description=_DIAGNOSE_HELP)


class HumanOptions(BaseModel):
    """The expectant operator's strategy, with a person's misses and slips (seeded)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    patience: int = Field(DEFAULT_PATIENCE, ge=0, description=_PATIENCE_HELP)
    diagnose: bool = Field(False, description=_DIAGNOSE_HELP)
    notice: float = Field(
        DEFAULT_NOTICE, ge=0.0, le=1.0,
        description=("chance of noticing each revealed value that differs from the true one, every time "
                     "it is shown (a miss can be caught when it is shown again)"),
    )
    extraneous: float = Field(
        DEFAULT_EXTRANEOUS, ge=0.0, le=1.0,
        description=("chance, per answer read, of changing one revealed value that is right to a wrong one "
                     "(a 0/1 trait flipped, an amount or speed halved or doubled)"),
    )
