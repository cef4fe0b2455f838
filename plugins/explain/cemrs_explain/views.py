"""Structured values handed to the templates: numbers, names and vectors, never text.

A template pack words, orders or leaves out whatever it likes; these views only gather
what belongs together (a task with its requirement vector and the robot types involved,
a robot with the time changes of its tasks, the speeds of a task's slowest member).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from cemrs_core.plugin import (
    Cause,
    Domain,
    EmptyCoalition,
    Factor,
    NoMotionPlan,
    PrecedenceViolation,
    Solution,
    TraitDeficit,
    binary_traits,
)
from cemrs_explain.lead import printed_equal
from cemrs_explain.teams import needs_view, shortfalls, team_view
from cemrs_explain.timeline import breakdown, start_view


def type_groups(domain: Domain, robots: Sequence[str]) -> list[dict[str, Any]]:
    """The robot types among ``robots`` (first-seen order), each once with its vector.

    Q is per type, so a wrong entry shows once per type; ``robots`` names the robots of
    that type in the group.
    """
    groups: dict[str, dict[str, Any]] = {}
    for name in robots:
        rtype = domain.robot(name).type
        if rtype not in groups:
            groups[rtype] = {"type": rtype, "vector": domain.type_vector(rtype),
                             "speed": domain.robot_types[rtype].speed, "robots": []}
        groups[rtype]["robots"].append(name)
    return list(groups.values())


def task_view(domain: Domain, task: str) -> dict[str, Any]:
    t = domain.task(task)
    return {"name": task, "kind": t.kind, "requirement": list(domain.Y[domain.task_index[task]]),
            "duration": t.duration}


def capability_view(domain: Domain, factor: Factor, binary: set[str] | None = None) -> dict[str, Any]:
    """One F_A entry: the task, its requirement, and the robots of S and S' by type; and,
    for the operator's wording, the task's needs and each team's traits (teams.py)."""
    assert factor.subject is not None
    system, foil = list(factor.system), list(factor.foil)
    involved = [r.name for r in domain.robots if r.name in system or r.name in foil]
    binary = binary_traits(domain) if binary is None else binary
    return {
        "needs": needs_view(domain, binary, factor.subject),
        "system_team": team_view(domain, binary, factor.subject, system),
        "foil_team": team_view(domain, binary, factor.subject, foil),
        "task": task_view(domain, factor.subject),
        "system": system,
        "foil": foil,
        "added": [r for r in foil if r not in system],
        "removed": [r for r in system if r not in foil],
        "groups": type_groups(domain, involved),
        "system_groups": type_groups(domain, system),
        "foil_groups": type_groups(domain, foil),
        "factor": factor,
    }


def slowest(domain: Domain, coalition: Sequence[str]) -> dict[str, Any] | None:
    """The coalition member that sets the pace (lowest speed, then domain order)."""
    if not coalition:
        return None
    name = min(coalition, key=lambda r: (domain.phi[domain.robot_index[r]], domain.robot_index[r]))
    rtype = domain.robot(name).type
    return {"robot": name, "type": rtype, "speed": domain.robot_types[rtype].speed}


def timed_view(factor: Factor) -> dict[str, Any]:
    change = factor.change if factor.change is not None else 0.0
    return {
        "subject": factor.subject, "system": factor.system, "foil": factor.foil, "change": change,
        "infinite": factor.infinite, "critical": factor.critical,
        "more": change > 0, "less": change < 0, "factor": factor,
    }


def task_time_view(domain: Domain, factor: Factor, system: Solution,
                   foil: Solution) -> dict[str, Any]:
    """A task time change, with the slowest member in S and S' and whether it changed."""
    assert factor.subject is not None
    view = timed_view(factor)
    before = slowest(domain, system.allocation.get(factor.subject, []))
    after = slowest(domain, foil.allocation.get(factor.subject, []))
    changed = before is not None and after is not None and before["type"] != after["type"]
    view.update({"task": task_view(domain, factor.subject), "slowest_system": before,
                 "slowest_foil": after, "slowest_changed": changed})
    return view


