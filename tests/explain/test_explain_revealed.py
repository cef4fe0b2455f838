"""What an explanation reveals of D is declared, both ways: every revealed value is in the
text, and every value of D the text shows is declared (``Explanation.revealed``)."""

from __future__ import annotations

import re

import pytest

from cemrs_core.app.manager import Plugins
from cemrs_core.model.entries import Entry, parse_entry, value_of
from cemrs_core.model.questions import Instead, Order, Why, WhyNot
from cemrs_core.model.solution import task_order
from cemrs_core.scenarios.loader import load_scenario

VECTOR = re.compile(r"\b([A-Za-z][A-Za-z0-9_-]*)\(\[([^\]]*)\]\)")
SPEED = re.compile(r"\b([A-Za-z][A-Za-z0-9_-]*)\((\d+(?:\.\d+)?)m/s\)")


def _g(x: float) -> str:
    return f"{x:g}"


def shown_entries(domain, text: str) -> dict[str, float]:
    """Every entry of D whose value the text shows, by the en pack's notations."""
    out: dict[str, float] = {}
    for name, inside in VECTOR.findall(text):
        values = [float(v) for v in inside.split(",")]
        if name in domain.robot_types:
            entries = [Entry("trait", name, u) for u in domain.traits]
        elif name in domain.task_index:
            entries = [Entry("requirement", name, u) for u in domain.traits]
        else:
            continue
        assert len(values) == len(entries), (name, inside)
        out.update({e.path: v for e, v in zip(entries, values, strict=True)})
    for name, speed in SPEED.findall(text):
        if name in domain.robot_types:
            out[Entry("speed", name).path] = float(speed)
    return out


def foils(domain, system):
    """Many questions of every kind, feasible and infeasible ones."""
    alloc = system.alloc(domain)
    robots = [r.name for r in domain.robots]
    out = []
    for t in domain.tasks:
        team = alloc.coalition(t.name)
        out += [[WhyNot(robot=r, task=t.name)] for r in robots if r not in team]
        out += [[Why(robot=r, task=t.name)] for r in team]
        out += [[Instead(task=t.name, replaced=team[0], by=r)] for r in robots if r not in team][:2]
    before = task_order(system)
    out += [[Order(first=b, second=a)] for a, b in before[:3]]
    return out


@pytest.fixture(scope="module")
def plugins():
    return Plugins.load()


def marked_entries(domain, e) -> dict[str, float]:
    """Every entry of D the operator's wording shows: its marked segments (the console's chips),
    each checked to print its entry's value (a speed also in km/h)."""
    out: dict[str, float] = {}
    for seg in e.segments:
        if seg.entry is None:
            continue
        value = value_of(domain, parse_entry(seg.entry, domain))
        if seg.entry.endswith(".speed"):
            assert seg.text == f"{value:g} m/s ({value * 3.6:.0f} km/h)", seg
        elif value == 1 and not re.search(r"\d", seg.text):
            assert seg.text.split()[0] in ("a", "an"), seg  # a trait had or needed, as a noun
        else:
            assert seg.text.endswith(f" {value:g}"), seg
        out[seg.entry] = value
    plain = "".join(seg.text for seg in e.segments if seg.entry is None)
    assert not re.search(r"\d m/s", plain), plain  # no speed goes unmarked
    return out


def owner(entry: str) -> str:
    return ".".join(entry.split(".")[:2])


@pytest.mark.parametrize("scenario", ["sar-1", "sar-3", "sar-5"])
@pytest.mark.parametrize("explainer", ["cemrs", "cmaoe"])
@pytest.mark.parametrize("style", ["detailed", "paper"])
def test_revealed_entries_and_the_text_agree_both_ways(plugins, scenario, explainer, style):
    domain = load_scenario(scenario)
    pipeline = plugins.pipeline("itags", explainer, explainer_options={"style": style})
    system = pipeline.plan(domain)
    checked = 0
    for questions in foils(domain, system):
        e = pipeline.explain(domain, system, questions)
        declared = {r.entry: r.value for r in e.revealed}
        assert "".join(seg.text for seg in e.segments) == e.text
        if style == "paper":
            shown = shown_entries(domain, e.text)  # Table III's vectors and speeds
            assert not any(seg.entry for seg in e.segments)
        else:
            shown = marked_entries(domain, e)
            # a complete list of traits shows the zeros it leaves out: revealed with its owner
            shown.update({x: v for x, v in declared.items() if v == 0 and any(owner(m) == owner(x) for m in shown)})
            # "it needs a stretcher and no other robot has one" shows the other types' zeros
            for trait in re.findall(r"it needs an? (\w+) and no other robot has one", e.text):
                shown.update({x: v for x, v in declared.items()
                              if v == 0 and x.startswith("robot_types.") and x.endswith(f".traits.{trait}")})
        for entry, value in declared.items():  # every revealed value is in the text ...
            assert entry in shown, f"{questions}: {entry} revealed but not shown:\n{e.text}"
            assert shown[entry] == pytest.approx(value), (entry, shown[entry], value)
            assert value == value_of(domain, parse_entry(entry, domain))
        for entry in shown:  # ... and every value of D the text shows is declared
            assert entry in declared, f"{questions}: the text shows {entry} undeclared:\n{e.text}"
        checked += 1
    assert checked >= 20
    if explainer == "cmaoe":
        assert all(not pipeline.explain(domain, system, q).revealed for q in foils(domain, system)[:3])


def test_cemrs_reveals_the_speeds_behind_a_slower_coalition(plugins):
    domain = load_scenario("sar-1")
    pipeline = plugins.pipeline("itags", "cemrs")
    e = pipeline.explain(domain, pipeline.plan(domain), [WhyNot(robot="dumptruck1", task="D1")])
    declared = {r.entry: r.value for r in e.revealed}
    assert declared["robot_types.dumptruck.speed"] == 4.0 and declared["robot_types.firetruck.speed"] == 7.0
    assert ("its slowest robot, firetruck1 at 7 m/s (25 km/h) -> dumptruck1 at 4 m/s (14 km/h)") in e.text
    chips = {seg.text: seg.entry for seg in e.segments if seg.entry}
    assert chips["4 m/s (14 km/h)"] == "robot_types.dumptruck.speed"
    assert chips["7 m/s (25 km/h)"] == "robot_types.firetruck.speed"


def test_a_plan_whose_S_is_infeasible_reveals_what_its_causes_show(tiny, tmp_path):
    import json

    from conftest import run_cli

    tiny["tasks"][0]["requires"]["capacity"] = 50  # beyond the whole team's 10
    path = tmp_path / "short.json"
    path.write_text(json.dumps(tiny))
    result = run_cli("plan", str(path), "--format", "json", "--no-timings")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert {"entry": "tasks.A.requires.capacity", "value": 50.0} in data["revealed"]
    text = run_cli("plan", str(path)).stdout
    for r in data["revealed"]:
        assert _g(r["value"]) in text
