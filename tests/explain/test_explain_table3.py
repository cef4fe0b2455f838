"""The three Table III situations: a deliberately wrong D shows in the explanation.

Each test corrupts one entry of a built-in scenario (as the paper's study did), plans S
with the wrong domain, asks the foil an operator would ask, and checks that the text
shows the wrong value where the operator can see it. They run the paper's own wording
(``style=paper``); the last tests show what the default, detailed style adds.
"""

from __future__ import annotations

import pytest
from explain_support import SCENARIOS, explain, factor, lines, pct, plan, scenario

from cemrs_core.plugin import TraitDeficit


@pytest.mark.parametrize("name", SCENARIOS[:3])
def test_wrong_robot_trait_shows_the_wrong_vector(name: str) -> None:
    # Q error: the ambulance type is given a forklift it does not have
    right = scenario(name)
    wrong = right.with_trait("ambulance", "forklift", 1)
    system = plan(wrong)
    task, robot = next((t, r) for t, r in [(t.name, system.allocation[t.name][0]) for t in wrong.tasks
                                           if t.kind == "small_debris"] if r.startswith("firetruck"))
    foil = f"{task}: {robot} => ambulance1"
    e = explain(wrong, [foil], style="paper")
    assert e.feasible
    req = "[" + ", ".join(f"{v:g}" for v in wrong.Y[wrong.task_index[task]]) + "]"
    (line,) = [m.string for m in lines(e.text, r"can work " + task)]
    assert "ambulance([2500, 1, 1, 1]) and" in line or "and ambulance([2500, 1, 1, 1])" in line
    assert f"can work {task}({req})" in line
    assert "(vectors: capacity, stretcher, arm, forklift)" in e.text
    # with the right D the same question (on its own S) is infeasible: the ambulance lacks a forklift
    (owner,) = plan(right).allocation[task]
    fixed = explain(right, [f"{task}: {owner} => ambulance1"], style="paper")
    assert not fixed.feasible and fixed.foil_solution is None
    assert f"ambulance([2500, 1, 1, 0]) cannot work {task}({req}) (ambulance1): lacks forklift " \
           "(required 1, provided 0)" in fixed.text
    assert TraitDeficit(task=task, trait="forklift", required=1, provided=0, coalition=["ambulance1"]) \
        in fixed.causes


@pytest.mark.parametrize("name", SCENARIOS[:3])
def test_wrong_task_requirement_shows_the_wrong_requirement(name: str) -> None:
    # Y* error: D1 is said to need a stretcher, so S drags the ambulance to the debris
    wrong = scenario(name).with_requirement("D1", "stretcher", 1)
    system = plan(wrong)
    assert "ambulance1" in system.allocation["D1"]
    req = "[" + ", ".join(f"{v:g}" for v in wrong.Y[wrong.task_index["D1"]]) + "]"
    assert req.split(", ")[1] == "1"
    e = explain(wrong, ["why is ambulance1 assigned to D1"], style="paper")
    assert not e.feasible
    others = [r for r in system.allocation["D1"] if r != "ambulance1"]
    assert f"cannot work D1({req}) ({', '.join(others)}): lacks stretcher (required 1, provided 0)" in e.text
    helper = next(r for r in ("dumptruck1", "firetruck1", "firetruck2") if r not in system.allocation["D1"])
    feasible = explain(wrong, [f"{helper} -> D1"], style="paper")  # a forklift robot S does not already put on D1
    assert feasible.feasible
    (line,) = [m.string for m in lines(feasible.text, r"can work D1")]
    assert f"can work D1({req})" in line and "ambulance([2500, 1, 1, 0])" in line


@pytest.mark.parametrize("name", SCENARIOS[:3])
def test_wrong_speed_shows_both_speeds_and_the_task_time_change(name: str) -> None:
    # phi error: the ambulance type is given 40 m/s instead of 8
    wrong = scenario(name).with_speed("ambulance", 40)
    system = plan(wrong)
    assert system.allocation["H1"] == ["ambulance1"]
    e = explain(wrong, ["firetruck1 -> H1"], style="paper")
    assert e.feasible
    h1 = factor(e, "task_time", "H1")
    assert h1.critical and h1.change is not None and h1.change > 0.1
    found = lines(e.text, r"^\s+\* H1 takes (\d+)% more time: ambulance\(40\.0m/s\) -> firetruck\(7\.0m/s\)$")
    assert found and all(m.group(1) + "%" == pct(h1.change) for m in found)
    # the task line sits under a robot line (the robots of H1's coalition in S')
    text = e.text.splitlines()
    first = next(i for i, ln in enumerate(text) if "* H1 takes" in ln)
    assert any(ln.strip().startswith(("* firetruck1 ", "* ambulance1 ")) for ln in text[:first])



