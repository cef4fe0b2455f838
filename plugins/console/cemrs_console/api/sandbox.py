"""The User Sandbox: read a question, answer a foil, the history of answers."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Path, Request, Response

from cemrs_console.api.common import console, json_of, json_text
from cemrs_console.api.models import ERRORS, AdoptIn, DiagnoseIn, FoilIn, ParsedOut, ParseIn, SessionState, json_doc
from cemrs_console.errors import NotFound
from cemrs_core.plugin import short_form

router = APIRouter(prefix="/api/sessions/{sid}", tags=["sandbox"], responses=ERRORS)


@router.post("/parse", summary="Read one question", response_model=ParsedOut)
def parse(sid: str, body: ParseIn, request: Request) -> dict[str, Any]:
    """The question a text names, checked against D (a typo is a 400 naming the closest name)."""
    q = console(request).workspace(sid).parse(body.text)
    return {"question": q.model_dump(mode="json"), "short": short_form(q), "text": q.question()}


@router.post("/foils", summary="Answer a foil",
             responses=json_doc("`cemrs explain SCENARIO --foil ... --format json` for the session's D, S, "
                                "explainer, pack and Z (see docs/reference/json.md)"), response_model=None)
def ask(sid: str, body: FoilIn, request: Request, no_timings: bool = False) -> Response:
    """The questions together are one foil, applied in order. S must be current (409 after an
    edit until replanned); in study mode, once "Does this plan look correct?" is answered. A
    question the explainer refuses is a 400 and is kept in the history, as the study counts it."""
    return json_text(console(request).workspace(sid).ask(body.foil, no_timings))


@router.get("/history", summary="The foils asked, oldest first")
def history(sid: str, request: Request) -> dict[str, Any]:
    ws = console(request).workspace(sid)
    with ws.lock:
        return {"history": list(ws.history)}


@router.get("/history/{n}", summary="One answer again", response_model=None,
            responses=json_doc("The answer as `POST /foils` gave it"))
def answer(sid: str, n: Annotated[int, Path(ge=0, le=2**63 - 1, description="The answer's event number")],
           request: Request) -> Response:
    found = console(request).workspace(sid).answer(n)
    if found is None:
        raise NotFound(f"session '{sid}' has no answer {n}")
    return json_of(found)


@router.post("/adopt", summary="Make an answer's S' the plan S", response_model=SessionState)
def adopt(sid: str, body: AdoptIn, request: Request) -> dict[str, Any]:
    """When an answer found S' better than S (`details.better_than_system`), for D and S as
    they are now: S' becomes S (the plan's `planner` says it was adopted). Kept in the
    session's events; not in study mode."""
    c = console(request)
    ws = c.workspace(sid)
    ws.adopt(body.answer)
    return c.state(ws)


@router.post("/diagnose", summary="Which values of D would make the foil win",
             responses=json_doc("`cemrs diagnose SCENARIO --foil ... --format json` for the session's D and S"),
             response_model=None)
def diagnose(sid: str, body: DiagnoseIn, request: Request) -> Response:
    """The core's model reconciliation: single values of D, then pairs, under which the foil
    is feasible and no longer than S (with an infeasible S: the values that make D feasible).
    Holds the planner for up to `budget` planner calls; not in study mode."""
    return json_of(console(request).workspace(sid).diagnose(body.foil, body.budget))
