"""Sessions: open one, read it, change its choices, save its D, read its log."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, Request, Response

from cemrs_console.api.common import console, json_of
from cemrs_console.api.models import ERRORS, ChoicesIn, NewSession, SaveIn, SaveOut, SessionState, json_doc
from cemrs_console.errors import NotFound
from cemrs_console.views import grid_png
from cemrs_console.words import labels as pack_labels

router = APIRouter(prefix="/api", responses=ERRORS)


@router.get("/plugins", tags=["meta"], summary="What can be chosen")
def plugins(request: Request) -> dict[str, Any]:
    """Planners, explainers and template packs installed (as `cemrs plugins` lists them), the
    defaults of new sessions, and whether the core's diagnosis is there."""
    c = console(request)
    return {**c.engines.installed(), "defaults": c.config.defaults.to_json(), "diagnose": c.diagnose_available}


@router.get("/labels/{pack}", tags=["meta"], summary="The page's labels in a template pack's words")
def labels(pack: str, request: Request) -> dict[str, Any]:
    """`labels`: every key the page uses, from the pack's `console_labels` template, the English
    pack's text where the pack has none (those keys are `missing`); `problems`: one line for
    each part of the pack's template that was refused (the page then reads English there)."""
    c = console(request)
    return pack_labels(c.plugins, pack, c.config.template_dir)


@router.get("/scenarios", tags=["meta"], summary="Scenarios a session may open")
def scenarios(request: Request) -> dict[str, Any]:
    """The format-1 files of the server's folder (`study`: it has a truth block) and the
    built-in scenarios; `served` is the SCENARIO the server was started with."""
    c = console(request)
    served = c.scenarios.resolve(c.config.scenario) if c.config.scenario is not None else None
    return {"served": served, "scenarios": c.scenarios.available()}


@router.get("/sessions", tags=["sessions"], summary="Every session in the database")
def list_sessions(request: Request) -> dict[str, Any]:
    return {"sessions": console(request).store.sessions()}


@router.post("/sessions", tags=["sessions"], summary="Open a session", response_model=SessionState)
def new_session(body: NewSession, request: Request) -> dict[str, Any]:
    """Plans S for the scenario with the chosen plugins (or reopens the newest unfinished
    session of the scenario with `resume`). A scenario with a truth block opens in study
    mode, its truth kept on the server."""
    c = console(request)
    ws = c.create(body.scenario, body.label, body.resume, planner=body.planner, explainer=body.explainer,
                  templates=body.templates, threshold=body.threshold, seed=body.seed)
    return c.state(ws)


@router.get("/sessions/{sid}", tags=["sessions"], summary="A session's state", response_model=SessionState)
def get_session(sid: str, request: Request) -> dict[str, Any]:
    c = console(request)
    return c.state(c.workspace(sid))


@router.get("/sessions/{sid}/plan", tags=["sessions"], summary="S, as the CLI prints it",
            responses=json_doc("`cemrs plan SCENARIO --format json` for the session's D and planner "
                               "(see docs/reference/json.md)"), response_model=None)
def get_plan(sid: str, request: Request, no_timings: bool = False) -> Response:
    c = console(request)
    ws = c.workspace(sid)
    with ws.lock:
        doc = ws.plan_doc(no_timings)
    return json_of(doc)


@router.put("/sessions/{sid}/choices", tags=["sessions"], summary="Choose the planner, explainer, pack, Z",
            response_model=SessionState)
def choose(sid: str, body: ChoicesIn, request: Request) -> dict[str, Any]:
    """Not in study mode: a study session keeps the condition it started with."""
    c = console(request)
    ws = c.workspace(sid)
    ws.choose(**body.model_dump())
    return c.state(ws)


@router.post("/sessions/{sid}/save", tags=["repair"], summary="Save the repaired D", response_model=SaveOut)
def save(sid: str, body: SaveIn, request: Request) -> dict[str, Any]:
    """Writes D over the scenario file (a built-in scenario: NAME.yaml beside the database)
    through a temporary file and a rename. An existing file needs `confirm` (else 409); the
    session's first overwrite keeps the file as it was as `.bak`."""
    c = console(request)
    return c.workspace(sid).save(c.scenarios, body.confirm)


@router.get("/sessions/{sid}/log", tags=["sessions"], summary="Every event of a session, with its time")
def log(sid: str, request: Request) -> dict[str, Any]:
    """Plans, edits, undos, redos, foils with their answers, choices, study answers and
    saves, in order; `at` is seconds since the epoch."""
    c = console(request)
    ws = c.workspace(sid)
    return {"id": ws.id, "scenario": ws.row.scenario, "label": ws.row.label, "created": ws.row.created,
            "events": [{"seq": e.seq, "at": e.at, "kind": e.kind, "data": e.data} for e in c.store.events(sid)]}


@router.get("/sessions/{sid}/map.png", tags=["sessions"], summary="The occupancy grid as an image",
            responses={200: {"content": {"image/png": {}}}, **ERRORS}, response_class=Response)
def map_png(sid: str, request: Request) -> Response:
    ws = console(request).workspace(sid)
    data = grid_png(ws.domain.map)
    if data is None:
        raise NotFound(f"session '{sid}': its map is no occupancy grid")
    return Response(content=data, media_type="image/png", headers={"Cache-Control": "max-age=3600"})
