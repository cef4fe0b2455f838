"""CE-MRS end to end with the real planner: every infeasibility kind, several questions,
the Z boundary, idle and busy robots, better and empty foils, plugin swapping."""

from __future__ import annotations

import copy
import math
import re
from collections.abc import Sequence

import pytest
from conftest import BETTER, CRANE, TINY, WEAK
from explain_support import (
    SCENARIOS,
    context,
    explain,
    factor,
    lines,
    pct,
    plan,
    scenario,
    single_tasks,
)

from cemrs_core.app import CheckedPlanner, pipeline
from cemrs_core.base.errors import FoilError
from cemrs_core.model.domain import Domain
from cemrs_core.model.explanation import Factor
from cemrs_core.model.questions import parse_question
from cemrs_core.plugin import EmptyCoalition, NoMotionPlan, PrecedenceViolation, Solution, TraitDeficit
from cemrs_explain.explainer import CemrsExplainer

SAR1 = scenario("sar-1")


def unordered_pair(domain: Domain, system: Solution) -> tuple[str, str]:
    """Two tasks that overlap in S and that T does not order."""
    for a in domain.tasks:
        for b in domain.tasks:
            pa, pb = system.tasks[a.name], system.tasks[b.name]
            if a.name < b.name and pa.start < pb.finish and pb.start < pa.finish:
                return a.name, b.name
    raise AssertionError("no overlapping pair of tasks in S")


# --- infeasibility ------------------------------------------------------------------
def test_a_coalition_short_of_several_traits_names_each_with_required_and_provided() -> None:
    e = explain(SAR1, ["D3: dumptruck1 => ambulance1"])
    assert not e.feasible and e.foil_solution is None and e.factors == []
    assert e.causes == [
        TraitDeficit(task="D3", trait="capacity", required=4200, provided=2500, coalition=["ambulance1"]),
        TraitDeficit(task="D3", trait="forklift", required=1, provided=0, coalition=["ambulance1"]),
    ]
    # the task's needs and what the team brings, each trait by name and amount, then who brings it
    assert ("  D3 needs capacity 4200 and a forklift, but your team brings only capacity 2500 and "
            "no forklift:") in e.text.splitlines()
    assert "    ambulance1 (an ambulance): capacity 2500, a stretcher and an arm." in e.text.splitlines()
    assert "vectors" not in e.text and "[" not in e.text


def test_a_task_left_without_robots_is_named_with_its_requirement() -> None:
    task, robot = single_tasks(SAR1, plan(SAR1))[0]
    e = explain(SAR1, [f"{robot} -/-> {task}"])
    assert e.causes == [EmptyCoalition(task=task)]
    needs = [f"{u} {v:g}" if u == "capacity" else f"a{'n' if u[0] in 'aeiou' else ''} {u}"
             for u, v in zip(SAR1.traits, SAR1.Y[SAR1.task_index[task]], strict=True) if v > 0]
    wording = ", ".join(needs[:-1]) + " and " + needs[-1] if len(needs) > 1 else needs[0]
    assert (f"  {task} would have nobody: {robot} was its only robot. {task} needs {wording}."
            in e.text.splitlines())


def test_an_order_against_the_task_network_names_the_pair() -> None:
    e = explain(SAR1, ["why is C1 before H1"])
    assert not e.feasible
    assert e.causes == [PrecedenceViolation(before="C1", after="H1")]
    assert "  H1 cannot come before C1: the task network has C1 finish before H1 starts." in e.text.splitlines()


def test_two_orders_that_contradict_each_other_are_a_foil_error_naming_both() -> None:
    # cycles through the task network are causes (tests/core/test_core_rules.py); two asked
    # orders of the same pair contradict each other: the foil cannot be read as one question
    from cemrs_core.plugin import FoilError

    a, b = unordered_pair(SAR1, plan(SAR1))
    with pytest.raises(FoilError, match="contradict each other"):
        explain(SAR1, [f"{a} < {b}", f"{b} < {a}"])


