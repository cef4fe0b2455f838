"""The CP-SAT model of the joint problem: who does each task, in what order, and when.

Times are integers of ``resolution`` seconds, every duration and travel time rounded
*down*, so any schedule's value in the model is at most its true makespan and the
solver's bound is a true lower bound on the optimum (the answer is then timed exactly by
the core's ``schedule_allocation``). Per task m: a start ``s_m``, a duration ``d_m`` and,
per robot n, a membership ``x_mn`` (a constant when the allocation is given):

- **coverage**: each task has a robot and, per trait, at least what it requires (traits
  scaled to integers of 1e-6);
- **task time**: ``d_m >= w_m + length / speed_n`` for every member n (the ground length
  when any member drives, the straight one when all fly), so the slowest member counts;
- **one task at a time, with travel**: each robot's tasks form a circuit through a depot
  node (its start); an arc m -> k forces ``s_k >= s_m + d_m + travel_n(m -> k)``, an arc
  from the depot ``s_m >= travel_n(start -> m)``, a task the robot skips is a self-loop,
  an idle robot the depot's self-loop. Members share ``s_m``, so a coalition starts when
  its last member arrives. An optional interval per robot and task, under one no-overlap
  per robot, repeats this more weakly for stronger propagation;
- **precedence** (the task network and any asked orders): ``s_b >= s_a + d_a``; an arc
  that would run against it (k before m in the network, m -> k on a route) is left out;
- **objective**: the makespan, at least every ``s_m + d_m``.

Only robots that can reach a task and bring something it requires are candidates for it
(an extra member never makes a plan shorter: it can only slow the coalition down).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from cemrs_core.plugin import Arcs, Domain, Membership, add_coverage, cp_model
from cemrs_exact.travel import Travel


@dataclass
class JointModel:
    model: cp_model.CpModel
    resolution: float
    member: list[list[Membership]]  # [m][n]
    start: list[cp_model.IntVar] = field(default_factory=list)
    duration: list[cp_model.IntVar | int] = field(default_factory=list)
    arcs: list[Arcs] = field(default_factory=list)  # per robot; -1: depot
    makespan: cp_model.IntVar | None = None

    def units(self, seconds: float) -> int:
        """Seconds as model units, rounded down (a hair below, against float noise)."""
        return max(0, math.floor(seconds / self.resolution - 1e-9))


def candidates(domain: Domain, travel: Travel, m: int) -> list[int]:
    """Robots that can do task m and bring a trait it requires (any able one if none)."""
    able = [n for n in range(travel.n_robots) if travel.can_work(n, m)]
    need = domain.Y[m] > 0
    if not need.any():
        return able
    return [n for n in able if (domain.Q[n][need] > 0).any()]


def arc_count(domain: Domain, travel: Travel) -> int:
    """The robot-task arcs of the model with free coalitions: what building it costs."""
    tasks = [0] * travel.n_robots
    for m in range(travel.n_tasks):
        for n in candidates(domain, travel, m):
            tasks[n] += 1
    return sum(k * k for k in tasks)


def build(domain: Domain, travel: Travel, fixed: Sequence[Sequence[int]] | None,
          precedence: Sequence[tuple[int, int]], resolution: float, horizon: float) -> JointModel:
    """The model; ``fixed`` gives every task's coalition (None: the solver chooses them)."""
    model = cp_model.CpModel()
    if fixed is None:
        member: list[list[Membership]] = [[False] * travel.n_robots for _ in range(travel.n_tasks)]
        for m in range(travel.n_tasks):
            for n in candidates(domain, travel, m):
                member[m][n] = model.new_bool_var(f"x{m},{n}")
    else:
        member = [[n in set(fixed[m]) for n in range(travel.n_robots)] for m in range(travel.n_tasks)]
    jm = JointModel(model, resolution, member)
    top = jm.units(horizon) + 1
    jm.start = [model.new_int_var(0, top, f"s{m}") for m in range(travel.n_tasks)]
    jm.duration = [_duration(jm, travel, m, top) for m in range(travel.n_tasks)]
    ends = [model.new_int_var(0, top, f"e{m}") for m in range(travel.n_tasks)]
    for m in range(travel.n_tasks):
        model.add(ends[m] == jm.start[m] + jm.duration[m])
    if fixed is None:
        for m, row in enumerate(jm.member):
            add_coverage(model, row, domain.Q, domain.Y[m])
    for a, b in sorted(set(precedence)):
        model.add(jm.start[b] >= ends[a])
    before = ancestors(travel.n_tasks, precedence)
    for n in range(travel.n_robots):
        jm.arcs.append(_circuit(jm, travel, n, before, ends))
        _no_overlap(jm, n, ends)
    jm.makespan = model.new_int_var(0, top, "makespan")
    model.add_max_equality(jm.makespan, ends)
    model.minimize(jm.makespan)
    return jm


