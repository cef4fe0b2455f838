"""The search for S' with the real ITAGS planner, checked against brute force."""

from __future__ import annotations

import itertools
import random
from collections.abc import Sequence
from typing import Any

import numpy as np
import pytest
from cmaoe_support import brute_force, real_planner, uncovering_instead

from cemrs_cmaoe.options import CmaoeOptions
from cemrs_cmaoe.property import property_of
from cemrs_cmaoe.search import closest_solution
from cemrs_core.model.domain import Domain
from cemrs_core.model.questions import Instead, Order, Why, WhyNot
from cemrs_core.plugin import Allocation, NoMotionPlan, Solution
from cemrs_core.scenarios.loader import load_scenario


@pytest.fixture(scope="module")
def planner():
    return real_planner()


@pytest.fixture(scope="module")
def sar1(planner):
    domain = load_scenario("sar-1")
    return domain, planner.plan(domain)


@pytest.mark.parametrize("questions", [
    [WhyNot(robot="firetruck1", task="D3")],
    [Order(first="H2", second="H1")],
    [WhyNot(robot="ambulance1", task="B1"), Order(first="D2", second="D1")],
])
def test_feasible_direct_application_is_its_completion(sar1, planner, questions):
    domain, system = sar1
    prop, application = property_of(domain, system, questions)
    found = closest_solution(domain, system, prop, planner)
    direct = planner.complete(domain, application.allocation, list(prop.orders) or None)
    assert direct.feasible and found.solution is not None
    assert found.solution.allocation == application.allocation.as_dict()
    assert found.solution.makespan == direct.makespan
    assert found.distance == found.direct_distance == int(np.sum(
        application.allocation.matrix(domain) != system.alloc(domain).matrix(domain)))
    assert found.exact and found.scheduled == 1
    assert prop.holds(domain, found.solution)


def test_repair_on_sar1_is_minimal_against_brute_force(sar1, planner):
    """Without the dumptruck D3 (capacity 4200 + forklift) needs both firetrucks and the
    ambulance: every allocation closer to S that keeps the dumptruck off D3 is infeasible."""
    domain, system = sar1
    assert system.allocation["D3"] == ["dumptruck1"]  # ITAGS' choice, the premise of this test
    prop, application = property_of(domain, system, [Why(robot="dumptruck1", task="D3")])
    found = closest_solution(domain, system, prop, planner)
    assert not found.direct.feasible
    assert found.solution is not None and found.exact
    assert found.solution.allocation["D3"] == ["firetruck1", "firetruck2", "ambulance1"]
    assert found.distance == 4
    assert prop.holds(domain, found.solution)
    a = system.alloc(domain).matrix(domain)
    a0 = application.allocation.matrix(domain)
    free = [(m, n) for m in range(len(domain.tasks)) for n in range(len(domain.robots))
            if not (domain.tasks[m].name == "D3" and domain.robots[n].name == "dumptruck1")]
    feasible_at: dict[int, list[float]] = {}
    for k in range(0, found.distance):  # every allocation at distance 1 .. 4 satisfying P
        for flips in itertools.combinations(free, k):
            x = a0.copy()
            for m, n in flips:
                x[m, n] = 1 - x[m, n]
            s = planner.complete(domain, Allocation.from_matrix(x, domain))
            if s.feasible:
                feasible_at.setdefault(int(np.sum(x != a)), []).append(s.makespan)
    assert min(feasible_at) == found.distance
    assert min(feasible_at[found.distance]) == found.solution.makespan


def test_only_covered_candidates_reach_the_scheduler(sar1, planner):
    domain, system = sar1
    seen: list[Allocation] = []

    class Recording:
        def plan(self, d: Domain) -> Any:
            return planner.plan(d)

        def complete(self, d: Domain, allocation: Allocation, orders: Any = None) -> Any:
            seen.append(allocation)
            return planner.complete(d, allocation, orders)

    prop, _ = property_of(domain, system, [uncovering_instead(domain, system)])
    found = closest_solution(domain, system, prop, Recording())
    assert found.solution is not None and found.exact
    assert len(seen) == found.scheduled >= 2
    q, y = domain.Q, domain.Y
    for allocation in seen[1:]:  # the direct application first, then covered candidates only
        for m, task in enumerate(domain.tasks):
            team = [domain.robot_index[r] for r in allocation.coalition(task.name)]
            assert team and np.all(q[team].sum(axis=0) >= y[m])