def pocket_domain() -> Domain:
    """The tiny scenario with task B walled in: only the aerial drone1 can reach it."""
    data = copy.deepcopy(TINY)
    data["robot_types"]["drone"] = {"speed": 5, "traits": {"arm": 1}, "aerial": True}
    data["robots"].append({"name": "drone1", "type": "drone", "start": [95, 95]})
    data["tasks"][1]["origin"] = [85, 85]
    data["map"]["obstacles"] += [{"rect": [78, 78, 2, 14]}, {"rect": [90, 78, 2, 14]},
                                 {"rect": [78, 78, 14, 2]}, {"rect": [78, 90, 14, 2]}]
    return Domain.model_validate(data)


@pytest.mark.parametrize("foil", ["arm1 -> B", "B: drone1 => arm1"])
def test_a_robot_that_cannot_reach_a_task_is_named_with_both_points(foil: str) -> None:
    domain = pocket_domain()
    assert plan(domain).allocation["B"] == ["drone1"]
    e = explain(domain, [foil])
    assert not e.feasible
    motion = [c for c in e.causes if isinstance(c, NoMotionPlan)]
    assert motion and motion[0].robot == "arm1" and motion[0].to == (85.0, 85.0)
    start = list(motion[0].from_)
    assert f"arm1 cannot reach B: the map has no route from ({start[0]:g}, {start[1]:g}) to (85, 85)." in e.text


def test_every_cause_of_several_questions_is_listed() -> None:
    e = explain(SAR1, ["D3: dumptruck1 => ambulance1", "why is C1 before H1"])
    kinds = [c.kind for c in e.causes]
    assert kinds == ["trait_deficit", "trait_deficit", "precedence"]
    assert "D3 needs capacity 4200 and a forklift, but your team brings only" in e.text
    assert "H1 cannot come before C1" in e.text


# --- feasible foils -----------------------------------------------------------------
def test_several_questions_make_one_foil_allocation() -> None:
    system = plan(SAR1)
    e = explain(SAR1, ["dumptruck1 -> D1", "firetruck2 -> D3"])
    assert e.feasible and e.foil_solution is not None
    assert e.foil_solution.allocation["D1"] == sorted({*system.allocation["D1"], "dumptruck1"},
                                                      key=SAR1.robot_index.__getitem__)
    assert "firetruck2" in e.foil_solution.allocation["D3"]
    assert [f.subject for f in e.factors if f.kind == "allocation"] == ["D1", "D3"]
    assert [m.group(1) for m in lines(e.text, r"^(D1|D3) needs ")] == ["D1", "D3"]


def test_z_boundary_a_change_just_under_and_just_over() -> None:
    e = explain(SAR1, ["dumptruck1 -> D1"])
    robot = next(f for f in e.factors if f.kind == "robot_makespan" and f.change and not math.isinf(f.change)
                 and all(abs(t.change or 0) < abs(f.change) for t in e.factors if t.kind == "task_time"))
    c = abs(robot.change or 0.0)
    under = explain(SAR1, ["dumptruck1 -> D1"], threshold=c * (1 - 1e-6))
    over = explain(SAR1, ["dumptruck1 -> D1"], threshold=c * (1 + 1e-6))
    assert factor(under, "robot_makespan", robot.subject).critical
    assert not factor(over, "robot_makespan", robot.subject).critical
    done = rf"^  {robot.subject} is done {robot.system / 60:.1f} -> {robot.foil / 60:.1f} min$"
    assert lines(under.text, done)
    assert not lines(over.text, rf"^  {robot.subject} ")
    # allocation factors stay critical whatever Z
    assert all(f.critical for f in over.factors if f.kind == "allocation")


