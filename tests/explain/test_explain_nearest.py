"""The nearest feasible plan: an infeasible question still gets a plan that keeps what was
asked, with the fewest other changes to A', and its comparison with S."""

from __future__ import annotations

import itertools
import json
from typing import Any

import pytest
from explain_support import PLANNER, PLUGINS, context, explain, plan, scenario

from cemrs_core.app import pipeline
from cemrs_core.model.domain import Domain
from cemrs_core.model.explanation import Explanation
from cemrs_core.model.questions import Instead, Why, WhyNot, apply_foil, parse_question
from cemrs_core.model.rules import covers
from cemrs_core.model.solution import Allocation, Solution, task_order
from cemrs_explain.nearest import BUDGET, nearest_plan


def closest_by_brute_force(domain: Domain, system: Solution, foils: list[str],
                           most: int) -> tuple[int, float] | None:
    """(distance to A', makespan) of the closest, then shortest, feasible allocation that
    keeps every question's entries, over every allocation within ``most`` changes of A'."""
    questions = [parse_question(f, domain) for f in foils]
    target = apply_foil(domain, system.alloc(domain), questions, task_order(system)).allocation.matrix(domain)
    fixed = set()
    for q in questions:
        if isinstance(q, WhyNot):
            fixed.add((q.task, q.robot))
        elif isinstance(q, Instead):
            fixed |= {(q.task, q.replaced), (q.task, q.by)}
        elif isinstance(q, Why):
            fixed.add((q.task, q.robot))
    free = [(m, n) for m, t in enumerate(domain.tasks) for n, r in enumerate(domain.robots)
            if (t.name, r.name) not in fixed]
    for k in range(most + 1):
        spans = []
        for flips in itertools.combinations(free, k):
            x = target.copy()
            for m, n in flips:
                x[m, n] = 1 - x[m, n]
            if not all(covers(domain.Q, domain.Y[m], list(x[m].nonzero()[0])) for m in range(len(domain.tasks))):
                continue
            s = PLANNER.complete(domain, Allocation.from_matrix(x, domain))
            if s.feasible and s.makespan is not None:
                spans.append(round(s.makespan, 6))
        if spans:
            return k, min(spans)
    return None


def nearest(e: Explanation) -> dict[str, Any]:
    found = e.details["nearest"]
    assert found is not None
    return found


def test_an_infeasible_instead_keeps_the_asked_robot_and_adds_the_fewest_others() -> None:
    domain = scenario("sar-1")
    e = explain(domain, ["D3: dumptruck1 => ambulance1"])
    assert not e.feasible and e.foil_solution is None
    n = nearest(e)
    assert n["found"] and n["exact"] and n["removed"] == [] and n["dropped"] == []
    team = n["allocation"]["D3"]
    assert "ambulance1" in team and "dumptruck1" not in team  # the swap stays
    asked = e.details["foil_allocation"]
    assert {t: c for t, c in n["allocation"].items() if t != "D3"} == {t: c for t, c in asked.items() if t != "D3"}
    assert n["distance"] == len(n["added"]) == len(team) - 1
    assert (n["distance"], round(n["makespan"], 6)) == closest_by_brute_force(domain, plan(domain),
                                                                              ["D3: dumptruck1 => ambulance1"], 2)
    added = " and ".join(r for t, r in n["added"])
    assert (f"The nearest feasible plan that keeps your questions adds {added} to D3 "
            f"({n['distance']} changes to your plan).") in e.text.splitlines()
    # then its comparison with S, as for a feasible S'
    span = next(f for f in n["factors"] if f["kind"] == "makespan")
    assert span["system"] == plan(domain).makespan and span["foil"] == n["makespan"]
    assert (f"The nearest plan takes {(span['foil'] - span['system']) / 60:.1f} min ({span['change'] * 100:.0f}%) "
            f"longer than the system's: {span['foil'] / 60:.1f} against {span['system'] / 60:.1f} min.") in e.text
    assert e.text.index("Your plan is not feasible:") < e.text.index("The nearest feasible plan")


def test_a_foil_against_the_task_network_drops_that_order_and_says_so() -> None:
    domain = scenario("sar-1")
    e = explain(domain, ["why is C1 before H1"])
    n = nearest(e)
    assert [d["question"] for d in n["dropped"]] == [{"kind": "order", "first": "H1", "second": "C1"}]
    assert n["dropped"][0]["reason"] == "precedence" and n["orders"] == []
    assert n["allocation"] == plan(domain).allocation and n["distance"] == 0
    # the reason is the infeasibility's, stated once; the nearest plan is S, and no change list leads back to it
    assert e.text.count("the task network has C1 finish before H1 starts") == 1
    lines = e.text.splitlines()
    assert 'No feasible plan keeps your question "Why is C1 before H1?", for the reason above.' in lines
    assert lines[-1] == f"The nearest feasible plan is the system's plan ({plan(domain).makespan / 60:.1f} min)."


def test_an_order_is_dropped_but_the_asked_swap_kept() -> None:
    domain = scenario("sar-1")
    both = explain(domain, ["D3: dumptruck1 => ambulance1", "why is C1 before H1"])
    alone = explain(domain, ["D3: dumptruck1 => ambulance1"])
    assert nearest(both)["allocation"] == nearest(alone)["allocation"]
    assert [d["reason"] for d in nearest(both)["dropped"]] == ["precedence"]


