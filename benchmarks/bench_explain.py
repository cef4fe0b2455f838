"""Benchmark: answering one foil once S is computed (target: median <= 50 ms on 4x7).

For each 4-robot, 7-task problem the system solution S is planned first (not timed);
then every foil below is answered through the CE-MRS explainer exactly as the CLI does
(foil construction, scheduling and motion planning of S', comparison, filtering,
rendering) and ``stats.explain_seconds`` is recorded. The first answer to a foil and the
median over repeats are both printed.

    .venv/bin/python benchmarks/bench_explain.py [--repeats N] [--seeds N]
"""

from __future__ import annotations

import argparse
import statistics
import sys
from collections.abc import Iterator

from cemrs_core.app import CheckedPlanner, pipeline
from cemrs_core.app.manager import Plugins
from cemrs_core.model.domain import Domain
from cemrs_core.model.questions import Instead, Order, Question, Why, WhyNot
from cemrs_core.model.solution import Solution
from cemrs_core.plugin.protocols import ExplainContext
from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.scenarios.loader import builtin_names, load_scenario

TARGET_MS = 50.0


def problems(seeds: int) -> Iterator[tuple[str, Domain]]:
    for name in builtin_names():
        yield name, load_scenario(name)
    for seed in range(seeds):
        yield f"sar_problem(4, 7, {seed})", sar_problem(4, 7, seed)


def foils(domain: Domain, system: Solution) -> list[tuple[str, list[Question]]]:
    """One foil of each kind, and one with several questions, chosen from S.

    Where S allows it the questions keep S' feasible (a robot replaced by one of its own
    type, a robot taken from a coalition of several), since a feasible S' is the costly
    case: it is scheduled and compared in full.
    """
    alloc = system.alloc(domain)
    robots = [r.name for r in domain.robots]
    kind_of = {r.name: r.type for r in domain.robots}
    out: list[tuple[str, list[Question]]] = []
    for t in domain.tasks:
        outside = [r for r in robots if r not in alloc.coalition(t.name)]
        if outside:
            out.append(("why_not", [WhyNot(robot=outside[0], task=t.name)]))
            break
    swaps = [(t.name, r1, r2) for t in domain.tasks for r1 in alloc.coalition(t.name) for r2 in robots
             if r2 not in alloc.coalition(t.name) and kind_of[r2] == kind_of[r1]]
    if swaps:
        t, r1, r2 = swaps[0]
        out.append(("instead", [Instead(task=t, replaced=r1, by=r2)]))
    shared = [t.name for t in domain.tasks if len(alloc.coalition(t.name)) > 1]
    task = shared[0] if shared else domain.tasks[0].name
    if alloc.coalition(task):
        out.append(("why", [Why(robot=alloc.coalition(task)[-1], task=task)]))
    starts = sorted(system.tasks, key=lambda n: (system.tasks[n].start, n))
    for a in starts:  # ask for a task that starts late to come before one that starts early
        b = next((b for b in reversed(starts) if b != a and not domain.network.has_edge(a, b)), None)
        if b is not None:
            out.append(("order", [Order(first=b, second=a)]))
            break
    if len(out) >= 2:
        out.append(("several", [*out[0][1], *out[-1][1]]))
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--seeds", type=int, default=4)
    args = parser.parse_args()
    plugins = Plugins.load()
    planner = plugins.planner("itags")
    explainer = plugins.explainer("cemrs")
    context = ExplainContext(planner=planner, planner_name="itags", comparator=plugins.comparator("cemrs"),
                             filter=plugins.filter("threshold"), renderer=plugins.renderer("en"), threshold=0.1)
    print(f"{'problem':<24} {'foil':<8} {'feasible':<8} {'first ms':>9} {'median ms':>10} {'max ms':>8}")
    firsts: list[float] = []
    medians: list[float] = []
    feasible_medians: list[float] = []
    for name, domain in problems(args.seeds):
        if len(domain.robots) != 4 or len(domain.tasks) != 7:
            continue
        system = CheckedPlanner(planner, "itags").plan(domain)
        if not system.feasible:
            print(f"{name:<24} (no feasible S: skipped)")
            continue
        for kind, questions in foils(domain, system):
            times = []
            feasible = False
            for _ in range(args.repeats):
                e = pipeline.explain(domain, system, questions, explainer, "cemrs", context)
                times.append(e.stats["explain_seconds"] * 1000)
                feasible = e.feasible
            firsts.append(times[0])
            medians.append(statistics.median(times))
            if feasible:
                feasible_medians.append(statistics.median(times))
            print(f"{name:<24} {kind:<8} {str(feasible):<8} {times[0]:9.1f} {statistics.median(times):10.1f} "
                  f"{max(times):8.1f}")
    if not medians:
        print("no 4x7 problem with a feasible S")
        return 1
    overall = statistics.median(medians)
    first = statistics.median(firsts)
    verdict = "meets" if overall <= TARGET_MS else "MISSES"
    print(f"\nexplain_seconds over {len(medians)} foils: median {overall:.1f} ms (first answers: median "
          f"{first:.1f} ms, max {max(firsts):.1f} ms); {verdict} the {TARGET_MS:.0f} ms target")
    if feasible_medians:
        print(f"feasible S' only ({len(feasible_medians)} foils): median {statistics.median(feasible_medians):.1f} ms, "
              f"max {max(feasible_medians):.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