def robot_views(domain: Domain, factors: Sequence[Factor], system: Solution,
                foil: Solution, threshold: float = 0.1,
                orders: Sequence[tuple[str, str]] = ()) -> list[dict[str, Any]]:
    """Each robot's makespan change and, under it, the time changes of its tasks in S'.

    A task appears under every robot of its coalition in S' (so every task of S' appears
    at least once); ``idle``/``busy`` mark a robot that loses or gains all its work.
    ``parts`` splits the robot's time into travel, work and waiting in S and S';
    ``starts`` lists its tasks whose start moved by more than Z and what held them.
    """
    task_factors = {f.subject: f for f in factors if f.kind == "task_time"}
    out = []
    for f in factors:
        if f.kind != "robot_makespan" or f.subject is None:
            continue
        view = timed_view(f)
        route = foil.robots[f.subject].route if f.subject in foil.robots else []
        tasks = [task_time_view(domain, task_factors[t], system, foil)
                 for t in route if t in task_factors]
        rtype = domain.robot(f.subject).type
        view.update({
            "robot": f.subject, "type": rtype, "speed": domain.robot_types[rtype].speed,
            "idle": f.system > 0 and f.foil == 0, "busy": f.system == 0 and f.foil > 0,
            "moved": not printed_equal(f.system, f.foil),
            "tasks": tasks, "critical_tasks": [t for t in tasks if t["critical"]],
            "shown": f.critical or any(t["critical"] for t in tasks),
            "parts": breakdown(domain, f.subject, system, foil, threshold),
            # the operator's wording lists a robot whose time changed beyond Z and prints so
            "listed": f.critical and (not printed_equal(f.system, f.foil)
                                      or any(p["shown"] for p in breakdown(domain, f.subject, system, foil,
                                                                            threshold).values())),
            "starts": [s for s in (start_view(domain, t, system, foil, list(orders), threshold) for t in route)
                       if s is not None],
        })
        out.append(view)
    return out


def infeasibility_views(domain: Domain, causes: Sequence[Cause],
                        system: Solution | None = None) -> list[dict[str, Any]]:
    """Causes grouped for reading: per uncovered task its shortfalls and coalition types;
    for the operator's wording also the task's needs (``requirements``), the team by type
    and, for a task left with nobody, the robots S gives it (``was``)."""
    out: list[dict[str, Any]] = []
    deficits: dict[str, dict[str, Any]] = {}
    binary = binary_traits(domain)
    for cause in causes:
        if isinstance(cause, TraitDeficit):
            if cause.task not in deficits:
                deficits[cause.task] = {
                    "kind": "trait_deficit", "task": task_view(domain, cause.task),
                    "coalition": list(cause.coalition),
                    "groups": type_groups(domain, cause.coalition), "shortfalls": [],
                    "requirements": needs_view(domain, binary, cause.task),
                    "team": team_view(domain, binary, cause.task, cause.coalition), "short": [],
                }
                out.append(deficits[cause.task])
            short = {"trait": cause.trait, "required": cause.required, "provided": cause.provided}
            deficits[cause.task]["shortfalls"].append(short)
            deficits[cause.task]["short"] += shortfalls(domain, binary, cause.task, [short])
        elif isinstance(cause, EmptyCoalition):
            task = task_view(domain, cause.task)
            needs = [{"trait": u, "required": v} for u, v in zip(domain.traits, task["requirement"],
                                                                  strict=True) if v > 0]
            was = list(system.allocation.get(cause.task, [])) if system is not None else []
            out.append({"kind": "empty_coalition", "task": task, "needs": needs,
                        "requirements": needs_view(domain, binary, cause.task), "was": was})
        elif isinstance(cause, PrecedenceViolation):
            out.append({"kind": "precedence", "before": cause.before, "after": cause.after,
                        "cycle": cause.cycle})
        elif isinstance(cause, NoMotionPlan):
            rtype = domain.robot(cause.robot).type
            out.append({"kind": "no_motion_plan", "robot": cause.robot, "type": rtype,
                        "from": list(cause.from_), "to": list(cause.to), "task": cause.task})
        else:  # a kind the templates know by its own fields (search_limit, ...)
            out.append(cause.model_dump(by_alias=True))
    return out


def task_lines(domain: Domain, factors: Sequence[Factor], system: Solution, foil: Solution,
               threshold: float, orders: Sequence[tuple[str, str]] = ()) -> list[dict[str, Any]]:
    """Each task once, in S' order, whose critical time or start (later by more than Z)
    prints differently: ``time`` (a task time view) and ``start`` (timeline.start_view)."""
    times = {f.subject: f for f in factors if f.kind == "task_time" and f.critical}
    out = []
    for task in sorted(foil.tasks, key=lambda t: (foil.tasks[t].start, t)):
        f = times.get(task)
        time = task_time_view(domain, f, system, foil) if f is not None else None
        if time is not None and printed_equal(time["system"], time["foil"]):
            time = None
        start = start_view(domain, task, system, foil, list(orders), threshold)
        if start is not None and printed_equal(start["system"], start["foil"]):
            start = None
        if time is not None or start is not None:
            out.append({"task": task, "time": time, "start": start})
    return out


def other_view(factor: Factor) -> dict[str, Any]:
    """A factor of a kind the comparator added (not one of the four built-in kinds)."""
    return {
        "kind": factor.kind,
        "label": factor.label or factor.kind.replace("_", " "),
        "subject": factor.subject,
        "system": factor.system,
        "foil": factor.foil,
        "unit": factor.unit or "",
        "change": factor.change,
        "infinite": factor.infinite,
        "numeric": isinstance(factor.system, int | float) and isinstance(factor.foil, int | float),
    }
