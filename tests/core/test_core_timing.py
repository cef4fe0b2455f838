"""schedule_allocation: the timing semantics as a part, checked against the output check."""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path
from typing import Any

import networkx as nx
import numpy as np
import pytest
import yaml
from conftest import TINY

from cemrs_core.kit.schedule import schedule_allocation
from cemrs_core.model import rules
from cemrs_core.model.causes import EmptyCoalition, NoMotionPlan, PrecedenceViolation, TraitDeficit
from cemrs_core.model.check import check_solution
from cemrs_core.model.domain import Domain
from cemrs_core.model.solution import Allocation
from cemrs_core.scenarios.loader import load_scenario, parse_scenario

SAR = [f"sar-{i}" for i in range(1, 7)]


def _cover(domain: Domain) -> Allocation:
    """Per task, the first robot that covers it alone, else the first two that do, else all."""
    names = [r.name for r in domain.robots]
    out: dict[str, list[str]] = {}
    for m, task in enumerate(domain.tasks):
        singles = [[n] for n in range(len(names))]
        pairs = [[a, b] for a in range(len(names)) for b in range(a + 1, len(names))]
        team = next((c for c in singles + pairs if rules.covers(domain.Q, domain.Y[m], c)), list(range(len(names))))
        out[task.name] = [names[n] for n in team]
    return Allocation(out, domain)


def _tiny(**changes: Any) -> Domain:
    data = copy.deepcopy(TINY)
    data.update(changes)
    return parse_scenario(data, "tiny")


@pytest.mark.parametrize("name", SAR)
def test_every_schedule_of_a_covering_allocation_keeps_the_timing_semantics(name: str) -> None:
    domain = load_scenario(name)
    for allocation in (_cover(domain), Allocation({t.name: [r.name for r in domain.robots] for t in domain.tasks},
                                                  domain)):
        solution = schedule_allocation(domain, allocation)
        assert solution.feasible and check_solution(domain, solution) == []
        assert solution.alloc(domain) == allocation


def test_times_on_free_space_are_the_hand_computed_ones() -> None:
    domain = _tiny(map={"bounds": [0, 0, 100, 100]})
    solution = schedule_allocation(domain, Allocation({"A": ["truck1"], "B": ["arm1"]}, domain))
    a, b = solution.tasks["A"], solution.tasks["B"]
    assert a.start == pytest.approx(math.hypot(15, 15) / 2)  # truck1 drives (5, 5) -> (20, 20) at 2 m/s
    assert a.duration == pytest.approx(10 + 60 / 2)  # 10 s of work, 60 m carried at 2 m/s
    assert b.start == pytest.approx(a.finish)  # arm1 arrives at 25.6 s but A -> B holds it back
    assert b.duration == 5 and solution.makespan == pytest.approx(a.finish + 5)
    assert solution.robots["arm1"].legs[0].arrive == pytest.approx(math.hypot(75, 70) / 4)
    assert solution.robots["truck1"].makespan == a.finish


def test_the_list_schedule_orders_a_robot_by_the_earliest_start() -> None:
    domain = _tiny(precedence=[])
    solution = schedule_allocation(domain, Allocation({"A": ["arm1", "truck1"], "B": ["arm1"]}, domain))
    assert solution.robots["arm1"].route == ["A", "B"]  # A can start at 10.6 s, B at 25.6 s
    assert check_solution(domain, solution) == []
    forced = schedule_allocation(domain, solution.alloc(domain), routes={"arm1": ["B", "A"]})
    assert forced.robots["arm1"].route == ["B", "A"] and check_solution(domain, forced) == []
    assert forced.makespan > solution.makespan


def test_an_asked_order_is_honoured() -> None:
    domain = load_scenario("sar-1")
    allocation = _cover(domain)
    free = schedule_allocation(domain, allocation)
    first, second = next((b, a) for a in free.tasks for b in free.tasks
                         if a != b and free.tasks[a].start < free.tasks[b].start
                         and not domain.network.has_edge(a, b) and not _related(domain, a, b))
    solution = schedule_allocation(domain, allocation, [(first, second)])
    assert solution.feasible and check_solution(domain, solution, [(first, second)]) == []
    assert solution.tasks[first].finish <= solution.tasks[second].start


def _related(domain: Domain, a: str, b: str) -> bool:
    return nx.has_path(domain.network, a, b) or nx.has_path(domain.network, b, a)


def test_orders_against_the_network_or_in_a_cycle_are_precedence_violations() -> None:
    domain = _tiny()
    allocation = Allocation({"A": ["truck1"], "B": ["arm1"]}, domain)
    against = schedule_allocation(domain, allocation, [("B", "A")])
    assert not against.feasible and against.makespan is None
    assert against.causes == [PrecedenceViolation(before="A", after="B")]
    loose = _tiny(precedence=[])
    cycle = schedule_allocation(loose, allocation, [("A", "B"), ("B", "A")])
    assert {type(c) for c in cycle.causes} == {PrecedenceViolation} and len(cycle.causes) == 2
    assert check_solution(loose, cycle) == []