def test_a_robot_whose_tasks_all_go_to_another_becomes_idle() -> None:
    # Hand every task of one robot to another robot that is on none of them and keeps
    # each coalition covered, so the first robot is left with no work.
    def still_covered(d: Domain, s: Solution, robot: str, other: str) -> bool:
        for t in s.robots[robot].route:
            team = {*s.allocation[t], other} - {robot}
            have = sum(d.Q[d.robot_index[n]] for n in team)
            if other in s.allocation[t] or not (have + 1e-9 >= d.Y[d.task_index[t]]).all():
                return False
        return True

    domain, system, robot, other = next(
        (d, s, r.name, o.name)
        for d in map(scenario, SCENARIOS) for s in [plan(d)] for r in d.robots for o in d.robots
        if r.name != o.name and s.robots[r.name].route and still_covered(d, s, r.name, o.name)
    )
    e = explain(domain, [f"{t}: {robot} => {other}" for t in system.robots[robot].route])
    assert e.feasible
    idle = factor(e, "robot_makespan", robot)
    assert idle.system > 0 and idle.foil == 0.0 and idle.change == -1.0 and idle.critical
    assert (f"  {robot} has no task in your plan (in the system's it is done at {idle.system / 60:.1f} min)"
            in e.text.splitlines())


def test_a_robot_without_work_in_s_becomes_busy() -> None:
    data = copy.deepcopy(TINY)
    data["robots"].append({"name": "truck2", "type": "truck", "start": [95, 5]})  # far from A
    domain = Domain.model_validate(data)
    system = plan(domain)
    assert system.robot_makespan("truck2") == 0.0
    e = explain(domain, ["truck2 -> A"])
    busy = factor(e, "robot_makespan", "truck2")
    assert busy.system == 0.0 and busy.foil > 0 and busy.infinite and busy.critical
    assert busy.to_json()["change"] is None and busy.to_json()["infinite"] is True
    assert (f"  truck2 gets work in your plan: done at {busy.foil / 60:.1f} min (no task in the system's)"
            in e.text.splitlines())


def test_a_foil_better_than_s_says_the_planner_is_not_optimal() -> None:
    # Coverage-only, first-goal ITAGS (w_nsq=0, goal_nodes=0, no improvement phase) takes the
    # one slow robot that covers the lift at once; two fast small robots together are much
    # quicker. Built so, the test does not depend on how close default ITAGS gets to the optimum on any scenario.
    from explain_support import PLUGINS

    domain = Domain.model_validate(CRANE)
    planner = PLUGINS.planner("itags", WEAK)
    base = context()
    ctx = type(base)(planner=planner, planner_name="itags", comparator=base.comparator, filter=base.filter,
                     renderer=base.renderer, threshold=base.threshold)
    system = CheckedPlanner(planner, "itags").plan(domain)
    assert system.allocation["L1"] == ["crane1"]
    questions = [parse_question(q, domain) for q in BETTER]
    e = pipeline.explain(domain, system, questions, PLUGINS.explainer("cemrs"), "cemrs", ctx)
    assert e.feasible and e.details["better_than_system"]
    span = factor(e, "makespan")
    assert span.foil < span.system
    # the lead says the planner missed it, and by how much, before anything else
    assert e.text.splitlines()[0] == (
        f"The planner missed a better plan: yours takes {(span.system - span.foil) / 60:.1f} min "
        f"({pct(span.change or 0)}) less ({span.foil / 60:.1f} against {span.system / 60:.1f} min).")


def test_an_order_foil_can_be_equivalent_within_z() -> None:
    system = plan(SAR1)
    a, b = unordered_pair(SAR1, system)
    found = []
    for first, second in [(a, b), (b, a)]:
        e = explain(SAR1, [f"{second} < {first}"], threshold=10.0)  # asks first before second
        assert e.feasible and not any(f.kind == "allocation" for f in e.factors)
        if e.details["equivalent_within_threshold"]:
            found.append(e)
    assert found
    assert found[0].text.splitlines()[0].endswith(", within the 1000% threshold.")
    assert "Nothing else changes by more than the 1000% threshold." in found[0].text
    assert not any(f.critical for f in found[0].factors)