def test_no_team_can_cover_is_no_solution(sar1, planner):
    domain, system = sar1  # the ambulance is the only robot with a stretcher
    prop, _ = property_of(domain, system, [Why(robot="ambulance1", task="H1")])
    found = closest_solution(domain, system, prop, planner)
    assert found.solution is None and found.exact
    assert found.reason is not None and "H1" in found.reason and "stretcher" in found.reason


def test_order_against_the_task_network_is_no_solution(sar1, planner):
    domain, system = sar1
    prop, _ = property_of(domain, system, [Order(first="H1", second="C1")])
    found = closest_solution(domain, system, prop, planner)
    assert found.solution is None and found.exact
    assert any(r.kind == "precedence" for r in found.direct.causes)


def test_bounds_say_so(sar1, planner):
    domain, system = sar1
    prop, _ = property_of(domain, system, [Why(robot="dumptruck1", task="D3")])
    cut = closest_solution(domain, system, prop, planner, CmaoeOptions(max_schedules=1))
    assert cut.solution is None and not cut.exact and cut.bound == "max_schedules=1 reached"
    short = closest_solution(domain, system, prop, planner, CmaoeOptions(max_repairs=2))
    assert short.solution is None and not short.exact and "max_repairs=2" in (short.bound or "")
    enough = closest_solution(domain, system, prop, planner, CmaoeOptions(max_repairs=3))
    assert enough.exact and enough.distance == 4


def walled(robots: Sequence[dict[str, Any]], tasks: Sequence[dict[str, Any]],
           types: dict[str, Any]) -> Domain:
    """A 100 x 100 map with a walled courtyard (60..90 x 60..90) no ground robot can enter."""
    return Domain.model_validate({
        "name": "courtyard", "traits": ["cap", "arm"],
        "map": {"bounds": [0, 0, 100, 100], "obstacles": [
            {"rect": [56, 56, 38, 4]}, {"rect": [56, 90, 38, 4]},
            {"rect": [56, 56, 4, 38]}, {"rect": [90, 56, 4, 38]},
        ]},
        "robot_types": types, "robots": list(robots), "tasks": list(tasks),
    })


# --- a walled courtyard: only the drone and g3 (inside) can work there ------------------
TYPES = {"ground2": {"speed": 2, "traits": {"cap": 2}}, "ground1": {"speed": 3, "traits": {"cap": 1}},
         "drone": {"speed": 5, "traits": {"cap": 1}, "aerial": True}}
ROBOTS = [{"name": "g1", "type": "ground2", "start": [10, 10]},
          {"name": "g2", "type": "ground1", "start": [20, 10]},
          {"name": "g3", "type": "ground2", "start": [75, 70]},
          {"name": "a1", "type": "drone", "start": [10, 20]}]
TASKS = [{"name": "tin", "origin": [75, 75], "duration": 10, "requires": {"cap": 1}},
         {"name": "tout", "origin": [30, 40], "destination": [40, 20], "duration": 5,
          "requires": {"cap": 2}}]


@pytest.fixture(scope="module")
def courtyard(planner):
    # S is fixed by hand (completed by the planner), so the case does not hang on which
    # allocation the search happens to return.
    domain = walled(ROBOTS, TASKS, TYPES)
    system = planner.complete(domain, Allocation({"tin": ["g3"], "tout": ["g1"]}, domain))
    assert system.feasible
    return domain, system


@pytest.mark.parametrize("question, distance", [
    (Why(robot="g1", task="tout"), 3),  # g3 would cover, but cannot leave the courtyard
    (Why(robot="g3", task="tin"), 2),  # only the drone flies in
    (WhyNot(robot="g1", task="tin"), None),  # g1 cannot get in
    (Instead(task="tin", replaced="g3", by="g2"), None),
])
def test_motion_repairs_match_brute_force(courtyard, planner, question, distance):
    domain, system = courtyard
    prop, _ = property_of(domain, system, [question])
    found = closest_solution(domain, system, prop, planner)
    expected = brute_force(domain, system, prop, planner)
    assert found.exact
    if distance is None:
        assert found.solution is None and expected is None
        return
    assert expected is not None and found.solution is not None
    assert (found.distance, round(found.solution.makespan, 6)) == expected[:2] == (distance, expected[1])
    assert found.solution.allocation == Allocation.from_matrix(expected[2], domain).as_dict()


