"""Benchmark: CMAoE answer time (the baseline explainer) on 4x7 problems, and beyond.

For every problem the system solution S is planned first (not timed). Then every
single-question foil of each kind is answered through the ``cmaoe`` explainer exactly as
the CLI does (P, the search for S' with the planner's scheduler, the table, rendering):
every ``why`` (each assigned robot), every ``why_not`` (each unassigned robot), every
``instead`` (each assigned robot replaced by each unassigned one) and up to 10 ``order``
questions (pairs S runs in sequence, asked the other way round). Printed per kind: how
many foils, how they ended (S' = completion of A', repaired, or no solution), how many
were proven exact, candidates scheduled (median / max) and the answer time in ms
(median / 95th percentile / max of ``stats.explain_seconds``, median over repeats).
Larger generated problems follow with ``--sizes`` to show how the search scales.

    .venv/bin/python benchmarks/bench_cmaoe.py [--seeds N] [--repeats N] [--sizes 6x10,8x14]
"""

from __future__ import annotations

import argparse
import statistics
import sys
from collections import Counter
from collections.abc import Iterator

from cemrs_core.app import CheckedPlanner, pipeline
from cemrs_core.app.manager import Plugins
from cemrs_core.model.domain import Domain
from cemrs_core.model.questions import Instead, Order, Question, Why, WhyNot
from cemrs_core.model.solution import Solution
from cemrs_core.plugin.protocols import ExplainContext
from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.scenarios.loader import builtin_names, load_scenario

KINDS = ("why", "why_not", "instead", "order")


def problems(n_robots: int, n_tasks: int, seeds: int, builtins: bool) -> Iterator[tuple[str, Domain]]:
    if builtins:
        for name in builtin_names():
            yield name, load_scenario(name)
    for seed in range(seeds):
        yield f"sar_problem({n_robots}, {n_tasks}, {seed})", sar_problem(n_robots, n_tasks, seed)


def foils(domain: Domain, system: Solution) -> Iterator[tuple[str, list[Question]]]:
    robots = [r.name for r in domain.robots]
    for t in domain.tasks:
        team = system.allocation[t.name]
        for r in robots:
            if r in team:
                yield "why", [Why(robot=r, task=t.name)]
            else:
                yield "why_not", [WhyNot(robot=r, task=t.name)]
        for r1 in team:
            for r2 in robots:
                if r2 not in team:
                    yield "instead", [Instead(task=t.name, replaced=r1, by=r2)]
    starts = sorted(system.tasks, key=lambda n: (system.tasks[n].start, n))
    pairs = [(a, b) for i, a in enumerate(starts) for b in starts[i + 1:]
             if system.tasks[a].finish <= system.tasks[b].start]
    for a, b in pairs[:10]:
        yield "order", [Order(first=b, second=a)]


def pct(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def run(label: str, cases: Iterator[tuple[str, Domain]], repeats: int, plugins: Plugins) -> int:
    planner = plugins.planner("itags")
    explainer = plugins.explainer("cmaoe")
    context = ExplainContext(planner=planner, planner_name="itags", comparator=plugins.comparator("cemrs"),
                             filter=plugins.filter("threshold"), renderer=plugins.renderer("en"), threshold=0.1)
    times: dict[str, list[float]] = {k: [] for k in KINDS}
    scheduled: dict[str, list[int]] = {k: [] for k in KINDS}
    ends: dict[str, Counter[str]] = {k: Counter() for k in KINDS}
    exact: Counter[str] = Counter()
    n_problems = 0
    for _, domain in cases:
        system = CheckedPlanner(planner, "itags").plan(domain)
        if not system.feasible:
            continue
        n_problems += 1
        for kind, questions in foils(domain, system):
            runs = []
            for _ in range(repeats):
                e = pipeline.explain(domain, system, questions, explainer, "cmaoe", context)
                runs.append(e.stats["explain_seconds"] * 1000)
            times[kind].append(statistics.median(runs))
            scheduled[kind].append(e.stats["candidates_scheduled"])
            if e.foil_solution is None:
                end = "none"
            elif e.details["distance"] == e.details["direct"]["distance"]:
                end = "direct"
            else:
                end = "repair"
            ends[kind][end] += 1
            exact[kind] += e.stats["search"] == "exact"
    print(f"\n{label}: {n_problems} problems with a feasible S")
    print(f"{'foil':<8} {'n':>5} {'direct':>7} {'repair':>7} {'none':>5} {'exact':>6} "
          f"{'sched med':>9} {'sched max':>9} {'ms med':>7} {'ms p95':>7} {'ms max':>7}")
    every: list[float] = []
    for kind in KINDS:
        if not times[kind]:
            continue
        every += times[kind]
        print(f"{kind:<8} {len(times[kind]):5d} {ends[kind]['direct']:7d} {ends[kind]['repair']:7d} "
              f"{ends[kind]['none']:5d} {exact[kind]:6d} {statistics.median(scheduled[kind]):9.0f} "
              f"{max(scheduled[kind]):9d} {statistics.median(times[kind]):7.1f} {pct(times[kind], 0.95):7.1f} "
              f"{max(times[kind]):7.1f}")
    if every:
        print(f"{'all':<8} {len(every):5d} {'':>7} {'':>7} {'':>5} {sum(exact.values()):6d} {'':>9} {'':>9} "
              f"{statistics.median(every):7.1f} {pct(every, 0.95):7.1f} {max(every):7.1f}")
    return n_problems


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=4, help="generated problems per size")
    parser.add_argument("--repeats", type=int, default=3, help="answers per foil (the median is kept)")
    parser.add_argument("--sizes", default="6x10,8x14", help="larger generated sizes, RxT,... ('' for none)")
    args = parser.parse_args()
    plugins = Plugins.load()
    if run("4 robots x 7 tasks (built-in sar-1..6 and generated)",
           problems(4, 7, args.seeds, builtins=True), args.repeats, plugins) == 0:
        print("no 4x7 problem with a feasible S")
        return 1
    for size in filter(None, args.sizes.split(",")):
        n_robots, n_tasks = (int(x) for x in size.split("x"))
        run(f"{n_robots} robots x {n_tasks} tasks (generated)",
            problems(n_robots, n_tasks, args.seeds, builtins=False), 1, plugins)
    return 0


if __name__ == "__main__":
    sys.exit(main())