def test_a_foil_that_asks_nothing_new_is_answered_as_such() -> None:
    system = plan(SAR1)
    task, robot = single_tasks(SAR1, system)[0]
    e = explain(SAR1, [f"{robot} -> {task}"])
    assert e.feasible and e.factors == [] and e.causes == []
    assert e.foil_solution == system and e.details["case"] == "nothing_new"
    assert e.notes == [f"{robot} is already assigned to {task}"]
    assert e.text == (f"Your questions ask for what the system's plan already does: {robot} already does "
                      f"{task}. Your plan is the system's plan ({system.makespan / 60:.1f} min).")
    before = min(system.tasks, key=lambda n: system.tasks[n].finish)
    after = max(system.tasks, key=lambda n: system.tasks[n].start)
    e = explain(SAR1, [f"{after} < {before}"])  # asks `before` first: it already is
    assert e.details["case"] == "nothing_new" and f"{before} already comes before {after}" in e.text


def test_a_question_that_asks_nothing_new_beside_others_is_noted() -> None:
    task, robot = single_tasks(SAR1, plan(SAR1))[0]
    e = explain(SAR1, [f"{robot} -> {task}", "dumptruck1 -> D1"])
    assert e.feasible and e.details["case"] == "feasible"
    assert e.text.splitlines()[-1] == (f"Note: in the system's plan {robot} already does {task}, so that question "
                                       "asks nothing new.")


def test_instead_of_a_robot_that_does_not_do_the_task_is_an_error() -> None:
    with pytest.raises(FoilError, match="is not assigned to D3"):
        explain(SAR1, ["D3: ambulance1 => firetruck1"])


# --- factors, text and solutions agree ----------------------------------------------
FOILS = [["dumptruck1 -> D1"], ["firetruck2 -> D3"], ["dumptruck1 -> D1", "firetruck2 -> H1"],
         ["firetruck1 -> H2", "dumptruck1 -> C1"]]


@pytest.mark.parametrize("foils", FOILS)
def test_factors_agree_with_the_two_solutions(foils: Sequence[str]) -> None:
    e = explain(SAR1, foils)
    assert e.feasible and e.foil_solution is not None
    s, f = e.system, e.foil_solution
    assert e.system == plan(SAR1)
    changed = [t.name for t in SAR1.tasks if s.allocation[t.name] != f.allocation[t.name]]
    assert [x.subject for x in e.factors if x.kind == "allocation"] == changed
    for x in e.factors:
        if x.kind == "allocation":
            assert (x.system, x.foil) == (s.allocation[x.subject], f.allocation[x.subject])
            continue
        if x.kind == "makespan":
            expect = (s.makespan, f.makespan)
        elif x.kind == "task_time":
            expect = (s.tasks[x.subject].duration, f.tasks[x.subject].duration)
        else:
            expect = (s.robot_makespan(x.subject), f.robot_makespan(x.subject))
        assert (x.system, x.foil) == expect
        if x.system:
            assert x.change == pytest.approx((x.foil - x.system) / x.system)
        assert x.critical == (abs(x.change) > 0.1)
    assert len([x for x in e.factors if x.kind == "task_time"]) == len(SAR1.tasks)
    assert len([x for x in e.factors if x.kind == "robot_makespan"]) == len(SAR1.robots)


