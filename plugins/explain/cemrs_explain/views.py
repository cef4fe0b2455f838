"""Structured values handed to the templates: numbers, names and vectors, never text.

A template pack words, orders or leaves out whatever it likes; these views only gather
what belongs together (a task with its requirement vector and the robot types involved,
a robot with the time changes of its tasks, the speeds of a task's slowest member).
Their shapes are in values.py.
"""

from __future__ import annotations

from collections.abc import Sequence

from cemrs_core.plugin import (
    DEFAULTS,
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
from cemrs_explain.teams import Shortfall, needs_view, shortfalls, team_view
from cemrs_explain.timeline import breakdown, start_view
from cemrs_explain.values import (
    CapabilityView,
    EmptyCoalitionView,
    InfeasibilityView,
    NoMotionView,
    OtherView,
    PrecedenceView,
    Requirement,
    RobotView,
    Slowest,
    TaskLine,
    TaskTimeView,
    TaskView,
    TimedView,
    TraitDeficitView,
    TypeGroup,
)


def type_groups(domain: Domain, robots: Sequence[str]) -> list[TypeGroup]:
    """The robot types among ``robots`` (first-seen order), each once with its vector.

    Q is per type, so a wrong entry shows once per type; ``robots`` names the robots of
    that type in the group.
    """
    members: dict[str, list[str]] = {}
    for name in robots:
        members.setdefault(domain.robot(name).type, []).append(name)
    return [TypeGroup(type=rtype, vector=domain.type_vector(rtype), speed=domain.robot_types[rtype].speed,
                      robots=names) for rtype, names in members.items()]


def task_view(domain: Domain, task: str) -> TaskView:
    t = domain.task(task)
    return TaskView(name=task, kind=t.kind, requirement=list(domain.Y[domain.task_index[task]]),
                    duration=t.duration)


def capability_view(domain: Domain, factor: Factor, binary: set[str] | None = None) -> CapabilityView:
    """One F_A entry: the task, its requirement, and the robots of S and S' by type; and,
    for the operator's wording, the task's needs and each team's traits (teams.py)."""
    assert factor.subject is not None
    system, foil = list(factor.system), list(factor.foil)
    involved = [r.name for r in domain.robots if r.name in system or r.name in foil]
    binary = binary_traits(domain) if binary is None else binary
    return CapabilityView(
        needs=needs_view(domain, binary, factor.subject),
        system_team=team_view(domain, binary, factor.subject, system),
        foil_team=team_view(domain, binary, factor.subject, foil),
        task=task_view(domain, factor.subject),
        system=system,
        foil=foil,
        added=[r for r in foil if r not in system],
        removed=[r for r in system if r not in foil],
        groups=type_groups(domain, involved),
        system_groups=type_groups(domain, system),
        foil_groups=type_groups(domain, foil),
        factor=factor,
    )


def slowest(domain: Domain, coalition: Sequence[str]) -> Slowest | None:
    """The coalition member that sets the pace (lowest speed, then domain order)."""
    if not coalition:
        return None
    name = min(coalition, key=lambda r: (domain.phi[domain.robot_index[r]], domain.robot_index[r]))
    rtype = domain.robot(name).type
    return Slowest(robot=name, type=rtype, speed=domain.robot_types[rtype].speed)


def timed_view(factor: Factor) -> TimedView:
    change = factor.change if factor.change is not None else 0.0
    return TimedView(subject=factor.subject, system=factor.system, foil=factor.foil, change=change,
                     infinite=factor.infinite, critical=factor.critical, more=change > 0, less=change < 0,
                     factor=factor)


def task_time_view(domain: Domain, factor: Factor, system: Solution,
                   foil_solution: Solution) -> TaskTimeView:
    """A task time change, with the slowest member in S and S' and whether it changed."""
    assert factor.subject is not None
    before = slowest(domain, system.allocation.get(factor.subject, []))
    after = slowest(domain, foil_solution.allocation.get(factor.subject, []))
    changed = before is not None and after is not None and before.type != after.type
    return TaskTimeView(**vars(timed_view(factor)), task=task_view(domain, factor.subject),
                        slowest_system=before, slowest_foil=after, slowest_changed=changed)


def robot_views(domain: Domain, factors: Sequence[Factor], system: Solution,
                foil_solution: Solution, threshold: float = DEFAULTS.threshold,
                orders: Sequence[tuple[str, str]] = ()) -> list[RobotView]:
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
        robot = f.subject
        route = foil_solution.robots[robot].route if robot in foil_solution.robots else []
        tasks = [task_time_view(domain, task_factors[t], system, foil_solution)
                 for t in route if t in task_factors]
        rtype = domain.robot(robot).type
        parts = breakdown(domain, robot, system, foil_solution, threshold)
        starts = (start_view(domain, t, system, foil_solution, list(orders), threshold) for t in route)
        out.append(RobotView(
            **vars(timed_view(f)),
            robot=robot, type=rtype, speed=domain.robot_types[rtype].speed,
            idle=f.system > 0 and f.foil == 0, busy=f.system == 0 and f.foil > 0,
            moved=not printed_equal(f.system, f.foil),
            tasks=tasks, critical_tasks=[t for t in tasks if t.critical],
            shown=f.critical or any(t.critical for t in tasks),
            parts=parts,
            # the operator's wording lists a robot whose time changed beyond Z and prints so
            listed=f.critical and (not printed_equal(f.system, f.foil) or any(p.shown for p in parts.all())),
            starts=[s for s in starts if s is not None],
        ))
    return out


def infeasibility_views(domain: Domain, causes: Sequence[Cause],
                        system: Solution | None = None) -> list[InfeasibilityView]:
    """Causes grouped for reading: per uncovered task its shortfalls and coalition types;
    for the operator's wording also the task's needs (``requirements``), the team by type
    and, for a task left with nobody, the robots S gives it (``was``)."""
    out: list[InfeasibilityView | None] = []
    deficits: dict[str, tuple[int, list[TraitDeficit]]] = {}  # task -> (its place in out, its causes)
    binary = binary_traits(domain)
    for cause in causes:
        if isinstance(cause, TraitDeficit):
            if cause.task not in deficits:
                deficits[cause.task] = (len(out), [])
                out.append(None)
            deficits[cause.task][1].append(cause)
        elif isinstance(cause, EmptyCoalition):
            task = task_view(domain, cause.task)
            needs = [Requirement(trait=u, required=v) for u, v in zip(domain.traits, task.requirement, strict=True)
                     if v > 0]
            was = list(system.allocation.get(cause.task, [])) if system is not None else []
            out.append(EmptyCoalitionView(task=task, needs=needs, requirements=needs_view(domain, binary, cause.task),
                                          was=was))
        elif isinstance(cause, PrecedenceViolation):
            out.append(PrecedenceView(before=cause.before, after=cause.after, cycle=cause.cycle))
        elif isinstance(cause, NoMotionPlan):
            out.append(NoMotionView(robot=cause.robot, type=domain.robot(cause.robot).type, from_=list(cause.from_),
                                    to=list(cause.to), task=cause.task))
        else:  # a kind the templates know by its own fields (search_limit, ...)
            out.append(cause.model_dump(by_alias=True))
    for name, (at, group) in deficits.items():
        first = group[0]  # the task's coalition is the same in each of its causes
        short = [Shortfall(trait=c.trait, required=c.required, provided=c.provided) for c in group]
        out[at] = TraitDeficitView(
            task=task_view(domain, name), coalition=list(first.coalition),
            groups=type_groups(domain, first.coalition), shortfalls=short,
            requirements=needs_view(domain, binary, name),
            team=team_view(domain, binary, name, first.coalition), short=shortfalls(binary, name, short))
    return [v for v in out if v is not None]


def task_lines(domain: Domain, factors: Sequence[Factor], system: Solution, foil_solution: Solution,
               threshold: float, orders: Sequence[tuple[str, str]] = ()) -> list[TaskLine]:
    """Each task once, in S' order, whose critical time or start (later by more than Z)
    prints differently: ``time`` (a task time view) and ``start`` (timeline.start_view)."""
    times = {f.subject: f for f in factors if f.kind == "task_time" and f.critical}
    out = []
    for task in sorted(foil_solution.tasks, key=lambda t: (foil_solution.tasks[t].start, t)):
        f = times.get(task)
        time = task_time_view(domain, f, system, foil_solution) if f is not None else None
        if time is not None and printed_equal(time.system, time.foil):
            time = None
        start = start_view(domain, task, system, foil_solution, list(orders), threshold)
        if start is not None and printed_equal(start.system, start.foil):
            start = None
        if time is not None or start is not None:
            out.append(TaskLine(task=task, time=time, start=start))
    return out


def other_view(factor: Factor) -> OtherView:
    """A factor of a kind the comparator added (not one of the four built-in kinds)."""
    return OtherView(
        kind=factor.kind,
        label=factor.label or factor.kind.replace("_", " "),
        subject=factor.subject,
        system=factor.system,
        foil=factor.foil,
        unit=factor.unit or "",
        change=factor.change,
        infinite=factor.infinite,
        numeric=isinstance(factor.system, int | float) and isinstance(factor.foil, int | float),
    )
