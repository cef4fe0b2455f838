"""What a user sees when an ITAGS problem file cannot be converted: one line naming
the file, the entry and what is wrong."""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from import_problems import fresh_problem, write_problem

from cemrs_core.base.errors import ScenarioError
from cemrs_itags.fileimport.importer import import_itags


def _set(path: str, value: Any) -> Callable[[dict[str, Any]], None]:
    def edit(data: dict[str, Any]) -> None:
        *parents, last = path.split(".")
        node: Any = data
        for p in parents:
            node = node[int(p)] if p.isdigit() else node[p]
        node[int(last) if last.isdigit() else last] = value
    return edit


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (_set("species.0.mp_index", 5),
         r"species\[0\] \(Rover\)\.mp_index: index 5 does not exist: motion_planners has 2 entries \(0\.\.1\)"),
        (_set("tasks.1.mp_index", 2), r"tasks\[1\] \(scan\)\.mp_index: index 2 does not exist"),
        (_set("species.1.mp_index", "0"),
         r"species\[1\] \(Drone\)\.mp_index: expected an index into motion_planners, got a string"),
        (_set("tasks.0.duration", "ten"),
         r"tasks\[0\] \(lift\)\.duration: expected a finite number, got a string \('ten'\)"),
        (_set("tasks.0.duration", -1), r"tasks\[0\] \(lift\)\.duration: must be >= 0, got -1"),
        (_set("species.0.traits", {"a": 1}), r"species\[0\] \(Rover\)\.traits: expected a list, got an object"),
        (_set("species.0.traits.1", None), r"species\[0\] \(Rover\)\.traits\[1\]: expected a finite number, got null"),
        (_set("species.1.traits", [1, 2]), r"species\[1\]\.traits: 2 traits, but species\[0\] has 3"),
        (_set("species.0.speed", 0), r"species\[0\] \(Rover\)\.speed: must be > 0, got 0"),
        (_set("species.0.speed", True), r"speed: expected a finite number, got a boolean"),
        (_set("robots.0.initial_configuration.x", "1.5"),
         r"robots\[0\] \(rover0\)\.initial_configuration\.x: expected a finite number"),
        (_set("robots.0.initial_configuration", [1, 2]),
         r"robots\[0\] \(rover0\)\.initial_configuration: expected an object, got a list"),
        (_set("robots.1.species", "Tank"),
         r"robots\[1\] \(drone0\)\.species: unknown species 'Tank'; species: Rover, Drone"),
        (_set("tasks.2.desired_traits", [0, 1]),
         r"tasks\[2\] \(lift\)\.desired_traits: 2 values, but species have 3 traits"),
        (_set("precedence_constraints.0", [1, 7]),
         r"precedence_constraints\[0\]\[1\]: index 7 does not exist: tasks has 3"),
        (_set("precedence_constraints.1", "0<2"),
         r"precedence_constraints\[1\]: expected a pair \[i, j\] of task indices"),
        (_set("precedence_constraints", [[0, 2], [2, 0]]), r"precedence: cycle"),
        (_set("tasks", {"lift": 1}), r"tasks: expected a list, got an object"),
        (_set("motion_planners.0.environment_parameters.environment_type", "octomap"),
         r"motion_planners\[0\]\.environment_parameters: unsupported motion planner"),
        (_set("motion_planners.1.environment_parameters.is_complete", False), r"only complete graphs"),
    ],
)
def test_bad_fields(tmp_path: Path, edit: Callable[[dict[str, Any]], None],
                    message: str) -> None:
    problem = fresh_problem()
    edit(problem)
    path = write_problem(tmp_path, problem)
    with pytest.raises(ScenarioError, match=message) as err:
        import_itags(path)
    assert str(path) in str(err.value)


def test_missing_map_file_says_where_it_looked_and_how_to_give_it(tmp_path: Path) -> None:
    problem = fresh_problem()
    path = write_problem(tmp_path, problem, with_map=False)
    with pytest.raises(ScenarioError) as err:
        import_itags(path)
    text = str(err.value)
    assert "map data/geometric_planning/maps/block.yaml not found" in text
    assert str(tmp_path / "maps" / "block.yaml") in text and "--map" in text


def test_missing_map_option_path(tmp_path: Path) -> None:
    problem = fresh_problem()
    path = write_problem(tmp_path, problem)
    with pytest.raises(ScenarioError, match=re.escape(f"--map: {tmp_path / 'nope'}: no such file or folder")):
        import_itags(path, map_path=tmp_path / "nope")


def test_unreadable_map_image(tmp_path: Path) -> None:
    problem = fresh_problem()
    path = write_problem(tmp_path, problem)
    (tmp_path / "maps" / "block.pgm").write_bytes(b"P5\n20 10\n255\nshort")
    with pytest.raises(ScenarioError, match=r"map: .*block\.pgm: PGM data too short"):
        import_itags(path)


def test_trait_names_must_match_the_count(tmp_path: Path) -> None:
    problem = fresh_problem()
    path = write_problem(tmp_path, problem)
    with pytest.raises(ScenarioError, match=r"--traits: 2 names given \(a, b\) but the problem has 3 traits"):
        import_itags(path, traits=["a", "b"])
    with pytest.raises(ScenarioError, match=r"trait name 'x y' must match"):
        import_itags(path, traits=["a", "b", "x y"])


def test_points_are_not_moved_when_moving_is_off(tmp_path: Path) -> None:
    problem = fresh_problem()
    path = write_problem(tmp_path, problem)
    with pytest.raises(ScenarioError, match=r"tasks\.lift_2\.origin: \[9\.5, 5\.5\] is not in the map's free region"):
        import_itags(path, move_points=False)


def test_not_json(tmp_path: Path) -> None:
    path = tmp_path / "p.json"
    path.write_text('{"species": [')
    with pytest.raises(ScenarioError, match=r"p\.json: not valid JSON at line 1"):
        import_itags(path)
    with pytest.raises(ScenarioError, match=r"no such file"):
        import_itags(tmp_path / "absent.json")
