"""The improvement phase, its moves and its order descent, on generated 10x20 problems."""

from __future__ import annotations

from itags_support import tables_of

from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.testing import check_solution
from cemrs_itags.options import ItagsOptions
from cemrs_itags.planner import ItagsPlanner
from cemrs_itags.scheduling.listsched import Precedence, fast_schedule, list_schedule
from cemrs_itags.scheduling.orders import descend_orders
from cemrs_itags.scheduling.scheduler import schedule
from cemrs_itags.scheduling.timing import Timer, forward_pass
from cemrs_itags.search.best_first import AllocationSearch
from cemrs_itags.search.moves import Moves

# The shortest plan known for sar_problem(10, 20, 4) (exact planner, 30 s): its list
# schedules start the three-firetruck D3 early and keep two members waiting, 6% longer.
BEST_10X20_SEED4 = {
    "D1": ["dumptruck1"], "D2": ["dumptruck2"], "D3": ["firetruck2", "firetruck5", "firetruck6"],
    "D4": ["firetruck5"], "D5": ["firetruck4"], "D6": ["firetruck4"], "D7": ["firetruck1"],
    "D8": ["firetruck6"], "D9": ["firetruck3"], "D10": ["firetruck2"], "D11": ["firetruck2"],
    "C1": ["ambulance1"], "C2": ["firetruck1", "firetruck3"], "H1": ["ambulance2"], "H2": ["ambulance2"],
    "H3": ["ambulance2"], "H4": ["ambulance1"], "H5": ["ambulance1"], "B1": ["firetruck5"], "B2": ["firetruck6"],
}


def test_order_descent_finds_the_orders_the_list_rules_miss() -> None:
    d = sar_problem(10, 20, 4)
    t = tables_of(d)
    plan = [tuple(sorted(d.robot_index[r] for r in BEST_10X20_SEED4[task.name])) for task in d.tasks]
    durations = [t.task_time(m, c) for m, c in enumerate(plan)]
    exact = schedule(t, plan, t.precedence, ItagsOptions(), 0).schedule
    assert exact is not None
    for rule in ("earliest", "critical"):
        listed = list_schedule(t, plan, durations, Precedence.of(t.n_tasks, t.precedence), None, rule)
        assert listed is not None and listed.makespan > exact.makespan * 1.05
        found = descend_orders(t, plan, listed.routes, t.precedence, passes=1000)
        assert found is not None and found.passes <= 1000
        assert abs(found.schedule.makespan - exact.makespan) < 1e-6
        # what it returns is the forward pass of its own routes: a valid schedule
        again = forward_pass(t, plan, found.schedule.routes, t.precedence)
        assert again is not None and again.finish == found.schedule.finish


def test_the_order_timer_gives_the_forward_pass_values_to_the_last_bit() -> None:
    import random

    d = sar_problem(10, 20, 4)
    t = tables_of(d)
    plan = [tuple(sorted(d.robot_index[r] for r in BEST_10X20_SEED4[task.name])) for task in d.tasks]
    a, b = t.precedence[0]
    n = plan[a][0]
    plan[b] = tuple(sorted({*plan[b], n}))  # robot n does both ends of a precedence pair
    timer = Timer(t, plan, t.precedence)
    rng = random.Random(7)
    base = [[m for m in range(t.n_tasks) if k in plan[m]] for k in range(t.n_robots)]
    cycles = 0
    for _ in range(300):
        routes = [rng.sample(r, len(r)) for r in base]
        exact = forward_pass(t, plan, routes, t.precedence)
        got = timer.value(routes)
        if exact is None:  # n took b before a
            cycles += 1
            assert got is None
        else:
            assert got == (exact.makespan, sum(exact.finish))
    assert 0 < cycles < 300  # both kinds were checked


def test_order_descent_stops_at_its_budget_and_never_lengthens() -> None:
    d = sar_problem(10, 20, 4)
    t = tables_of(d)
    plan = [tuple(sorted(d.robot_index[r] for r in BEST_10X20_SEED4[task.name])) for task in d.tasks]
    durations = [t.task_time(m, c) for m, c in enumerate(plan)]
    listed = list_schedule(t, plan, durations, Precedence.of(t.n_tasks, t.precedence), None, "earliest")
    assert listed is not None
    short = descend_orders(t, plan, listed.routes, t.precedence, passes=5)
    assert short is not None and short.passes == 5
    assert short.schedule.makespan <= listed.makespan + 1e-9


def test_the_improvement_phase_reaches_the_shortest_known_plan_from_far_off() -> None:
    d = sar_problem(10, 20, 4)
    t = tables_of(d)
    best = [tuple(sorted(d.robot_index[r] for r in BEST_10X20_SEED4[task.name])) for task in d.tasks]
    shortest = schedule(t, best, t.precedence, ItagsOptions(), 0).schedule
    searched = ItagsPlanner(ItagsOptions(improve_seconds=0)).plan(d)
    improved = ItagsPlanner(ItagsOptions()).plan(d)
    assert shortest is not None and searched.makespan is not None and improved.makespan is not None
    assert searched.makespan > shortest.makespan * 1.2  # the search alone ends far from it
    assert improved.makespan <= shortest.makespan * 1.01
    assert improved.stats["searched_makespan"] == searched.makespan
    assert check_solution(d, improved) == []


def test_moves_offer_three_firetrucks_for_a_dumptruck_load_and_keep_every_task_covered() -> None:
    d = sar_problem(10, 20, 5)
    t = tables_of(d)
    search = AllocationSearch(t, ItagsOptions())
    moves = Moves(t, search.filler)
    heavy = d.task_index["D1"]  # 4200 capacity and a forklift: a dumptruck, or three firetrucks
    kinds = {tuple(sorted(d.robots[n].type for n in c)) for c in moves.options[heavy]}
    assert ("dumptruck",) in kinds and ("firetruck", "firetruck", "firetruck") in kinds
    plan = search.filler.default
    listed = fast_schedule(t, plan, [t.task_time(m, c) for m, c in enumerate(plan)], search.prec)
    assert listed is not None
    chain, robots = moves.critical(plan, listed)
    assert chain and robots
    traded = list(moves.exchanges(plan, chain, robots))
    assert traded
    for other in [*traded, *moves.neighbours(plan, listed)]:
        assert other != plan
        assert all(moves.fits(m, c) or not c for m, c in enumerate(other)), other
