"""`cemrs --planner itags --explainer cmaoe explain ...` as a user runs it, for every foil kind."""

from __future__ import annotations

import json

import pytest


def plan(cli) -> dict[str, list[str]]:
    out = cli("--planner", "itags", "plan", "sar-1", "--format", "json")
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)["solution"]["allocation"]


def foils_of_every_kind(allocation: dict[str, list[str]]) -> list[str]:
    """One foil per kind, in the short and the question form, chosen from S."""
    d3 = allocation["D3"][0]
    d1 = allocation["D1"][0]
    outsider = next(r for r in ("dumptruck1", "firetruck1", "firetruck2", "ambulance1")
                    if r not in allocation["D1"])
    return [
        "firetruck1 -> D3" if "firetruck1" not in allocation["D3"] else "firetruck2 -> D3",
        f"{d3} -/-> D3",
        f"D1: {d1} => {outsider}",
        "H1 < H2",
        f"why does {outsider} do D1 instead of {d1}",
        "why is ambulance1 assigned to H1",
    ]


def test_every_foil_kind_runs(cli):
    for foil in foils_of_every_kind(plan(cli)):
        out = cli("--planner", "itags", "--explainer", "cmaoe", "explain", "sar-1", "--foil", foil)
        assert out.returncode == 0, (foil, out.stderr)
        lines = out.stdout.splitlines()
        assert lines[0].startswith("Q: ")
        body = "\n".join(lines[1:])
        # the operator's wording: how your plan compares, or in a plain sentence why there is none
        # ... a repaired S' is not the plan asked for, and is not called "your plan"
        assert (body.startswith(("Your plan takes ", "The closest feasible plan that answers your question takes "))
                or body.startswith("No feasible plan answers this question, so CMAoE has nothing to compare")), \
            (foil, body)
        assert "Error in foil" not in body


def test_json_gives_the_foil_solution_distance_differences_and_text(cli):
    allocation = plan(cli)
    d3 = allocation["D3"][0]
    args = ("--planner", "itags", "--explainer", "cmaoe", "--format", "json", "--no-timings",
            "explain", "sar-1", "--foil", f"{d3} -/-> D3")
    out = cli(*args)
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["explainer"] == "cmaoe" and data["feasible"] is True
    foil = data["foil_solution"]
    assert d3 not in foil["allocation"]["D3"]
    details = data["details"]
    changed = {(c["task"], c["robot"]) for c in details["changes"]}
    assert len(changed) == details["distance"]
    for task, team in foil["allocation"].items():
        for robot in ("dumptruck1", "firetruck1", "firetruck2", "ambulance1"):
            moved = (robot in team) != (robot in data["system"]["allocation"][task])
            assert moved == ((task, robot) in changed)
    makespan = next(f for f in data["factors"] if f["kind"] == "makespan")
    assert makespan["system"] == data["system"]["makespan"] and makespan["foil"] == foil["makespan"]
    assert details["table"]["makespan"]["difference"] == pytest.approx(foil["makespan"] - data["system"]["makespan"])
    for f in data["factors"]:
        if f["kind"] == "task_time":
            assert f["foil"] == foil["tasks"][f["subject"]]["duration"]
    diff = foil["makespan"] - data["system"]["makespan"]
    repaired = any(c["by"] == "repair" for c in details["changes"])
    subject = "The closest feasible plan that answers your question" if repaired else "Your plan"
    assert data["text"].startswith(f"{subject} takes {abs(diff) / 60:.1f} min {'longer' if diff > 0 else 'less'} "
                                   "than the system's: ")
    assert data["stats"]["search"] == "exact" and "explain_seconds" not in data["stats"]
    again = cli(*args)
    assert again.stdout == out.stdout  # same input and seed: byte-identical


def test_json_when_nothing_satisfies_the_foil(cli):
    out = cli("--explainer", "cmaoe", "--format", "json", "explain", "sar-1", "--foil", "C1 < H1")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["foil_solution"] is None and data["feasible"] is False
    assert data["text"] == ("No feasible plan answers this question, so CMAoE has nothing to compare with the "
                            "system's plan: the orders you ask for and the task network form a cycle, C1 -> H1 -> C1.")
    assert any(r["kind"] == "precedence" for r in data["infeasibility"])


def test_options_from_the_command_line(cli):
    out = cli("--explainer", "cmaoe", "--explainer-opt", "max_schedules=1", "--format", "json",
              "explain", "sar-1", "--foil", "firetruck1 -/-> D1", "--foil", "firetruck2 -/-> D1")
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["stats"]["search"] == "bounded"
    bad = cli("--explainer", "cmaoe", "--explainer-opt", "max_nodes=3", "explain", "sar-1",
              "--foil", "firetruck1 -> D3")
    assert bad.returncode == 2 and "max_schedules" in bad.stderr
