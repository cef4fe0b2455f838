"""Text and JSON renderings of plans and explanations for the terminal."""

from __future__ import annotations

import json
import math
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # the models load with the command that prints them, not with the CLI
    from cemrs_core.domain import Domain
    from cemrs_core.explanation import Explanation
    from cemrs_core.foil import FoilQuestion
    from cemrs_core.plugin.protocols import Renderer
    from cemrs_core.solution import Solution

TIMING_KEYS = ("plan_seconds", "explain_seconds")


def _stats(stats: dict[str, Any], no_timings: bool) -> dict[str, Any]:
    if not no_timings:
        return dict(stats)
    return {k: v for k, v in stats.items() if not k.endswith("_seconds")}


def dumps(data: dict[str, Any]) -> str:
    return json.dumps(data, indent=2, allow_nan=False)


def plan_json(scenario: str, planner: str, solution: Solution, no_timings: bool,
              domain: Domain | None = None) -> dict[str, Any]:
    from cemrs_core.explanation import revealed_by_causes

    revealed = revealed_by_causes(domain, solution.causes) if domain is not None else []
    return {
        "scenario": scenario,
        "planner": planner,
        "solution": solution.to_json(),
        "revealed": [r.model_dump() for r in revealed],
        "stats": _stats(solution.stats, no_timings),
    }


def explain_json(scenario: str, planner: str, threshold: float, e: Explanation, no_timings: bool) -> dict[str, Any]:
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
        "revealed": [r.model_dump() for r in e.revealed],
        "claims": [c.model_dump() for c in e.claims],
        "notes": list(e.notes),
        "details": e.details,
        "stats": _stats({**e.system.stats, **e.stats}, no_timings),
    }


def question_lines(renderer: Renderer, questions: list[FoilQuestion]) -> str:
    """The ``Q: ...`` lines, worded by the pack's ``questions`` template."""
    return renderer.render("questions", questions=[q.model_dump(mode="json") for q in questions])


def _min(seconds: float) -> str:
    return f"{seconds / 60:6.1f}"


def plan_text(domain: Domain, solution: Solution) -> str:
    from cemrs_core.explanation import describe_cause_in

    lines: list[str] = [f"Scenario: {domain.name}"]
    if not solution.feasible:
        lines.append("No feasible plan:")
        for cause in solution.causes:
            lines.append("  * " + describe_cause_in(domain, cause))
        return "\n".join(lines)
    assert solution.makespan is not None
    lines.append("")
    width = max([4, *(len(t) for t in solution.tasks)])
    lines.append(f"{'task':<{width}}  {'coalition':<32} {'start':>6} {'finish':>6} {'min':>6}")
    for task, tp in sorted(solution.tasks.items(), key=lambda kv: (kv[1].start, kv[0])):
        team = ", ".join(solution.allocation[task])
        lines.append(f"{task:<{width}}  {team:<32} {_min(tp.start)} {_min(tp.finish)} {_min(tp.duration)}")
    lines.append("(times in minutes from the start)")
    lines.append("")
    lines.append("Routes:")
    for robot in domain.robots:
        rp = solution.robots.get(robot.name)
        if rp is None or not rp.route:
            lines.append(f"  {robot.name}: idle")
            continue
        hops = " -> ".join(f"{leg.to_task} ({leg.length / 1000:.2f} km)" for leg in rp.legs)
        lines.append(f"  {robot.name}: {hops}; done at {rp.makespan / 60:.1f} min")
    lines.append("")
    lines.append(gantt(domain, solution))
    lines.append("")
    lines.append(f"Makespan: {solution.makespan / 60:.2f} minutes ({solution.makespan:.1f} s)")
    return "\n".join(lines)


def gantt(domain: Domain, solution: Solution, width: int = 60) -> str:
    """One row per robot: '~' travelling, task initial while working, '.' waiting/idle."""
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
    rows.append(f"{'':<{name_w}}  (~ travel, letter = first letter of the task, . waiting or idle)")
    return "\n".join(rows)
