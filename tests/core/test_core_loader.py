"""Every rule of the scenario format, each failing with a message naming file and entry."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
import yaml

from cemrs_core.base.errors import ScenarioError
from cemrs_core.model.rules import unmeetable
from cemrs_core.scenarios.loader import builtin_names, load_scenario, save_scenario


def write(tmp_path: Path, data: Any, name: str = "s.yaml") -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(data) if name.endswith(".json") else yaml.safe_dump(data))
    return path


def error_of(tmp_path: Path, data: Any, name: str = "s.yaml") -> str:
    path = write(tmp_path, data, name)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    message = str(info.value)
    assert str(path) in message and "\n" not in message
    return message


def test_valid_tiny_loads_with_derived_views(tmp_path, tiny):
    d = load_scenario(write(tmp_path, tiny))
    assert d.Q.tolist() == [[10, 0], [0, 1]]
    assert d.phi.tolist() == [2, 4]
    assert d.Y.tolist() == [[5, 0], [0, 1]]
    assert list(d.network.edges) == [("A", "B")]
    assert d.robot_index == {"truck1": 0, "arm1": 1} and d.task_index == {"A": 0, "B": 1}
    assert d.task("B").end == (80, 80)  # destination defaults to the origin
    with pytest.raises(ValueError):
        d.Q[0, 0] = 3  # derived views are read-only


@pytest.mark.parametrize("suffix", [".yaml", ".yml", ".json"])
def test_all_three_suffixes(tmp_path, tiny, suffix):
    assert load_scenario(write(tmp_path, tiny, "s" + suffix)).name == "tiny"


def test_unknown_top_level_key(tmp_path, tiny):
    tiny["robotz"] = []
    assert "robotz: unknown key" in error_of(tmp_path, tiny)


def test_unknown_key_in_a_robot_names_the_robot(tmp_path, tiny):
    tiny["robots"][1]["colour"] = "red"
    assert "robots[1] (arm1).colour: unknown key" in error_of(tmp_path, tiny)


def test_unknown_trait_in_a_type(tmp_path, tiny):
    tiny["robot_types"]["truck"]["traits"]["wings"] = 1
    assert "robot_types.truck: unknown trait 'wings'" in error_of(tmp_path, tiny)


def test_unknown_trait_in_a_requirement(tmp_path, tiny):
    tiny["tasks"][0]["requires"]["wings"] = 1
    assert "tasks.A: unknown trait 'wings'" in error_of(tmp_path, tiny)


def test_unknown_robot_type(tmp_path, tiny):
    tiny["robots"][0]["type"] = "boat"
    msg = error_of(tmp_path, tiny)
    assert "robots[0] (truck1): unknown robot type 'boat'" in msg and "robot_types: arm, truck" in msg


def test_unknown_task_in_precedence(tmp_path, tiny):
    tiny["precedence"].append(["A", "Z"])
    assert "precedence[1] [A, Z]: unknown task 'Z'" in error_of(tmp_path, tiny)


@pytest.mark.parametrize("section,entry", [("robots", "truck1"), ("tasks", "A")])
def test_duplicate_names(tmp_path, tiny, section, entry):
    tiny[section].append(dict(tiny[section][0]))
    assert f"{section}: duplicate name '{entry}'" in error_of(tmp_path, tiny)


def test_bad_name(tmp_path, tiny):
    tiny["robots"][0]["name"] = "1truck"
    assert "name '1truck' must match" in error_of(tmp_path, tiny)


@pytest.mark.parametrize("speed", [0, -1, ".inf"])
def test_speed_must_be_positive_and_finite(tmp_path, tiny, speed):
    tiny["robot_types"]["truck"]["speed"] = float("inf") if speed == ".inf" else speed
    assert "robot_types.truck.speed" in error_of(tmp_path, tiny)


def test_negative_trait_value(tmp_path, tiny):
    tiny["robot_types"]["arm"]["traits"]["arm"] = -1
    assert "robot_types.arm.traits" in error_of(tmp_path, tiny) or "trait arm must be >= 0" in error_of(tmp_path, tiny)


def test_negative_requirement(tmp_path, tiny):
    tiny["tasks"][1]["requires"]["arm"] = -2
    assert "tasks[1] (B).requires.arm: must be a number in 0..1e+09, got -2" in error_of(tmp_path, tiny)


def test_negative_or_infinite_duration(tmp_path, tiny):
    tiny["tasks"][0]["duration"] = -5
    assert "tasks[0] (A).duration" in error_of(tmp_path, tiny)
    tiny["tasks"][0]["duration"] = float("nan")
    assert "tasks[0] (A).duration" in error_of(tmp_path, tiny)


def test_cycle_is_named(tmp_path, tiny):
    tiny["tasks"].append({"name": "C", "origin": [10, 90]})
    tiny["precedence"] = [["A", "B"], ["B", "C"], ["C", "A"]]
    assert "precedence: cycle A -> B -> C -> A" in error_of(tmp_path, tiny)


def test_point_outside_bounds_names_its_owner(tmp_path, tiny):
    tiny["robots"][0]["start"] = [150, 5]
    assert "robots.truck1.start [150.0, 5.0] lies outside the map bounds" in error_of(tmp_path, tiny)


def test_point_inside_obstacle_names_its_owner(tmp_path, tiny):
    tiny["tasks"][1]["destination"] = [50, 50]
    assert "tasks.B.destination [50.0, 50.0] lies inside an obstacle" in error_of(tmp_path, tiny)


def test_polygon_needs_three_points(tmp_path, tiny):
    tiny["map"]["obstacles"] = [{"polygon": [[1, 1], [2, 2]]}]
    assert "map.obstacles[0]" in error_of(tmp_path, tiny)


def test_wrong_format_version(tmp_path, tiny):
    tiny["format"] = 2
    assert "format: expected 1, got 2" in error_of(tmp_path, tiny)


def test_malformed_yaml_gives_line(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("format: 1\nrobots: [\n")
    with pytest.raises(ScenarioError, match=r"bad.yaml: not valid YAML at line \d+"):
        load_scenario(path)


def test_malformed_json_gives_line(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"format": 1,,}')
    with pytest.raises(ScenarioError, match=r"bad.json: not valid JSON at line 1"):
        load_scenario(path)


def test_missing_file_lists_builtins():
    with pytest.raises(ScenarioError, match="no such file or built-in scenario; built-in: sar-1"):
        load_scenario("nope.yaml")


def test_unmeetable_requirement_is_a_warning(tmp_path, tiny, caplog):
    tiny["tasks"][0]["requires"]["capacity"] = 500
    d = load_scenario(write(tmp_path, tiny))
    assert unmeetable(d) == [("A", "capacity", 500.0, 10.0)]
    assert "task A requires capacity 500 but the whole team provides 10" in caplog.text


def test_round_trip_loses_nothing(tmp_path, tiny):
    tiny["map"]["obstacles"].append({"polygon": [[70, 50], [90, 50], [80, 65]]})
    first = load_scenario(write(tmp_path, tiny))
    for name in ("out.yaml", "out.json"):
        save_scenario(first, tmp_path / name)
        assert load_scenario(tmp_path / name) == first


def test_round_trip_after_edit(tmp_path):
    d = load_scenario("sar-1").with_speed("ambulance", 40).with_requirement("D1", "stretcher", 1)
    save_scenario(d, tmp_path / "edited.yaml")
    again = load_scenario(tmp_path / "edited.yaml")
    assert again == d and again.robot_types["ambulance"].speed == 40


def test_builtin_scenarios_are_the_papers_domain():
    names = builtin_names()
    assert names[:6] == [f"sar-{i}" for i in range(1, 7)]
    layouts = set()
    for name in names:
        d = load_scenario(name)
        assert d.traits == ["capacity", "stretcher", "arm", "forklift"]
        assert sorted(r.type for r in d.robots) == ["ambulance", "dumptruck", "firetruck", "firetruck"]
        assert d.type_vector("dumptruck") == [5000, 0, 0, 1] and d.robot_types["dumptruck"].speed == 4
        assert d.type_vector("firetruck") == [1500, 0, 1, 1] and d.robot_types["firetruck"].speed == 7
        assert d.type_vector("ambulance") == [2500, 1, 1, 0] and d.robot_types["ambulance"].speed == 8
        kinds = sorted(t.kind for t in d.tasks)
        assert kinds == sorted(["large_debris", "small_debris", "small_debris", "rescue_human",
                                "rescue_human", "setup_camp", "defuse_bomb"])
        camp = next(t.name for t in d.tasks if t.kind == "setup_camp")
        humans = [t.name for t in d.tasks if t.kind == "rescue_human"]
        assert sorted(d.precedence) == sorted((camp, h) for h in humans)
        x0, y0, x1, y1 = d.map.bounds
        assert 2000 <= max(x1 - x0, y1 - y0) <= 5000 and len(d.map.obstacles) >= 5
        assert not unmeetable(d)
        layouts.add((tuple(r.start for r in d.robots), tuple(t.origin for t in d.tasks)))
    assert len(layouts) == len(names)  # robots and tasks placed differently in each