def test_a_why_no_team_can_do_without_is_dropped_and_named() -> None:
    # H1 needs a stretcher and only the ambulance has one
    domain = scenario("sar-1")
    e = explain(domain, ["why is ambulance1 assigned to H1"])
    n = nearest(e)
    assert [(d["reason"], d["task"]) for d in n["dropped"]] == [("coverage", "H1")]
    assert "ambulance1" in n["allocation"]["H1"]
    assert ('No feasible plan keeps your question "Why is ambulance1 assigned to H1?":\n'
            '  without ambulance1, no team covers H1: it needs a stretcher and no other robot has one.\n'
            f"The nearest feasible plan is the system's plan ({plan(domain).makespan / 60:.1f} min).") in e.text


def test_the_nearest_plan_is_deterministic() -> None:
    domain = scenario("sar-2")
    system = plan(domain)
    victim = next(t.name for t in domain.tasks if len(system.allocation[t.name]) == 1
                  and domain.Y[domain.task_index[t.name]].sum() > 1)
    foil = f"why is {system.allocation[victim][0]} assigned to {victim}"
    answers = []
    for _ in range(2):
        fresh = PLUGINS.pipeline("itags", "cemrs")  # a new planner, a new path cache
        e = fresh.explain(domain, system, [parse_question(foil, domain)])
        answers.append((e.text, json.dumps(e.details["nearest"], sort_keys=True)))
    assert answers[0] == answers[1]


def test_nearest_false_and_the_paper_style_leave_it_out_of_the_text() -> None:
    domain = scenario("sar-1")
    foil = [parse_question("D3: dumptruck1 => ambulance1", domain)]
    off = pipeline.explain(domain, plan(domain), foil, PLUGINS.explainer("cemrs", {"nearest": "false"}), "cemrs",
                           context())
    assert off.details["nearest"] is None and "nearest" not in off.text
    paper = explain(domain, ["D3: dumptruck1 => ambulance1"], style="paper")
    assert "nearest" not in paper.text and nearest(paper)["found"]  # Table III's words; the JSON still has it


COURTYARD: dict[str, Any] = {
    "name": "courtyard", "traits": ["cap", "arm"],
    "map": {"bounds": [0, 0, 100, 100], "obstacles": [
        {"rect": [56, 56, 38, 4]}, {"rect": [56, 90, 38, 4]}, {"rect": [56, 56, 4, 38]}, {"rect": [90, 56, 4, 38]}]},
    "robot_types": {"ground2": {"speed": 2, "traits": {"cap": 2}}, "ground1": {"speed": 3, "traits": {"cap": 1}},
                    "drone": {"speed": 5, "traits": {"cap": 1}, "aerial": True}},
    "robots": [{"name": "g1", "type": "ground2", "start": [10, 10]},
               {"name": "g2", "type": "ground1", "start": [20, 10]},
               {"name": "g3", "type": "ground2", "start": [75, 70]},
               {"name": "a1", "type": "drone", "start": [10, 20]}],
    "tasks": [{"name": "tin", "origin": [75, 75], "duration": 10, "requires": {"cap": 1}},
              {"name": "tout", "origin": [30, 40], "destination": [40, 20], "duration": 5, "requires": {"cap": 2}}],
}


@pytest.mark.parametrize("foil, dropped, team", [
    ("g1 -> tin", ["motion"], ["g3"]),  # g1 cannot get into the walled courtyard
    ("why is g1 assigned to tout", [], None),  # someone else must carry tout
])
def test_a_robot_that_cannot_reach_its_task_is_dropped_by_motion(foil: str, dropped: list[str],
                                                                 team: list[str] | None) -> None:
    domain = Domain.model_validate(COURTYARD)
    system = PLANNER.complete(domain, Allocation({"tin": ["g3"], "tout": ["g1"]}, domain))
    e = pipeline.explain(domain, system, [parse_question(foil, domain)], PLUGINS.explainer("cemrs"), "cemrs", context())
    n = nearest(e)
    assert n["found"] and [d["reason"] for d in n["dropped"]] == dropped
    if team is not None:
        assert n["allocation"]["tin"] == team
    if dropped:
        assert "  g1 cannot reach tin: the map has no route from (10, 10) to (75, 75)." in e.text.splitlines()
        assert (f'No feasible plan keeps your question "{parse_question(foil, domain).question()}", for the reason '
                "above.") in e.text.splitlines()
    else:
        assert "g1" not in n["allocation"]["tout"]
        expected = closest_by_brute_force(domain, system, [foil], 3)
        assert expected is not None and (n["distance"], round(n["makespan"], 6)) == expected


def test_the_search_stops_at_its_budget_and_says_so() -> None:
    domain = scenario("sar-1")
    system = plan(domain)
    questions = [parse_question("D3: dumptruck1 => ambulance1", domain)]
    application = apply_foil(domain, system.alloc(domain), questions, task_order(system))
    stopped = nearest_plan(domain, system, questions, application, PLANNER, budget=0)
    assert stopped.solution is None and not stopped.exact
    assert stopped.reason == "no feasible allocation was found within the search budget"
    full = nearest_plan(domain, system, questions, application, PLANNER)
    assert full.exact and full.solution is not None and 1 <= full.completes <= BUDGET
