"""The console's JSON API: the CLI's own JSON, clear 4xx answers, OpenAPI, the page."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from console_support import client, session

from cemrs_core.cli.main import main
from cemrs_core.plugin import load_scenario, save_scenario


def cli_json(capsys: pytest.CaptureFixture[str], *args: str) -> dict[str, Any]:
    capsys.readouterr()
    try:
        main([*args, "--format", "json", "--no-timings"])
    except SystemExit as exc:
        assert exc.code in (0, None)
    data: dict[str, Any] = json.loads(capsys.readouterr().out)
    return data


@pytest.fixture(name="make_client")
def fixture_make_client(tmp_path: Path) -> Callable[..., Any]:
    """A test client on a fresh database in the test's folder."""
    return lambda scenario=None, **defaults: client(tmp_path, scenario, **defaults)


def same_but_counters(api: dict[str, Any], cli: dict[str, Any]) -> None:
    """Equal documents, but for the path cache's hit counters: a warm server hits it more
    than a fresh CLI process does, the planner's answers being the same."""
    assert {k: v for k, v in api.items() if k != "stats"} == {k: v for k, v in cli.items() if k != "stats"}
    assert set(api["stats"]) == set(cli["stats"])


def test_plan_is_exactly_what_cemrs_plan_prints(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    c = client(tmp_path)
    sid = session(c)["id"]
    api = c.get(f"/api/sessions/{sid}/plan", params={"no_timings": True}).json()
    same_but_counters(api, cli_json(capsys, "plan", "sar-1"))


def test_a_foil_answer_is_exactly_what_cemrs_explain_prints(tmp_path: Path,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    c = client(tmp_path)
    sid = session(c)["id"]
    foil = ["dumptruck1 -> D1", "ambulance1 -> D1", "firetruck1 -/-> D1"]
    r = c.post(f"/api/sessions/{sid}/foils", params={"no_timings": True}, json={"foil": foil})
    assert r.status_code == 200 and r.headers["content-type"] == "application/json"
    args = [a for f in foil for a in ("--foil", f)]
    same_but_counters(r.json(), cli_json(capsys, "explain", "sar-1", *args))
    text = r.json()["text"]  # traits by name and amount, each coalition's sum, never a bare vector
    assert "D1 needs capacity 1150, an arm and a forklift." in text and "together capacity 7500." in text
    assert "[5000, 0, 0, 1]" not in text


def test_the_chosen_explainer_pack_and_z_answer(make_client: Any) -> None:
    c = make_client()
    installed = c.get("/api/plugins").json()
    assert "itags" in installed["planners"] and {"cemrs", "cmaoe"} <= set(installed["explainers"])
    assert "en" in installed["template_packs"]
    sid = session(c)["id"]
    state = c.put(f"/api/sessions/{sid}/choices", json={"explainer": "cmaoe", "threshold": 0.3}).json()
    assert state["choices"]["explainer"] == "cmaoe" and not state["stale"]  # S needs no new plan for that
    answer = c.post(f"/api/sessions/{sid}/foils", json={"foil": ["D3: dumptruck1 => ambulance1"]}).json()
    assert answer["explainer"] == "cmaoe" and answer["threshold"] == 0.3
    # CMAoE's own wording: the closest feasible plan (ambulance1 alone cannot cover D3), its table captioned
    assert answer["text"].startswith("The closest feasible plan that answers your question takes ")
    assert "How much less (Decrease) or more (Increase) time each robot's tasks take in it:" in answer["text"]


def test_questions_read_in_either_form(make_client: Any) -> None:
    c = make_client()
    sid = session(c)["id"]
    for text, short in [("why is Ambulance1 not assigned to d1?", "ambulance1 -> D1"),
                        ("why does firetruck2 do D1 instead of firetruck1", "D1: firetruck1 => firetruck2"),
                        ("H1 < H2", "H1 < H2")]:
        r = c.post(f"/api/sessions/{sid}/parse", json={"text": text})
        assert r.status_code == 200 and r.json()["short"] == short


def _grid_scenario(folder: Path) -> Path:
    pixels = np.full((40, 60), 255, dtype=np.uint8)
    pixels[5:30, 28:32] = 0  # a wall with a way round it
    (folder / "grid.pgm").write_bytes(b"P5\n60 40\n255\n" + pixels.tobytes())
    (folder / "grid-map.yaml").write_text("image: grid.pgm\nresolution: 1.0\norigin: [0.0, 0.0, 0.0]\n"
                                          "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    scenario = {"format": 1, "name": "walled", "traits": ["arm"], "map": {"grid": "grid-map.yaml"},
                "robot_types": {"arm": {"speed": 2, "traits": {"arm": 1}}},
                "robots": [{"name": "a1", "type": "arm", "start": [5, 20]},
                           {"name": "a2", "type": "arm", "start": [5, 25]}],
                "tasks": [{"name": "T", "origin": [50, 20], "duration": 10, "requires": {"arm": 1}}]}
    path = folder / "walled.json"
    path.write_text(json.dumps(scenario))
    return path


def test_a_grid_map_is_sent_as_its_image(tmp_path: Path) -> None:
    _grid_scenario(tmp_path)
    c = client(tmp_path)
    state = session(c, "walled.json")
    assert state["domain"]["map"]["kind"] == "grid" and state["domain"]["map"]["grid"]["width"] == 60
    png = c.get(f"/api/sessions/{state['id']}/map.png")
    assert png.status_code == 200 and png.headers["content-type"] == "image/png" and png.content[:4] == b"\x89PNG"
    route = state["plan"]["solution"]["robots"]["a1"]["legs"] or state["plan"]["solution"]["robots"]["a2"]["legs"]
    assert len(route[0]["path"]) > 2  # around the wall, as planned on the grid
    plain = session(c)
    assert c.get(f"/api/sessions/{plain['id']}/map.png").status_code == 404


def _infeasible(folder: Path) -> Path:
    path = folder / "no-stretchers.yaml"
    save_scenario(load_scenario("sar-1").with_requirement("D1", "stretcher", 3), path)
    return path


def test_an_infeasible_plan_shows_its_causes_and_refuses_foils(tmp_path: Path) -> None:
    c = client(tmp_path)
    state = session(c, str(_infeasible(tmp_path)))
    assert state["plan"]["solution"]["feasible"] is False
    assert any("D1" in line and "stretcher" in line for line in state["causes"])
    r = c.post(f"/api/sessions/{state['id']}/foils", json={"foil": ["ambulance1 -> D1"]})
    assert r.status_code == 400 and "infeasible" in r.json()["detail"]


BAD = [
    ("post", "foils", {"foil": ["nobody -> D1"]}, 400, "unknown robot 'nobody'"),
    ("post", "foils", {"foil": ["ambulanse1 -> D1"]}, 400, "did you mean 'ambulance1'"),
    ("post", "foils", {"foil": ["why oh why"]}, 400, "cannot read foil"),
    ("post", "foils", {"foil": []}, 400, "at least one question"),
    ("post", "foils", {"foil": ["D3: firetruck1 => dumptruck1"]}, 400, "firetruck1 is not assigned to D3"),
    ("post", "foils", {"question": "x"}, 422, "foil: Field required; question: unknown field"),
    ("post", "foils", "{not json", 422, "not valid JSON"),
    ("post", "edits", {"entry": "robot_types.ambulance.speed", "value": "fast"}, 422,
     "value: Input should be a valid number"),
    ("post", "edits", {"entry": "robot_types.ambulance.speed"}, 422, "value: Field required"),
    ("post", "edits", {"entry": "robot_types.hovercraft.speed", "value": 3}, 400, "unknown robot type 'hovercraft'"),
    ("post", "edits", {"entry": "tasks.D1.needs.arm", "value": 3}, 400, "expected robot_types.TYPE.speed"),
    ("post", "edits", {"entry": "robot_types.ambulance.speed", "value": -2}, 400, "robot_types.ambulance.speed = -2: "),
    ("post", "edits", {"entry": "robot_types.ambulance.speed", "value": 8}, 400, "is already 8"),
    ("post", "undo", {}, 409, "nothing to undo"),
    ("post", "assess", {"looks_correct": True}, 409, "not a study session"),
    ("put", "choices", {"planner": "astar"}, 400, "unknown planner 'astar'"),
    ("put", "choices", {"threshold": -1}, 422, "threshold: Input should be greater than or equal to 0"),
    ("get", "history/999", None, 404, "no answer 999"),
    # make fuzz found it: SQLite takes no integer past 64 bits (a 500 before)
    ("get", "history/54514579950373421056", None, 422, "n: Input should be less than or equal to"),
]


@pytest.mark.parametrize(("method", "tail", "body", "status", "says"), BAD, ids=[b[4] for b in BAD])
def test_bad_requests_get_a_clear_4xx_and_no_traceback(make_client: Any, method: str, tail: str, body: Any,
                                                         status: int, says: str) -> None:
    c = make_client()
    sid = session(c)["id"]
    url = f"/api/sessions/{sid}/{tail}"
    if isinstance(body, str):
        r = c.request(method, url, content=body, headers={"content-type": "application/json"})
    else:
        r = c.request(method, url, json=body) if body is not None else c.request(method, url)
    assert r.status_code == status, r.text
    detail = r.json()["detail"]
    assert says in detail and "\n" not in detail and "Traceback" not in r.text


def test_unknown_sessions_and_scenarios_are_named(make_client: Any, tmp_path: Path) -> None:
    c = make_client()
    r = c.get("/api/sessions/feedbeef00")
    assert r.status_code == 404 and r.json()["detail"] == "no session 'feedbeef00'"
    r = c.post("/api/sessions", json={"scenario": "sar-99"})
    assert r.status_code == 400 and "built-in: sar-1" in r.json()["detail"]
    outside = tmp_path.parent / "elsewhere.yaml"
    save_scenario(load_scenario("sar-1"), outside)
    r = c.post("/api/sessions", json={"scenario": str(outside)})  # only the server's folder is open to a page
    assert r.status_code == 400 and "not a built-in scenario nor a scenario file of" in r.json()["detail"]


def test_openapi_documents_every_route_and_its_errors(make_client: Any) -> None:
    c = make_client()
    spec = c.get("/openapi.json").json()
    assert spec["info"]["title"] == "cemrs console"
    for path in ("/api/sessions", "/api/sessions/{sid}/foils", "/api/sessions/{sid}/edits", "/api/sessions/{sid}/undo",
                 "/api/sessions/{sid}/redo", "/api/sessions/{sid}/replan", "/api/sessions/{sid}/save",
                 "/api/sessions/{sid}/assess", "/api/sessions/{sid}/finish", "/api/sessions/{sid}/plan"):
        assert path in spec["paths"], path
    for path, ops in spec["paths"].items():
        for op in ops.values():
            assert op.get("summary"), path
            assert {"400", "404", "409", "422"} <= set(op["responses"]), path
    assert "FoilIn" in spec["components"]["schemas"] and "EditIn" in spec["components"]["schemas"]
    assert c.get("/docs").status_code == 200


def test_the_page_and_its_files_are_served(make_client: Any) -> None:
    c = make_client()
    page = c.get("/")
    assert page.status_code == 200 and "System Solution" in page.text and "User Sandbox" in page.text
    js = c.get("/static/js/app.js")
    assert js.status_code == 200 and "javascript" in js.headers["content-type"]
    assert c.get("/static/css/console.css").status_code == 200


def test_sessions_are_independent_and_listed_newest_first(make_client: Any) -> None:
    c = make_client()
    a, b = session(c)["id"], session(c, "sar-2")["id"]
    c.post(f"/api/sessions/{a}/edits", json={"entry": "robot_types.ambulance.speed", "value": 4})
    assert c.get(f"/api/sessions/{a}").json()["domain"]["robot_types"]["ambulance"]["speed"] == 4
    assert c.get(f"/api/sessions/{b}").json()["domain"]["robot_types"]["ambulance"]["speed"] == 8
    listed = [s["id"] for s in c.get("/api/sessions").json()["sessions"]]
    assert listed == [a, b]  # a changed last
    resumed = c.post("/api/sessions", json={"scenario": "sar-2", "resume": True}).json()
    assert resumed["id"] == b


def test_diagnose_finds_the_value_that_makes_the_foil_win(tmp_path: Path) -> None:
    save_scenario(load_scenario("sar-1").with_speed("ambulance", 2), tmp_path / "slow.yaml")  # a wrong speed
    c = client(tmp_path)
    state = session(c, "slow.yaml")
    assert state["diagnose"]["available"]
    sid = state["id"]
    r = c.post(f"/api/sessions/{sid}/diagnose", json={"foil": ["ambulance1 -> B1", "firetruck2 -/-> B1"]})
    assert r.status_code == 200, r.text
    doc = r.json()
    assert doc["mode"] == "foil" and doc["system"] == state["plan"]["solution"]
    wins = [[ch["entry"] for ch in cand["changes"]] for cand in doc["candidates"] if cand["success"]]
    assert ["robot_types.ambulance.speed"] in wins and "ambulance" in doc["text"]
    last = c.get(f"/api/sessions/{sid}").json()["diagnose"]["last"]
    assert last["asked"] == ["ambulance1 -> B1", "firetruck2 -/-> B1"] and last["text"] == doc["text"]
    r = c.post(f"/api/sessions/{sid}/diagnose", json={"foil": []})
    assert r.status_code == 400 and "give the foil" in r.json()["detail"]
