"""Request bodies and documented responses of the console's JSON API (see ``/docs``)."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field


class _In(BaseModel):
    model_config = ConfigDict(extra="forbid")


class NewSession(_In):
    """A session on a scenario: a built-in name or a file of the server's folder."""

    scenario: str | None = Field(None, description="Default: the scenario the server was started with, else sar-1.")
    label: str = Field("", max_length=200, description="Free text: the operator's or participant's name.")
    planner: str | None = None
    explainer: str | None = None
    templates: str | None = Field(None, description="Template pack of the explanation text.")
    threshold: float | None = Field(None, ge=0, allow_inf_nan=False, description="Critical-factor threshold Z.")
    seed: int | None = Field(None, ge=0, le=2**31 - 1)
    resume: bool = Field(False, description="Reopen the newest unfinished session of the scenario, if any.")


class ChoicesIn(_In):
    """Only the fields given change; a new planner or seed makes S out of date."""

    planner: str | None = None
    explainer: str | None = None
    templates: str | None = None
    threshold: float | None = Field(None, ge=0, allow_inf_nan=False)
    seed: int | None = Field(None, ge=0, le=2**31 - 1)


class FoilIn(_In):
    foil: list[str] = Field(description="Questions, short ('firetruck1 -> D1') or question form; one foil together.",
                            examples=[["ambulance1 -> D1", "firetruck1 -/-> D1"]], max_length=50)


class AdoptIn(_In):
    answer: int = Field(ge=0, le=2**63 - 1, description="The answer's event number (`n` in the history).")


class DiagnoseIn(_In):
    foil: list[str] = Field(default_factory=list, max_length=50,
                            description="The foil whose win is sought (none needed when S is infeasible).")
    budget: int = Field(600, ge=1, le=20_000, description="Most planner calls the search may make.")


class ParseIn(_In):
    text: str = Field(max_length=500, examples=["D3: dumptruck1 => firetruck2"])


class ParsedOut(BaseModel):
    question: dict[str, Any] = Field(description="The question as the CLI's JSON ``foil`` lists it.")
    short: str = Field(description="The same question in the short syntax.")
    text: str = Field(description="The question in words.")


class EditIn(_In):
    entry: str = Field(description="robot_types.TYPE.speed, robot_types.TYPE.traits.TRAIT or tasks.TASK.requires.TRAIT",
                       examples=["robot_types.ambulance.speed"], max_length=300)
    value: float = Field(allow_inf_nan=False, examples=[8])


class AnswerIn(_In):
    looks_correct: bool = Field(description="The answer to 'Does this plan look correct?'.")


class SaveIn(_In):
    confirm: bool = Field(False, description="Overwrite an existing file (answered 409 without it).")


class SaveOut(BaseModel):
    path: str
    backup: str | None = Field(description="Where the file as it was is kept (its first overwrite by the session).")


class Problem(BaseModel):
    detail: str = Field(description="What is wrong, in one line.")


class SessionState(BaseModel):
    """One session as a page draws it (the fields of ``views.state``)."""

    id: str
    version: int = Field(description="The number of the session's last event: tabs compare it.")
    scenario: str
    label: str
    created: float
    choices: dict[str, Any]
    domain: dict[str, Any] = Field(description="D as it is now: types, robots, tasks, map (never the truth).")
    plan: dict[str, Any] | None = Field(description="S, exactly as `cemrs plan --format json` prints it.")
    causes: list[str] = Field(description="Why S is infeasible, one line each (empty when feasible).")
    stale: bool = Field(description="D or the planner changed since S was planned: replan before a foil.")
    revision: int = Field(description="D's revision: 0 as loaded, the next number for each D not had before, "
                                      "an earlier D's number when D is that D again (an undo).")
    solution_id: str | None = Field(description="S by its content; each history item names the revision and "
                                                "the S it was computed on.")
    adopted: int | None = Field(description="S is the S' of this answer (its `n`), adopted; null for a planned S.")
    edits: dict[str, Any] = Field(description="done (oldest first) and undone (next redo first) edits.")
    history: list[dict[str, Any]] = Field(description="Each foil asked: n, at, foil, text, feasible, error, ...")
    study: dict[str, Any] | None = Field(description="Study mode: whether assessed and finished; null otherwise.")
    save: dict[str, Any]
    diagnose: dict[str, Any]


ERRORS: dict[int | str, dict[str, Any]] = {
    400: {"model": Problem, "description": "Something named does not exist, or D's rules refuse a value."},
    404: {"model": Problem, "description": "No such session or answer."},
    409: {"model": Problem, "description": "The session cannot take this now (S out of date, a study question "
                                           "to answer first, a file to confirm)."},
    422: {"model": Problem, "description": "The body is not of the documented shape."},
}


def json_doc(description: str) -> dict[int | str, dict[str, Any]]:
    """The documented 200 of an endpoint that answers with the CLI's JSON."""
    return {200: {"description": description, "content": {"application/json": {"schema": {"type": "object"}}}},
            **ERRORS}