def test_unreachable_pair_is_banned(courtyard, planner):
    domain, system = courtyard
    prop, _ = property_of(domain, system, [Why(robot="g1", task="tout")])
    found = closest_solution(domain, system, prop, planner)
    assert ("tout", "g3") in found.banned
    assert found.solution is not None and found.solution.allocation["tout"] == ["g2", "a1"]


def random_domain(rng: random.Random) -> Domain:
    n_robots, n_tasks = rng.choice([(2, 3), (3, 2), (3, 3)])
    return Domain.model_validate({
        "traits": ["a", "b"], "map": {"bounds": [0, 0, 100, 100], "obstacles": [{"rect": [45, 20, 10, 60]}]},
        "robot_types": {f"T{i}": {"speed": rng.choice([1, 2, 4]),
                                  "traits": {"a": rng.randint(0, 3), "b": rng.randint(0, 1)}}
                        for i in range(n_robots)},
        "robots": [{"name": f"r{i}", "type": f"T{i}", "start": [rng.uniform(0, 40), rng.uniform(0, 100)]}
                   for i in range(n_robots)],
        "tasks": [{"name": f"t{j}", "origin": [rng.uniform(60, 100), rng.uniform(0, 100)],
                   "destination": [rng.uniform(0, 40), rng.uniform(0, 100)],
                   "duration": rng.randint(0, 20), "requires": {"a": rng.randint(0, 4), "b": rng.randint(0, 1)}}
                  for j in range(n_tasks)],
        "precedence": [["t0", "t1"]],
    })


def test_random_small_problems_match_brute_force(planner):
    rng = random.Random(7)
    checked = 0
    outcomes: list[str] = []
    while checked < 16:
        domain = random_domain(rng)
        system = planner.plan(domain)
        if not system.feasible:
            continue
        robot = rng.choice(domain.robots).name
        task = rng.choice(domain.tasks).name
        question = Why(robot=robot, task=task) if robot in system.allocation[task] else WhyNot(robot=robot, task=task)
        orders = [Order(first="t2", second="t0")] if len(domain.tasks) > 2 else []
        prop, _ = property_of(domain, system, [question, *orders])
        found = closest_solution(domain, system, prop, planner)
        expected = brute_force(domain, system, prop, planner)
        assert found.exact
        got = None if found.solution is None else (found.distance, round(found.solution.makespan or 0.0, 6))
        assert got == (None if expected is None else expected[:2]), (domain, question)
        outcomes.append("none" if got is None else "direct" if got[0] == found.direct_distance else "repair")
        checked += 1
    assert {"none", "direct", "repair"} <= set(outcomes), outcomes  # every case was exercised


class Refusing:
    """The real planner, except that every candidate after the direct application fails
    with ``reasons(allocation)``: a planner that breaks the assumptions of the proof."""

    def __init__(self, planner, reasons):
        self.planner, self.reasons, self.calls = planner, reasons, 0

    def plan(self, domain):
        return self.planner.plan(domain)

    def complete(self, domain, allocation, orders=None):
        self.calls += 1
        if self.calls == 1:
            return self.planner.complete(domain, allocation, orders)
        return Solution(feasible=False, makespan=None, allocation=allocation.as_dict(),
                        causes=self.reasons(domain, allocation))


def test_a_planner_contradicting_the_proof_is_not_called_exact(sar1, planner):
    domain, system = sar1
    prop, _ = property_of(domain, system, [Why(robot="dumptruck1", task="D3")])
    task, team = next((t, c) for t, c in system.allocation.items() if t != "D3")

    def s_pair_unreachable(d, allocation):
        return [NoMotionPlan(robot=team[0], to=d.task(task).origin, task=task,
                             **{"from": d.robot(team[0]).start})]

    found = closest_solution(domain, system, prop, Refusing(planner, s_pair_unreachable))
    assert found.solution is None and not found.exact and not found.distance_proven
    assert any("S itself uses" in c for c in found.caveats)
    silent = closest_solution(domain, system, prop, Refusing(planner, lambda d, a: []))
    assert silent.solution is None and not silent.exact
    assert any("without naming a cause" in c for c in silent.caveats)
