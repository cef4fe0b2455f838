"""Text and JSON renderings of plans and explanations for the terminal."""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # the models load with the command that prints them, not with the CLI
    from cemrs_core.model.domain import Domain
    from cemrs_core.model.explanation import Explanation
    from cemrs_core.model.questions import Question
    from cemrs_core.model.solution import Solution
    from cemrs_core.plugin.protocols import Renderer

TIMING_KEYS = ("plan_seconds", "explain_seconds")


def _stats(stats: Mapping[str, Any], no_timings: bool) -> dict[str, Any]:
    if not no_timings:
        return dict(stats)
    return {k: v for k, v in stats.items() if not k.endswith("_seconds")}


def dumps(data: dict[str, Any]) -> str:
    return json.dumps(data, indent=2, allow_nan=False)


def plan_json(scenario: str, planner: str, solution: Solution, no_timings: bool,
              domain: Domain | None = None) -> dict[str, Any]:
    """The JSON document of ``cemrs plan`` (docs/reference/json.md): the solution, with the
    entries of D its causes reveal when ``domain`` is given; ``no_timings`` leaves out
    wall-clock seconds, so the same input gives the same bytes."""
    from cemrs_core.model.explanation import revealed_by_causes

    revealed = revealed_by_causes(domain, solution.causes) if domain is not None else []
    return {
        "scenario": scenario,
        "planner": planner,
        "solution": solution.to_json(),
        "revealed": [r.model_dump() for r in revealed],
        "stats": _stats(solution.stats, no_timings),
    }


def explain_json(scenario: str, planner: str, threshold: float, e: Explanation, no_timings: bool) -> dict[str, Any]:
    """The JSON document of ``cemrs explain`` (docs/reference/json.md) for explanation ``e``."""
    return {
        "scenario": scenario,
        "planner": planner,
        "explainer": e.explainer,
        "threshold": threshold,
        "foil": [q.model_dump(mode="json") for q in e.foil],
        "system": e.system.to_json(),
        "foil_solution": e.foil_solution.to_json() if e.foil_solution is not None else None,
        "feasible": e.feasible,
        "infeasibility": [i.model_dump(mode="json", by_alias=True) for i in e.causes],
        "factors": [f.to_json() for f in e.factors],
        "text": e.text,
        "segments": [s.to_json() for s in e.segments],
        "revealed": [r.model_dump() for r in e.revealed],
        "claims": [c.model_dump() for c in e.claims],
        "notes": list(e.notes),
        "details": e.details,
        "stats": _stats({**e.system.stats, **e.stats}, no_timings),
    }


def question_lines(renderer: Renderer, questions: list[Question]) -> str:
    """The ``Q: ...`` lines, worded by the pack's ``questions`` template."""
    return renderer.render("questions", questions=[q.model_dump(mode="json") for q in questions])


def _min(seconds: float) -> str:
    return f"{seconds / 60:6.1f}"


def plan_values(domain: Domain, solution: Solution) -> dict[str, Any]:
    """What a pack's ``plan`` template receives (docs/template-packs.md): the rows of the task
    table with the widths of their longest task and team, the routes, the Gantt chart's rows."""
    from cemrs_core.model.explanation import describe_cause_in

    ordered = sorted(solution.tasks.items(), key=lambda kv: (kv[1].start, kv[0]))
    rows: list[dict[str, Any]] = [{"task": task, "team": list(solution.allocation[task]), "start": tp.start,
                                   "finish": tp.finish, "duration": tp.duration} for task, tp in ordered]
    routes = []
    for robot in domain.robots:
        rp = solution.robots.get(robot.name)
        legs = [{"task": leg.to_task, "km": leg.length / 1000} for leg in rp.legs] if rp and rp.route else []
        routes.append({"robot": robot.name, "idle": not legs, "legs": legs,
                       "done": rp.makespan if rp is not None else 0.0})
    chart = gantt(domain, solution, legend=False) if solution.feasible else ""
    return {
        "name": domain.name, "feasible": solution.feasible, "makespan": solution.makespan,
        "causes": [describe_cause_in(domain, c) for c in solution.causes],
        "rows": rows, "routes": routes,
        "width": {"task": max([0, *(len(task) for task, _ in ordered)]),
                  "team": max([0, *(len(", ".join(solution.allocation[task])) for task, _ in ordered)])},
        "gantt": chart.splitlines(), "gantt_indent": max([0, *(len(r.name) for r in domain.robots)]) + 2,
    }


def plan_text(domain: Domain, solution: Solution, renderer: Renderer | None = None) -> str:
    """The plan as the terminal shows it: the pack's ``plan`` template when it has one."""
    has = getattr(renderer, "has", None)
    if renderer is not None and callable(has) and has("plan"):
        return renderer.render("plan", **plan_values(domain, solution))
    v = plan_values(domain, solution)
    lines: list[str] = [f"Scenario: {v['name']}"]
    if not solution.feasible:
        lines.append("No feasible plan:")
        lines += ["  * " + c for c in v["causes"]]
        return "\n".join(lines)
    assert solution.makespan is not None
    lines.append("")
    width, team_w = max(4, v["width"]["task"]), max(len("coalition"), v["width"]["team"])
    lines.append(f"{'task':<{width}}  {'coalition':<{team_w}} {'start':>6} {'finish':>6} {'min':>6}")
    for r in v["rows"]:
        team = ", ".join(r["team"])
        lines.append(f"{r['task']:<{width}}  {team:<{team_w}} {_min(r['start'])} {_min(r['finish'])} "
                     f"{_min(r['duration'])}")
    lines.append("(times in minutes from the start)")
    lines.append("")
    lines.append("Routes:")
    for route in v["routes"]:
        if route["idle"]:
            lines.append(f"  {route['robot']}: idle")
            continue
        hops = " -> ".join(f"{leg['task']} ({leg['km']:.2f} km)" for leg in route["legs"])
        lines.append(f"  {route['robot']}: {hops}; done at {route['done'] / 60:.1f} min")
    lines.append("")
    lines.append(gantt(domain, solution))
    lines.append("")
    lines.append(f"Makespan: {solution.makespan / 60:.2f} minutes ({solution.makespan:.1f} s)")
    return "\n".join(lines)


def gantt(domain: Domain, solution: Solution, width: int = 60, legend: bool = True) -> str:
    """One row per robot: '~' travelling, task initial while working, '.' waiting/idle;
    ``legend``: a last row saying so (a pack's ``plan`` template words its own)."""
    span = solution.makespan or 0.0
    if span <= 0:
        return ""
    scale = width / span
    name_w = max(len(r.name) for r in domain.robots)
    end = f"{span / 60:.0f} min" if span >= 120 else f"{span:.0f} s"
    rows = [f"{'':<{name_w}}  0{'':-<{width - 2}}{end}"]
    for robot in domain.robots:
        cells = ["."] * width
        rp = solution.robots.get(robot.name)
        for leg in rp.legs if rp else []:
            for c in range(math.floor(leg.depart * scale), min(width, math.ceil(leg.arrive * scale))):
                cells[c] = "~"
            tp = solution.tasks[leg.to_task]
            mark = leg.to_task[0]
            for c in range(math.floor(tp.start * scale), min(width, math.ceil(tp.finish * scale))):
                cells[c] = mark
        rows.append(f"{robot.name:<{name_w}}  {''.join(cells)}")
    if legend:
        rows.append(f"{'':<{name_w}}  (~ travel, letter = first letter of the task, . waiting or idle)")
    return "\n".join(rows)
