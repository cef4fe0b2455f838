"""ITAGS benchmark: time, work and makespan gap to the proven optimum, as a table.

Rows: the six built-in scenarios and generated search-and-rescue problems of 4x7, 6x12
and 10x20 (robots x tasks) with buildings in the way. Every plan is cold: the motion
cache is emptied first, so ``plan s`` includes building the roadmap and every path.
``optimum`` is the makespan of the best allocation and schedule found by one CP-SAT
model over all allocations (``cemrs_itags.scheduling.reference``) on the same paths, marked ``*``
when proven optimal; ``gap`` is ITAGS's makespan over it. Targets (2-core machine):
4x7 planned in <= 0.3 s, 10x20 in <= 10 s, makespan within 5% of the optimum on 4x7.
Last, 30 more generated 4x7 problems (seeds 100-129), summarised only. Each problem is
planned twice: plain ITAGS as the paper had it (``goal_nodes=0 improve_seconds=0``) and
with the defaults (search past the first goal, then the improvement phase).
Row ``sar-1-walled``: sar-1 with task B1 walled in by a closed ring of thin walls and a
drone added (only the drone can do B1; the ground robots' queries to B1 must be decided
unreachable at once, not by OMPL time-outs).

    python benchmarks/bench_itags.py
"""

from __future__ import annotations

import statistics
import time
from dataclasses import dataclass

from cemrs_core.plugin import Domain
from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.scenarios.loader import load_scenario
from cemrs_itags.motion.planner import MotionPlanner, clear_cache
from cemrs_itags.options import ItagsOptions
from cemrs_itags.planner import ItagsPlanner
from cemrs_itags.scheduling.reference import optimum
from cemrs_itags.tables import build_tables

REFERENCE_SECONDS = {"4x7": 20.0, "5x7w": 20.0, "6x12": 40.0}  # CP-SAT deterministic seconds; none for 10x20


REFINE = ItagsOptions()  # the defaults: goal_nodes=50 more nodes after the first goal, then the improvement phase


@dataclass
class Row:
    name: str
    size: str
    seconds: float
    expanded: int
    queries: int
    makespan: float
    refined_seconds: float
    refined: float  # makespan with REFINE
    optimum: float | None = None
    proven: bool = False

    @property
    def gap(self) -> float | None:
        return None if self.optimum is None else self.makespan / self.optimum - 1

    @property
    def refined_gap(self) -> float | None:
        return None if self.optimum is None else self.refined / self.optimum - 1


def walled_sar1() -> Domain:
    """sar-1 with B1 inside a closed ring of 10 m walls, plus an aerial drone with an arm."""
    data = load_scenario("sar-1").model_dump()
    x, y, r, t = 766.0, 1127.0, 40.0, 10.0
    ring = [{"rect": (x - r, y - r, 2 * r, t)}, {"rect": (x - r, y + r - t, 2 * r, t)},
            {"rect": (x - r, y - r, t, 2 * r)}, {"rect": (x + r - t, y - r, t, 2 * r)}]
    data["map"]["obstacles"] = [*data["map"]["obstacles"], *ring]
    data["robot_types"]["drone"] = {"speed": 10.0, "traits": {"arm": 1.0}, "aerial": True}
    data["robots"].append({"name": "drone1", "type": "drone", "start": (2700.0, 1900.0)})
    return Domain.model_validate(data)


def run(name: str, d: Domain, size: str) -> Row:
    clear_cache()
    options = ItagsOptions(goal_nodes=0, improve_seconds=0)  # the paper's ITAGS: the first goal popped, as it is
    s = ItagsPlanner(options, seed=0).plan(d)
    assert s.feasible and s.makespan is not None, f"{name}: {s.causes}"
    clear_cache()
    r = ItagsPlanner(REFINE, seed=0).plan(d)
    assert r.feasible and r.makespan is not None, f"{name}: {r.causes}"
    row = Row(name, size, s.stats["plan_seconds"], s.stats["nodes_expanded"],
              s.stats["motion_queries"], s.makespan, r.stats["plan_seconds"], r.makespan)
    budget = REFERENCE_SECONDS.get(size)
    if budget is not None:
        ref = optimum(build_tables(d, MotionPlanner(d.map, 0, options)), options, budget)
        if ref.schedule is not None:
            row.optimum, row.proven = ref.schedule.makespan, ref.optimal
    return row


def main() -> None:
    cases: list[tuple[str, Domain, str]] = [
        (f"sar-{i}", load_scenario(f"sar-{i}"), "4x7") for i in range(1, 7)]
    cases.append(("sar-1-walled", walled_sar1(), "5x7w"))
    for robots, tasks, seeds in ((4, 7, range(8)), (6, 12, range(4)), (10, 20, range(3))):
        cases += [(f"gen-{robots}x{tasks}-s{s}", sar_problem(robots, tasks, s), f"{robots}x{tasks}")
                  for s in seeds]
    print(f"{'':<31}{'plain ITAGS (paper)':^35}{'defaults':^27}")
    print(f"{'problem':<18}{'size':>6}{'paths':>7}{'plan s':>9}{'nodes':>7}"
          f"{'makespan':>11}{'gap':>8}{'plan s':>9}{'makespan':>11}{'gap':>8}{'optimum':>11}")
    rows = []
    clock = time.perf_counter()
    for name, d, size in cases:
        r = run(name, d, size)
        rows.append(r)
        opt = "-" if r.optimum is None else f"{r.optimum:.1f}{'*' if r.proven else ' '}"
        gap = "-" if r.gap is None else f"{100 * r.gap:.1f}%"
        rgap = "-" if r.refined_gap is None else f"{100 * r.refined_gap:.1f}%"
        print(f"{r.name:<18}{r.size:>6}{r.queries:>7}{r.seconds:>9.3f}{r.expanded:>7}"
              f"{r.makespan:>11.1f}{gap:>8}{r.refined_seconds:>9.3f}{r.refined:>11.1f}{rgap:>8}"
              f"{opt:>11}", flush=True)
    print()
    for size in ("4x7", "5x7w", "6x12", "10x20"):
        mine = [r for r in rows if r.size == size]
        for label, secs, gaps in (
            ("plain", [r.seconds for r in mine], [r.gap for r in mine if r.gap is not None]),
            ("default", [r.refined_seconds for r in mine],
             [r.refined_gap for r in mine if r.refined_gap is not None]),
        ):
            line = f"{size:>6} {label:>6}: plan s max {max(secs):.3f} mean {statistics.mean(secs):.3f}"
            if gaps:
                within = sum(g <= 0.05 + 1e-12 for g in gaps)
                line += (f"; gap mean {100 * statistics.mean(gaps):.1f}% max {100 * max(gaps):.1f}%,"
                         f" {within}/{len(gaps)} within 5%")
            print(line)
    more = [run(f"gen-4x7-s{seed}", sar_problem(4, 7, seed), "4x7") for seed in range(100, 130)]
    for label, gaps in (("plain", [r.gap for r in more]), ("default", [r.refined_gap for r in more])):
        known = [g for g in gaps if g is not None]
        print(f"4x7 seeds 100-129 {label:>6}: gap mean {100 * statistics.mean(known):.1f}% "
              f"max {100 * max(known):.1f}%, {sum(g <= 0.05 + 1e-12 for g in known)}/{len(known)} "
              f"within 5%; plan s max {max(r.seconds for r in more):.3f}")
    print(f"bench took {time.perf_counter() - clock:.0f} s (optimum marked * when proven)")


if __name__ == "__main__":
    main()