def ancestors(n_tasks: int, precedence: Sequence[tuple[int, int]]) -> dict[int, set[int]]:
    """Per task, every task that must finish before it starts (the precedence's closure)."""
    preds: dict[int, set[int]] = {m: set() for m in range(n_tasks)}
    for a, b in precedence:
        preds[b].add(a)
    out: dict[int, set[int]] = {}

    def visit(m: int) -> set[int]:
        if m not in out:
            out[m] = set()  # set first: the callers refuse cycles, and this ends on one anyway
            for p in preds[m]:
                out[m] |= {p} | visit(p)
        return out[m]

    for m in range(n_tasks):
        visit(m)
    return out


def _duration(jm: JointModel, travel: Travel, m: int, top: int) -> cp_model.IntVar | int:
    row = jm.member[m]
    if all(isinstance(x, bool) for x in row):
        return jm.units(travel.task_time(m, [n for n, x in enumerate(row) if x is True]))
    model = jm.model
    duration = model.new_int_var(jm.units(travel.work[m]), top, f"d{m}")
    chosen = [(n, x) for n, x in enumerate(row) if not isinstance(x, bool)]
    drivers = [x for n, x in chosen if not travel.aerial[n]]
    flyers = [(n, x) for n, x in chosen if travel.aerial[n]]
    for n, x in chosen:  # a driver's own length is the ground one; a flyer's the straight one
        model.add(duration >= jm.units(travel.task_time(m, [n]))).only_enforce_if(x)
    if drivers and flyers:  # a flyer with a driver moves on the ground, at its own speed
        ground = model.new_bool_var(f"ground{m}")
        model.add_max_equality(ground, drivers)
        for n, x in flyers:
            slow = travel.work[m] + travel.ground_len[m] / travel.speed[n]
            model.add(duration >= jm.units(slow)).only_enforce_if([x, ground])
    return duration


def _circuit(jm: JointModel, travel: Travel, n: int, before: Mapping[int, set[int]],
             ends: Sequence[cp_model.IntVar]) -> Arcs:
    model = jm.model
    mine = [m for m in range(travel.n_tasks) if jm.member[m][n] is not False]
    if not mine:
        return {}
    node = {m: i + 1 for i, m in enumerate(mine)}
    arcs: Arcs = {}
    circuit: list[tuple[int, int, cp_model.LiteralT]] = []
    for m in mine:
        x = jm.member[m][n]
        if not isinstance(x, bool):
            circuit.append((node[m], node[m], x.Not()))
        first = model.new_bool_var(f"r{n}:>{m}")
        model.add(jm.start[m] >= jm.units(travel.start[n][m])).only_enforce_if(first)
        last = model.new_bool_var(f"r{n}:{m}>")
        arcs[(-1, m)], arcs[(m, -1)] = first, last
        circuit += [(0, node[m], first), (node[m], 0, last)]
        for k in mine:
            hop = travel.move[n][m][k]
            if k == m or k in before[m] or not math.isfinite(hop):
                continue  # k must finish before m starts: m -> k cannot be on a route
            lit = model.new_bool_var(f"r{n}:{m}>{k}")
            model.add(jm.start[k] >= ends[m] + jm.units(hop)).only_enforce_if(lit)  # two variables: fast
            arcs[(m, k)] = lit
            circuit.append((node[m], node[k], lit))
    if not any(jm.member[m][n] is True for m in mine):
        circuit.append((0, 0, model.new_bool_var(f"r{n}:idle")))
    model.add_circuit(circuit)
    return arcs


def _no_overlap(jm: JointModel, n: int, ends: Sequence[cp_model.IntVar]) -> None:
    intervals = []
    for m, row in enumerate(jm.member):
        x = row[n]
        if x is False:
            continue
        if x is True:
            intervals.append(jm.model.new_interval_var(jm.start[m], jm.duration[m], ends[m], f"i{m},{n}"))
        else:
            intervals.append(jm.model.new_optional_interval_var(jm.start[m], jm.duration[m], ends[m], x,
                                                                f"i{m},{n}"))
    if len(intervals) > 1:
        jm.model.add_no_overlap(intervals)


def add_hint(jm: JointModel, coalitions: Sequence[Sequence[int]], routes: Sequence[Sequence[int]],
             starts: Sequence[float]) -> None:
    """A full first solution: its memberships, arcs and (rounded-down) starts."""
    model = jm.model
    for m, row in enumerate(jm.member):
        for n, x in enumerate(row):
            if not isinstance(x, bool):
                model.add_hint(x, n in coalitions[m])
    for n, arcs in enumerate(jm.arcs):
        route = list(routes[n])
        used = set(zip([-1, *route], [*route, -1], strict=True)) if route else set()
        for arc, lit in arcs.items():
            model.add_hint(lit, arc in used)
    for m, s in enumerate(starts):
        model.add_hint(jm.start[m], jm.units(s))