@pytest.mark.parametrize("foils", FOILS)
def test_numbers_in_the_text_agree_with_the_factors(foils: Sequence[str]) -> None:
    e = explain(SAR1, foils)
    span = factor(e, "makespan")
    system, foil = e.system, e.foil_solution
    assert foil is not None
    # the lead: how much longer (or shorter) and both makespans, in minutes
    m = re.match(r"^Your plan takes ([\d.]+) min \((\d+)%\) (longer|less) than the system's: ([\d.]+) against "
                 r"([\d.]+) min\.$", e.text.splitlines()[0])
    assert m is not None, e.text
    assert float(m.group(1)) == round(abs(span.foil - span.system) / 60, 1)
    assert m.group(2) + "%" == pct(span.change or 0)
    assert (m.group(3) == "longer") == (span.foil > span.system)
    assert (float(m.group(4)), float(m.group(5))) == (round(span.foil / 60, 1), round(span.system / 60, 1))
    # a line per critical task time and per critical robot finish that prints differently, and only those
    def printed(x: Factor) -> bool:
        return f"{x.system / 60:.1f}" != f"{x.foil / 60:.1f}"

    took = {m.group(1): (float(m.group(2)), float(m.group(3)))
            for m in lines(e.text, r"^  (\w+) takes ([\d.]+) -> ([\d.]+) min")}
    assert set(took) == {x.subject for x in e.factors if x.kind == "task_time" and x.critical and printed(x)}
    for task, (a, b) in took.items():
        x = factor(e, "task_time", task)
        assert (a, b) == (round(x.system / 60, 1), round(x.foil / 60, 1))
    done = {m.group(1): (float(m.group(2)), float(m.group(3)))
            for m in lines(e.text, r"^  (\w+) is done ([\d.]+) -> ([\d.]+) min")}
    for robot, (a, b) in done.items():
        x = factor(e, "robot_makespan", robot)
        assert x.critical and (a, b) == (round(x.system / 60, 1), round(x.foil / 60, 1))
    for x in e.factors:
        if x.kind == "robot_makespan" and x.critical and printed(x):
            assert lines(e.text, rf"^  {x.subject} (is done|has no task|gets work)")
    for m in lines(e.text, r"^  (\w+) starts ([\d.]+) -> ([\d.]+) min"):
        a, b = system.tasks[m.group(1)].start, foil.tasks[m.group(1)].start
        assert (float(m.group(2)), float(m.group(3))) == (round(a / 60, 1), round(b / 60, 1))
        assert b > a * 1.1  # later by more than Z


# --- the explainer works through the context's parts ----------------------------------
class MakespanOnly:
    def compare(self, domain: Domain, system: Solution, foil: Solution) -> list[Factor]:
        return [Factor(kind="makespan", subject=None, system=system.makespan, foil=foil.makespan,
                       change=((foil.makespan or 0) - (system.makespan or 0)) / (system.makespan or 1))]


class AllocationOnly:
    def compare(self, domain: Domain, system: Solution, foil: Solution) -> list[Factor]:
        return [Factor(kind="allocation", subject=t.name, system=system.allocation[t.name],
                       foil=foil.allocation[t.name], change=None)
                for t in domain.tasks if system.allocation[t.name] != foil.allocation[t.name]]


class NothingCritical:
    def select(self, factors: Sequence[Factor], threshold: float) -> list[Factor]:
        return [f.model_copy(update={"critical": False}) for f in factors]


def test_a_swapped_comparator_and_filter_are_the_ones_used() -> None:
    e = explain(SAR1, ["dumptruck1 -> D1"], comparator=MakespanOnly())
    assert [f.kind for f in e.factors] == ["makespan"]
    assert " needs " not in e.text and e.text.startswith("Your plan takes")
    only = explain(SAR1, ["dumptruck1 -> D1"], comparator=AllocationOnly())
    assert [f.kind for f in only.factors] == ["allocation"]
    assert only.text.startswith("D1 needs ") and "Your plan takes" not in only.text
    quiet = explain(SAR1, ["dumptruck1 -> D1"], filter_=NothingCritical())
    assert not any(f.critical for f in quiet.factors)
    assert "Nothing else changes by more than the 10% threshold." in quiet.text


def test_an_infeasible_system_solution_cannot_be_contrasted() -> None:
    broken = Solution(feasible=False, makespan=None, allocation={}, causes=[EmptyCoalition(task="D1")])
    with pytest.raises(Exception, match="system's solution is infeasible"):
        pipeline.explain(SAR1, broken, [parse_question("dumptruck1 -> D1", SAR1)], CemrsExplainer(), "cemrs",
                         context())