def test_fixed_routes_against_the_network_are_a_precedence_violation() -> None:
    domain = _tiny()
    allocation = Allocation({"A": ["arm1", "truck1"], "B": ["arm1"]}, domain)
    solution = schedule_allocation(domain, allocation, routes={"arm1": ["B", "A"]})
    assert not solution.feasible
    assert solution.causes == [PrecedenceViolation(before="A", after="B", cycle=["A", "B", "A"])]


def test_uncovered_tasks_name_the_missing_traits_and_empty_coalitions() -> None:
    domain = _tiny()
    solution = schedule_allocation(domain, Allocation({"A": ["arm1"]}, domain))
    assert not solution.feasible and solution.allocation == {"A": ["arm1"], "B": []}
    assert solution.causes == [
        TraitDeficit(task="A", trait="capacity", required=5, provided=0, coalition=["arm1"]),
        EmptyCoalition(task="B"),
    ]


def test_an_unreachable_origin_is_no_motion_plan_for_ground_robots_but_not_for_aerial_ones() -> None:
    walls = [{"rect": [70, 70, 20, 2]}, {"rect": [70, 88, 20, 2]}, {"rect": [70, 70, 2, 20]}, {"rect": [88, 70, 2, 20]}]
    domain = _tiny(map={"bounds": [0, 0, 100, 100], "obstacles": walls})
    solution = schedule_allocation(domain, Allocation({"A": ["truck1"], "B": ["arm1"]}, domain))
    assert solution.causes == [NoMotionPlan(robot="arm1", from_=(5, 10), to=(80, 80), task="B")]
    flying = copy.deepcopy(TINY)
    flying["map"] = {"bounds": [0, 0, 100, 100], "obstacles": walls}
    flying["robot_types"]["arm"]["aerial"] = True
    domain = parse_scenario(flying, "tiny")
    solution = schedule_allocation(domain, Allocation({"A": ["truck1"], "B": ["arm1"]}, domain))
    assert solution.feasible and check_solution(domain, solution) == []


def test_a_grid_map_scenario_with_ground_and_aerial_robots(tmp_path: Path) -> None:
    px = np.full((10, 20), 255, dtype=np.uint8)
    px[2:7, 8:13] = 0
    (tmp_path / "m.pgm").write_bytes(b"P5\n20 10\n255\n" + px.tobytes())
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 1.0\norigin: [0.0, 0.0, 0.0]\n")
    data = {"format": 1, "traits": ["arm", "eye"], "map": {"grid": "m.yaml"},
            "robot_types": {"rover": {"speed": 1, "traits": {"arm": 1}},
                            "drone": {"speed": 2, "traits": {"eye": 1}, "aerial": True}},
            "robots": [{"name": "rover1", "type": "rover", "start": [6.5, 5.5]},
                       {"name": "drone1", "type": "drone", "start": [6.5, 5.5]}],
            "tasks": [{"name": "fix", "origin": [14.5, 5.5], "destination": [2.5, 8.5], "duration": 1,
                       "requires": {"arm": 1}},
                      {"name": "look", "origin": [14.5, 6.5], "duration": 1, "requires": {"eye": 1}},
                      {"name": "both", "origin": [18.5, 1.5], "requires": {"eye": 1, "arm": 1}}],
            "precedence": [["look", "both"]]}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(data))
    domain = load_scenario(tmp_path / "s.yaml")
    solution = schedule_allocation(domain, Allocation(
        {"fix": ["rover1"], "look": ["drone1"], "both": ["rover1", "drone1"]}, domain))
    assert solution.feasible and check_solution(domain, solution) == []
    assert solution.robots["rover1"].legs[0].length > 8.5  # around the block; the drone flies over
    assert solution.robots["drone1"].legs[0].path == [(6.5, 5.5), (14.5, 6.5)]


def test_the_same_input_gives_the_same_json() -> None:
    domain = load_scenario("sar-3")
    allocation = _cover(domain)
    once = json.dumps(schedule_allocation(domain, allocation).to_json())
    assert json.dumps(schedule_allocation(load_scenario("sar-3"), allocation).to_json()) == once


def test_orders_and_routes_naming_unknown_things_are_errors() -> None:
    domain = _tiny()
    allocation = Allocation({"A": ["truck1"], "B": ["arm1"]}, domain)
    with pytest.raises(ValueError, match="unknown task 'C'"):
        schedule_allocation(domain, allocation, [("A", "C")])
    with pytest.raises(ValueError, match="is not its tasks"):
        schedule_allocation(domain, allocation, routes={"arm1": ["A"]})