def test_the_paper_style_words_robot_lines_as_table_iii() -> None:
    e = explain(scenario("sar-1"), ["dumptruck1 -> D1", "ambulance1 -> D1", "firetruck1 -/-> D1"], style="paper")
    assert lines(e.text, r"^    \* dumptruck1 takes \d+% more time$")  # nothing after the change
    assert "travel" not in e.text and "starts later" not in e.text


def test_a_wrong_speed_that_moves_work_through_travel_shows_the_speed() -> None:
    # phi error: the firetruck type is given half its speed; the text must show 3.5 m/s
    # on the robot lines even where no task's own duration changes
    wrong = scenario("sar-1").with_speed("firetruck", 3.5)
    system = plan(wrong)
    shown = 0
    for t in wrong.tasks:
        for r in ("firetruck1", "firetruck2"):
            if r in system.allocation[t.name]:
                continue
            e = explain(wrong, [f"{r} -> {t.name}"])
            if not e.feasible:
                continue
            for _m in lines(e.text, rf"^\s{{4}}\* ({r}) takes .*: travel [\d.]+ -> [\d.]+ min, "
                                   r"[\d.]+ -> [\d.]+ km at firetruck\(3\.5m/s\)"):
                shown += 1
            if any(x.entry == "robot_types.firetruck.speed" and x.value == 3.5 for x in e.revealed):
                shown += 1
    assert shown >= 2


def test_a_task_held_back_says_what_held_it() -> None:
    e = explain(scenario("sar-1"), ["dumptruck1 -> D1", "ambulance1 -> D1", "firetruck1 -/-> D1"])
    foil = e.foil_solution
    assert foil is not None
    held = lines(e.text, r"^  (\w+) starts [\d.]+ -> [\d.]+ min: it waits for (\w+), coming from (\w+)$")
    assert held
    for m in held:  # the named robot did the named task just before, and arrived as the task started
        task, robot, before = m.groups()
        route = foil.robots[robot].route
        assert route[route.index(task) - 1] == before
        assert foil.robots[robot].legs[route.index(task)].arrive == pytest.approx(foil.tasks[task].start)


@pytest.mark.parametrize("name", SCENARIOS[:3])
def test_the_operators_wording_shows_each_wrong_value_as_a_chip_of_its_entry(name: str) -> None:
    # the same three errors in the default wording: the wrong value by name, marked with its
    # entry so the console can open its editor
    def chips(e) -> set[tuple[str, str]]:
        return {(s.entry, s.text) for s in e.segments if s.entry}

    q = scenario(name).with_trait("ambulance", "forklift", 1)
    system = plan(q)
    task, robot = next((t.name, system.allocation[t.name][0]) for t in q.tasks
                       if t.kind == "small_debris" and system.allocation[t.name][0].startswith("firetruck"))
    e = explain(q, [f"{task}: {robot} => ambulance1"])
    assert "  You send ambulance1 (an ambulance): capacity 2500, a stretcher, an arm and a forklift." in e.text
    assert ("robot_types.ambulance.traits.forklift", "a forklift") in chips(e)
    y = scenario(name).with_requirement("D1", "stretcher", 1)
    e = explain(y, ["why is ambulance1 assigned to D1"])
    assert ", a stretcher, an arm and a forklift, but your team brings no stretcher" in e.text
    assert ("tasks.D1.requires.stretcher", "a stretcher") in chips(e)
    phi = scenario(name).with_speed("ambulance", 40)
    e = explain(phi, ["firetruck1 -> H1"])
    assert lines(e.text, r"^  H1 takes [\d.]+ -> [\d.]+ min: its slowest robot, ambulance1 at 40 m/s \(144 km/h\) -> "
                         r"firetruck1 at 7 m/s \(25 km/h\)$")
    assert ("robot_types.ambulance.speed", "40 m/s (144 km/h)") in chips(e)
