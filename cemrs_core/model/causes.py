"""Causes: why a solution is infeasible, one model per kind.

A *cause* is one reason a solution cannot exist. A solution's ``causes`` (the JSON key
``infeasibility``, kept by the stable contract) lists them. Every planner and explainer
reports causes with these models, so the text, the JSON and the checks agree.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

XY = tuple[float, float]


class _Cause(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


class TraitDeficit(_Cause):
    """Task not covered: the coalition provides less of a trait than the task requires."""

    kind: Literal["trait_deficit"] = "trait_deficit"
    task: str
    trait: str
    required: float
    provided: float
    coalition: list[str]


class EmptyCoalition(_Cause):
    """Task not covered because no robot is assigned to it at all."""

    kind: Literal["empty_coalition"] = "empty_coalition"
    task: str


class PrecedenceViolation(_Cause):
    """``before`` must finish before ``after`` starts, and an asked order says otherwise.

    ``cycle`` lists the tasks from ``before`` round to ``after`` when the contradiction
    runs through more than that one pair of the task network (or through another order).
    """

    kind: Literal["precedence"] = "precedence"
    before: str
    after: str
    cycle: list[str] | None = None


class NoMotionPlan(_Cause):
    """A robot cannot reach a point it would have to travel to."""

    kind: Literal["no_motion_plan"] = "no_motion_plan"
    robot: str
    from_: XY = Field(alias="from")
    to: XY
    task: str | None = None


class SearchLimit(_Cause):
    """The planner stopped at one of its own limits before it found a plan: ``what`` names
    the limit (``time`` in seconds, ``nodes`` expanded, ...) and ``limit`` its value."""

    kind: Literal["search_limit"] = "search_limit"
    what: str
    limit: float


Cause = Annotated[
    TraitDeficit | EmptyCoalition | PrecedenceViolation | NoMotionPlan | SearchLimit, Field(discriminator="kind")
]
CauseType = TraitDeficit | EmptyCoalition | PrecedenceViolation | NoMotionPlan | SearchLimit


def describe_cause(cause: CauseType) -> str:
    """One plain sentence for a cause (what ``cemrs plan`` prints)."""
    if isinstance(cause, TraitDeficit):
        return (f"{cause.task} needs {cause.trait} {cause.required:g} but "
                f"[{', '.join(cause.coalition)}] provide {cause.provided:g}")
    if isinstance(cause, EmptyCoalition):
        return f"{cause.task} has no robot assigned"
    if isinstance(cause, PrecedenceViolation):
        return f"{cause.before} must finish before {cause.after} starts"
    if isinstance(cause, SearchLimit):
        unit = " s" if cause.what == "time" else ""
        return f"the planner stopped at its {cause.what} limit ({cause.limit:g}{unit}) before it found a plan"
    return f"{cause.robot} has no path from {list(cause.from_)} to {list(cause.to)}"


def cause_key(cause: CauseType) -> tuple[object, ...]:
    """What makes two causes the same, whatever else they carry."""
    if isinstance(cause, TraitDeficit):
        return (cause.kind, cause.task, cause.trait)
    if isinstance(cause, EmptyCoalition):
        return (cause.kind, cause.task)
    if isinstance(cause, PrecedenceViolation):
        return (cause.kind, cause.before, cause.after)
    if isinstance(cause, SearchLimit):
        return (cause.kind, cause.what)
    return (cause.kind, cause.robot, tuple(cause.from_), tuple(cause.to))


def merge_causes(*lists: list[CauseType] | tuple[CauseType, ...]) -> list[CauseType]:
    """The causes of every list in order, the first of equal causes kept."""
    seen: set[tuple[object, ...]] = set()
    out: list[CauseType] = []
    for causes in lists:
        for cause in causes:
            key = cause_key(cause)
            if key not in seen:
                seen.add(key)
                out.append(cause)
    return out
