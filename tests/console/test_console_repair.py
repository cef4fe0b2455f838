"""Repairing D one value at a time: edits, undo and redo, replanning, saving atomically."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from console_support import client, post, session

from cemrs_core.app import Plugins
from cemrs_core.plugin import load_scenario, save_scenario

SPEED = "robot_types.ambulance.speed"



def speed(state: dict[str, Any]) -> float:
    value: float = state["domain"]["robot_types"]["ambulance"]["speed"]
    return value


def test_an_edit_makes_s_out_of_date_until_replanned_or_undone(tmp_path: Path) -> None:
    c = client(tmp_path)
    state = session(c)
    sid, before = state["id"], state["plan"]["solution"]
    state = post(c, sid, "edits", {"entry": SPEED, "value": 2})
    assert speed(state) == 2 and state["stale"]
    assert state["edits"]["done"][0] | {"at": 0} == {"entry": SPEED, "before": 8.0, "after": 2.0, "at": 0}
    r = c.post(f"/api/sessions/{sid}/foils", json={"foil": ["ambulance1 -> D1"]})
    assert r.status_code == 409 and "replan" in r.json()["detail"]
    state = post(c, sid, "undo")
    assert speed(state) == 8 and not state["stale"]  # D is again the D that S was planned for
    assert state["plan"]["solution"] == before
    assert c.post(f"/api/sessions/{sid}/foils", json={"foil": ["ambulance1 -> D1"]}).status_code == 200


def test_replanning_gives_the_plan_cemrs_plan_gives_for_the_repaired_d(tmp_path: Path) -> None:
    c = client(tmp_path)
    sid = session(c)["id"]
    post(c, sid, "edits", {"entry": SPEED, "value": 2})
    state = post(c, sid, "replan")
    assert not state["stale"]
    repaired = load_scenario("sar-1").with_speed("ambulance", 2)
    expected = Plugins.load().pipeline("itags", None).plan(repaired).to_json()
    assert state["plan"]["solution"] == expected
    assert state["plan"]["solution"]["makespan"] != session(c)["plan"]["solution"]["makespan"]


def test_undo_and_redo_walk_the_edit_log(tmp_path: Path) -> None:
    c = client(tmp_path)
    sid = session(c)["id"]
    post(c, sid, "edits", {"entry": SPEED, "value": 5})
    post(c, sid, "edits", {"entry": "tasks.D1.requires.capacity", "value": 600})
    state = post(c, sid, "undo")
    assert state["domain"]["tasks"][0]["requires"][0] == 1150 and speed(state) == 5
    state = post(c, sid, "undo")
    assert speed(state) == 8 and [e["entry"] for e in state["edits"]["undone"]] == [SPEED, "tasks.D1.requires.capacity"]
    state = post(c, sid, "redo")
    assert speed(state) == 5 and len(state["edits"]["undone"]) == 1
    state = post(c, sid, "edits", {"entry": "robot_types.firetruck.traits.arm", "value": 0})
    assert state["edits"]["undone"] == []  # a new edit drops what could have been redone
    r = c.post(f"/api/sessions/{sid}/redo")
    assert r.status_code == 409 and r.json()["detail"] == "nothing to redo"


def test_saving_a_builtin_scenario_writes_beside_the_database(tmp_path: Path) -> None:
    c = client(tmp_path)
    sid = session(c)["id"]
    target = tmp_path / "sar-1.yaml"
    post(c, sid, "edits", {"entry": SPEED, "value": 6})
    assert post(c, sid, "save") == {"path": str(target), "backup": None}  # nothing was there: no confirm
    assert load_scenario(target).robot_types["ambulance"].speed == 6
    post(c, sid, "edits", {"entry": SPEED, "value": 7})
    r = c.post(f"/api/sessions/{sid}/save", json={})
    assert r.status_code == 409 and r.json()["confirm"] is True and "exists; confirm" in r.json()["detail"]
    assert load_scenario(target).robot_types["ambulance"].speed == 6  # not overwritten without a confirmation
    post(c, sid, "save", {"confirm": True})
    assert load_scenario(target).robot_types["ambulance"].speed == 7
    assert sorted(p.name for p in tmp_path.iterdir() if "sar-1" in p.name) == ["sar-1.yaml"]  # no .tmp left


def test_saving_over_a_file_keeps_the_original_as_bak(tmp_path: Path) -> None:
    scenario = tmp_path / "town.yaml"
    save_scenario(load_scenario("sar-1"), scenario)
    original = scenario.read_bytes()
    c = client(tmp_path, str(scenario))
    sid = session(c, "town.yaml")["id"]
    post(c, sid, "edits", {"entry": SPEED, "value": 5})
    r = c.post(f"/api/sessions/{sid}/save", json={})
    assert r.status_code == 409 and "town.yaml.bak" in r.json()["detail"]
    assert scenario.read_bytes() == original
    saved = post(c, sid, "save", {"confirm": True})
    bak = tmp_path / "town.yaml.bak"
    assert saved == {"path": str(scenario), "backup": str(bak)}
    assert bak.read_bytes() == original and load_scenario(scenario).robot_types["ambulance"].speed == 5
    post(c, sid, "edits", {"entry": SPEED, "value": 4})
    post(c, sid, "save", {"confirm": True})
    assert bak.read_bytes() == original  # the .bak keeps the file from before the session, not the last save
    assert load_scenario(scenario).robot_types["ambulance"].speed == 4
    assert not list(tmp_path.glob("*.tmp"))


@pytest.mark.parametrize("value", [0, -1])
def test_a_value_the_domain_refuses_is_not_made(tmp_path: Path, value: float) -> None:
    c = client(tmp_path)
    sid = session(c)["id"]
    r = c.post(f"/api/sessions/{sid}/edits", json={"entry": SPEED, "value": value})
    assert r.status_code == 400 and r.json()["detail"].startswith(f"{SPEED} = {value}: ")
    state = c.get(f"/api/sessions/{sid}").json()
    assert state["edits"]["done"] == [] and speed(state) == 8
