"""The CP-SAT model of the timing semantics, for fixed or for free coalitions.

Times are integers of ``resolution`` seconds. Each robot's tasks form a circuit through
a depot node (its start): an arc depot -> m makes task m its first, m -> k makes k follow
m, m -> depot makes m its last. The arc literals carry the travel times as conditional
lower bounds on the shared start of each task, so a coalition starts when its last
member arrives. Precedence pairs bound starts by finishes; the objective is the
makespan. With free coalitions (``member[m][n]`` a Boolean variable) the model also
asks for coverage and gives each task the duration of its slowest member, so the same
model gives the optimum over all allocations (the reference of the benchmarks).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

from cemrs_core.plugin import Arcs, Membership, cp_model, time_left
from cemrs_itags.scheduling.timing import Schedule
from cemrs_itags.tables import Tables

LEAN_TASKS = 12  # schedules of problems this small are solved lean (``solver_for``): 4x7 and 6x12 measured


@dataclass
class ScheduleModel:
    model: cp_model.CpModel
    resolution: float
    start: list[cp_model.IntVar]
    duration: list[cp_model.IntVar | int]
    member: list[list[Membership]]
    arcs: list[Arcs] = field(default_factory=list)  # per robot; -1: depot
    makespan: cp_model.IntVar | None = None

    def units(self, seconds: float) -> int:
        return int(round(seconds / self.resolution))


def build_model(
    tables: Tables,
    member: Sequence[Sequence[Membership]],
    precedence: Sequence[tuple[int, int]],
    resolution: float,
    horizon: float,
    model: cp_model.CpModel | None = None,
) -> ScheduleModel:
    """The model for ``member[m][n]`` (True, False or a Boolean variable of ``model``)."""
    model = model if model is not None else cp_model.CpModel()
    # A coarser unit when the horizon would not fit: every time stays an integer below
    # 2**50, so CP-SAT's 64-bit sums cannot overflow (the bounded scenario makes this rare).
    resolution = max(resolution, horizon / 2**50)
    sm = ScheduleModel(model, resolution, [], [], [list(row) for row in member])
    top = sm.units(horizon) + 1
    sm.start = [model.new_int_var(0, top, f"s{m}") for m in range(tables.n_tasks)]
    for m in range(tables.n_tasks):
        sm.duration.append(_duration(sm, tables, m, top))
    for a, b in sorted(set(precedence)):
        model.add(sm.start[b] >= sm.start[a] + sm.duration[a])
    for n in range(tables.n_robots):
        sm.arcs.append(_robot_circuit(sm, tables, n))
    sm.makespan = model.new_int_var(0, 2 * top, "makespan")
    for m in range(tables.n_tasks):
        model.add(sm.makespan >= sm.start[m] + sm.duration[m])
    model.minimize(sm.makespan)
    return sm


def _duration(sm: ScheduleModel, tables: Tables, m: int, top: int) -> cp_model.IntVar | int:
    row = sm.member[m]
    fixed = [n for n, x in enumerate(row) if x is True]
    if all(isinstance(x, bool) for x in row):
        return sm.units(tables.task_time(m, fixed)) if fixed else 0
    model = sm.model
    duration = model.new_int_var(sm.units(tables.work[m]), top, f"d{m}")
    ground = [x for n, x in enumerate(row) if x is not False and tables.mobility[n] == "ground"]
    any_ground: cp_model.IntVar | bool = False
    if ground:
        any_ground = model.new_bool_var(f"ground{m}")
        model.add_max_equality(any_ground, [_as_lit(model, x) for x in ground])
    for n, x in enumerate(row):
        if x is False:
            continue
        own = tables.task_len[tables.mobility[n]][m]
        if math.isinf(own):
            model.add(_as_lit(model, x) == 0)
            continue
        air = tables.task_len["aerial"][m] if "aerial" in tables.task_len else own
        lit = _as_lit(model, x)
        model.add(duration >= sm.units(tables.work[m] + air / tables.speed[n])).only_enforce_if(lit)
        if ground and not isinstance(any_ground, bool):
            g_len = tables.task_len["ground"][m]
            if math.isinf(g_len):
                model.add_bool_or([lit.Not(), any_ground.Not()])
            else:
                model.add(duration >= sm.units(tables.work[m] + g_len / tables.speed[n])
                          ).only_enforce_if([lit, any_ground])
    return duration


def _as_lit(model: cp_model.CpModel, x: Membership) -> cp_model.IntVar:
    if isinstance(x, bool):
        lit = model.new_bool_var("")
        model.add(lit == int(x))
        return lit
    return x


def _robot_circuit(sm: ScheduleModel, tables: Tables, n: int) -> Arcs:
    model = sm.model
    tasks = [m for m in range(tables.n_tasks) if sm.member[m][n] is not False]
    if not tasks:
        return {}
    arcs: Arcs = {}
    circuit: list[tuple[int, int, cp_model.LiteralT]] = []
    node = {m: i + 1 for i, m in enumerate(tasks)}
    for m in tasks:
        x = sm.member[m][n]
        if not isinstance(x, bool):
            circuit.append((node[m], node[m], x.Not()))
        travel = tables.start_time[n][m]
        if math.isfinite(travel):
            lit = model.new_bool_var(f"r{n}:depot>{m}")
            model.add(sm.start[m] >= sm.units(travel)).only_enforce_if(lit)
            arcs[(-1, m)] = lit
            circuit.append((0, node[m], lit))
        back = model.new_bool_var(f"r{n}:{m}>depot")
        arcs[(m, -1)] = back
        circuit.append((node[m], 0, back))
        for k in tasks:
            travel = tables.move_time[n][m][k]
            if k == m or math.isinf(travel):
                continue
            lit = model.new_bool_var(f"r{n}:{m}>{k}")
            model.add(
                sm.start[k] >= sm.start[m] + sm.duration[m] + sm.units(travel)
            ).only_enforce_if(lit)
            arcs[(m, k)] = lit
            circuit.append((node[m], node[k], lit))
    if any(sm.member[m][n] is not True for m in tasks):
        idle = model.new_bool_var(f"r{n}:idle")
        circuit.append((0, 0, idle))
        for m in tasks:
            x = sm.member[m][n]
            if isinstance(x, bool):
                model.add(idle == 0)
            else:
                model.add_implication(idle, x.Not())
    model.add_circuit(circuit)
    return arcs


def add_schedule_hint(sm: ScheduleModel, schedule: Schedule) -> None:
    """Give CP-SAT ``schedule`` (its starts and each robot's order) as a first solution."""
    for m, s in enumerate(schedule.start):
        sm.model.add_hint(sm.start[m], sm.units(s))
    for n, arcs in enumerate(sm.arcs):
        used = set(zip([-1, *schedule.routes[n]], [*schedule.routes[n], -1], strict=True))
        for arc, lit in arcs.items():
            sm.model.add_hint(lit, arc in used)


def solver_for(deterministic_seconds: float, seed: int, lean: bool = False) -> cp_model.CpSolver:
    """One worker, a fixed seed and a deterministic effort bound: same input, same answer.

    ``lean``: no presolve and no linear relaxation. On the allocation models of small
    problems (4x7, 6x12) the LP and the presolve cost 5-9 times the wall time of the search
    and prove nothing it does not: without them CP-SAT proves a 4x7 optimum in 8 ms instead
    of 50-80, and in 0.1 deterministic seconds at 6x12 finds shorter plans and proves more."""
    solver = cp_model.CpSolver()
    solver.parameters.num_workers = 1
    solver.parameters.random_seed = seed
    solver.parameters.max_deterministic_time = deterministic_seconds
    # presolve probing costs wall time its deterministic clock barely counts (seconds at
    # 10x20); the models here are solved as well without it
    solver.parameters.cp_model_probing_level = 0
    if lean:
        solver.parameters.linearization_level = 0
        solver.parameters.cp_model_presolve = False
    # Ctrl-C stops cemrs, not the search: CP-SAT's own handler would return a cut plan, and it
    # aborts the process (std::bad_function_call) on a Ctrl-C after the solve
    solver.parameters.catch_sigint_signal = False
    left = time_left()
    if left is not None:  # the call's time limit is a wall-clock cap too (it binds only when reached)
        solver.parameters.max_time_in_seconds = max(0.001, left)
    return solver
