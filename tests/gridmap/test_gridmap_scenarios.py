"""Grid and free-space maps inside scenario files (format 1)."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import pytest
import yaml
from gridmap_files import wall_pixels, write_map

from cemrs_core.base.errors import ScenarioError
from cemrs_core.model.domain import Domain
from cemrs_core.scenarios.loader import load_scenario, save_scenario, scenario_data

SCENARIO: dict[str, Any] = {
    "format": 1,
    "name": "grid",
    "traits": ["arm"],
    "map": {"grid": "maps/wall.yaml"},
    "robot_types": {"rover": {"speed": 1, "traits": {"arm": 1}},
                    "drone": {"speed": 2, "traits": {"arm": 1}, "aerial": True}},
    "robots": [{"name": "rover1", "type": "rover", "start": [1.5, 4.5]},
               {"name": "drone1", "type": "drone", "start": [1.5, 3.5]}],
    "tasks": [{"name": "T", "origin": [8.5, 4.5], "duration": 3, "requires": {"arm": 1}}],
}


def _write(folder: Path, data: dict[str, Any], name: str = "s.yaml") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.fixture
def scenario(tmp_path: Path) -> Path:
    write_map(tmp_path / "maps", wall_pixels(), name="wall")
    return _write(tmp_path, copy.deepcopy(SCENARIO))


def test_grid_path_is_relative_to_the_scenario_file(scenario: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir("/")
    d = load_scenario(scenario)
    assert d.map.kind == "grid"
    assert d.map.bounds == (0.0, 0.0, 10.0, 6.0)
    assert d.map.cell_size == 1.0
    assert not d.map.segment_free((1.5, 4.5), (8.5, 4.5))  # the wall is in the way
    assert d.map.segment_free((1.5, 0.5), (8.5, 0.5))


def test_load_save_load_keeps_the_path_as_written(scenario: Path) -> None:
    d = load_scenario(scenario)
    save_scenario(d, scenario)
    text = scenario.read_text()
    assert "grid: maps/wall.yaml" in text
    assert "bounds" not in text  # derived, never written back
    assert load_scenario(scenario) == d


def test_saving_elsewhere_rewrites_the_path_to_still_name_the_map(scenario: Path, tmp_path: Path) -> None:
    d = load_scenario(scenario)
    out = tmp_path / "deeper" / "copy" / "s.json"
    out.parent.mkdir(parents=True)
    save_scenario(d, out)
    assert scenario_data(d, out.parent)["map"] == {"grid": "../../maps/wall.yaml"}
    again = load_scenario(out)
    assert again == d
    assert again.map.occupancy == d.map.occupancy


def test_edits_revalidate_a_grid_domain(scenario: Path) -> None:
    d = load_scenario(scenario)
    faster = d.with_speed("rover", 5)
    assert faster.robot_types["rover"].speed == 5
    assert faster.map.kind == "grid" and faster.map.bounds == d.map.bounds


def test_a_point_in_an_occupied_cell_is_named(tmp_path: Path) -> None:
    write_map(tmp_path / "maps", wall_pixels(), name="wall")
    data = copy.deepcopy(SCENARIO)
    data["tasks"][0]["origin"] = [5.5, 4.5]
    with pytest.raises(ScenarioError, match=r"tasks\.T\.origin \[5\.5, 4\.5\] lies inside an obstacle"):
        load_scenario(_write(tmp_path, data))


@pytest.mark.parametrize(
    ("map_value", "message"),
    [
        ({"grid": "maps/none.yaml"}, "map: grid maps/none.yaml: .*none.yaml: map file not found"),
        ({"grid": "maps/wall.yaml", "bounds": [0, 0, 5, 5]}, "a grid map takes no bounds"),
        ({"grid": "maps/wall.yaml", "obstacles": [{"rect": [1, 1, 1, 1]}]}, "a grid map takes no obstacles"),
        ({"grid": 12}, "grid: expected the path of a map_server YAML, got 12"),
        ({"free": True, "bounds": [0, 0, 10, 10], "obstacles": [{"rect": [4, 4, 1, 1]}]}, "takes no obstacles"),
        ({"free": "yes", "bounds": [0, 0, 10, 10]}, r"map\.free: Input should be a valid boolean"),
        ({"obstacles": []}, r"map\.bounds: Field required"),
    ],
)
def test_bad_maps_are_errors_naming_scenario_and_entry(tmp_path: Path, map_value: dict[str, Any],
                                                       message: str) -> None:
    write_map(tmp_path / "maps", wall_pixels(), name="wall")
    data = copy.deepcopy(SCENARIO)
    data["map"] = map_value
    path = _write(tmp_path, data)
    with pytest.raises(ScenarioError, match=message) as err:
        load_scenario(path)
    assert str(err.value).startswith(f"{path}: map")


def test_unreadable_image_is_named(tmp_path: Path) -> None:
    (tmp_path / "maps").mkdir()
    (tmp_path / "maps" / "wall.yaml").write_text("image: wall.pgm\nresolution: 1\norigin: [0, 0, 0]\n")
    (tmp_path / "maps" / "wall.pgm").write_bytes(b"\x89 not a picture")
    with pytest.raises(ScenarioError, match=r"wall\.pgm: cannot read the map image"):
        load_scenario(_write(tmp_path, copy.deepcopy(SCENARIO)))


def test_free_space_maps(tmp_path: Path) -> None:
    data = copy.deepcopy(SCENARIO)
    data["map"] = {"free": True, "bounds": [0, 0, 10, 6]}
    d = load_scenario(_write(tmp_path, data))
    assert d.map.kind == "free"
    assert d.map.segment_free((1.5, 4.5), (8.5, 4.5))
    assert not d.map.is_free((10.5, 1))
    assert scenario_data(d)["map"] == {"bounds": [0, 0, 10, 6], "free": True}
    data["map"] = {"bounds": [0, 0, 10, 6]}
    assert load_scenario(_write(tmp_path, data, "plain.yaml")).map.kind == "free"


def test_polygon_scenarios_load_and_save_unchanged(tmp_path: Path) -> None:
    d = load_scenario("sar-1")
    assert d.map.kind == "polygon" and d.map.occupancy is None and d.map.cell_size is None
    saved = scenario_data(d, tmp_path)["map"]
    assert set(saved) == {"bounds", "obstacles"}
    save_scenario(d, tmp_path / "sar.yaml")
    assert load_scenario(tmp_path / "sar.yaml") == d


def test_validation_context_without_a_loader(tmp_path: Path) -> None:
    write_map(tmp_path / "maps", wall_pixels(), name="wall")
    d = Domain.model_validate(copy.deepcopy(SCENARIO), context={"base_dir": tmp_path})
    assert d.map.occupancy is not None and d.map.occupancy.source == (tmp_path / "maps" / "wall.yaml").resolve()
