"""No stale repair, through the API: every answer is bound to the revision of D and the plan S
it was computed on; an undo back to a D already planned brings its S back without a replan;
an S' better than S can be adopted as S, and all of it survives a restart."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from conftest import BETTER, WEAK
from console_support import TestClient, client, config, corrupt, crane_scenario, plugins, post, session

from cemrs_console.app import create_app

SPEED = "robot_types.ambulance.speed"



def crane(folder: Path) -> TestClient:
    """A server whose planner misses the better plan of crane.yaml."""
    crane_scenario(folder)
    return TestClient(create_app(dataclasses.replace(config(folder), planner_options=WEAK), plugins()))


def test_each_d_has_a_revision_and_an_earlier_d_its_earlier_number(tmp_path: Path) -> None:
    c = client(tmp_path)
    state = session(c)
    sid = state["id"]
    assert state["revision"] == 0
    revisions = [post(c, sid, *step)["revision"] for step in (
        ("edits", {"entry": SPEED, "value": 5}), ("edits", {"entry": SPEED, "value": 6}), ("undo", None),
        ("redo", None), ("edits", {"entry": "tasks.D1.requires.capacity", "value": 600}),
        ("edits", {"entry": "tasks.D1.requires.capacity", "value": 1150}))]
    # 5 m/s, 6 m/s, back to 5 (undo), 6 again (redo), a new D, and D1 set back: the D of revision 2
    assert revisions == [1, 2, 1, 2, 3, 2]


def test_an_undo_back_to_a_planned_d_brings_its_plan_back_without_a_replan(tmp_path: Path) -> None:
    c = client(tmp_path)
    first = session(c)
    sid = first["id"]
    post(c, sid, "edits", {"entry": SPEED, "value": 2})
    replanned = post(c, sid, "replan")
    assert replanned["plan"]["solution"] != first["plan"]["solution"]
    undone = post(c, sid, "undo")
    assert not undone["stale"] and undone["plan"]["solution"] == first["plan"]["solution"]
    assert undone["solution_id"] == first["solution_id"]
    redone = post(c, sid, "redo")  # the D replanned a moment ago: its S, again with no replan
    assert not redone["stale"] and redone["plan"]["solution"] == replanned["plan"]["solution"]
    assert c.post(f"/api/sessions/{sid}/foils", json={"foil": ["ambulance1 -> D1"]}).status_code == 200
    again = client(tmp_path).get(f"/api/sessions/{sid}").json()  # a restarted server knows the same
    assert again == c.get(f"/api/sessions/{sid}").json()


def test_every_answer_names_the_revision_and_the_plan_it_was_computed_on(tmp_path: Path) -> None:
    c = client(tmp_path)
    state = session(c)
    sid = state["id"]
    post(c, sid, "foils", {"foil": ["ambulance1 -> D1"]})
    post(c, sid, "edits", {"entry": SPEED, "value": 2})
    state = post(c, sid, "replan")
    post(c, sid, "foils", {"foil": ["ambulance1 -> D1"]})
    history = c.get(f"/api/sessions/{sid}/history").json()["history"]
    assert [(h["revision"], h["solution"] == state["solution_id"]) for h in history] == [(0, False), (1, True)]


def test_an_s_prime_better_than_s_is_adopted_and_stays_adopted(tmp_path: Path) -> None:
    c = crane(tmp_path)
    state = session(c, "crane.yaml")
    sid = state["id"]
    assert state["plan"]["solution"]["allocation"] == {"L1": ["crane1"]}
    answer = post(c, sid, "foils", {"foil": BETTER})
    assert answer["details"]["better_than_system"]
    n = c.get(f"/api/sessions/{sid}").json()["history"][-1]["n"]
    adopted = post(c, sid, "adopt", {"answer": n})
    assert adopted["plan"]["solution"] == answer["foil_solution"] and not adopted["stale"]
    assert adopted["plan"]["planner"] == "itags (S′ of answer 1 adopted)" and adopted["adopted"] == n
    kinds = [e["kind"] for e in c.get(f"/api/sessions/{sid}/log").json()["events"]]
    assert kinds == ["plan", "foil", "adopt"]
    r = c.post(f"/api/sessions/{sid}/adopt", json={"answer": n})  # S is that S' now: the answer no longer holds
    assert r.status_code == 409 and "computed for another D or S" in r.json()["detail"]
    assert crane(tmp_path).get(f"/api/sessions/{sid}").json() == c.get(f"/api/sessions/{sid}").json()
    # an edit and its undo: the adopted S is the plan of that D, and comes back with it
    post(c, sid, "edits", {"entry": "robot_types.van.speed", "value": 5})
    assert post(c, sid, "undo")["plan"]["planner"] == "itags (S′ of answer 1 adopted)"


def test_only_a_current_better_s_prime_is_adopted(tmp_path: Path) -> None:
    c = crane(tmp_path)
    sid = session(c, "crane.yaml")["id"]
    post(c, sid, "foils", {"foil": ["van1 -> L1"]})  # crane1 and van1 together: slower than S
    post(c, sid, "foils", {"foil": BETTER})
    worse, better = (h["n"] for h in c.get(f"/api/sessions/{sid}").json()["history"])
    r = c.post(f"/api/sessions/{sid}/adopt", json={"answer": worse})
    assert r.status_code == 409 and "does not find S′ better than S" in r.json()["detail"]
    post(c, sid, "edits", {"entry": "robot_types.van.speed", "value": 9})
    r = c.post(f"/api/sessions/{sid}/adopt", json={"answer": better})
    assert r.status_code == 409 and "ask again before adopting" in r.json()["detail"]
    r = c.post(f"/api/sessions/{sid}/adopt", json={"answer": 999})
    assert r.status_code == 404 and "no answer 999" in r.json()["detail"]


def test_a_study_session_keeps_the_planners_plan(tmp_path: Path) -> None:
    corrupt(tmp_path, "study.yaml")
    c = client(tmp_path)
    sid = session(c, "study.yaml")["id"]
    post(c, sid, "assess", {"looks_correct": False})
    post(c, sid, "foils", {"foil": ["ambulance1 -> D1"]})
    n = c.get(f"/api/sessions/{sid}").json()["history"][-1]["n"]
    r = c.post(f"/api/sessions/{sid}/adopt", json={"answer": n})
    assert r.status_code == 409 and "study session keeps the planner's plan" in r.json()["detail"]


def test_the_last_diagnosis_names_its_revision(tmp_path: Path) -> None:
    c = crane(tmp_path)
    sid = session(c, "crane.yaml")["id"]
    post(c, sid, "diagnose", {"foil": ["crane1 -/-> L1", "van1 -> L1"]})
    state = post(c, sid, "edits", {"entry": "robot_types.van.speed", "value": 9})
    last = state["diagnose"]["last"]
    assert last["revision"] == 0 and state["revision"] == 1
