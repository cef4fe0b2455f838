"""Planners side by side: makespan over the best known plan, and plan seconds.

Every planner is asked through the plugin manager, as the CLI asks it, on generated
search-and-rescue problems (``cemrs_core.scenarios.generate.sar_problem``) of 4x7, 6x12, 10x20 and
20x40 robots x tasks, each plan cold (every path cache emptied first, so the seconds
include the paths):

- ``itags paper``: ``goal_nodes=0 improve_seconds=0``, the first goal, as the paper's ITAGS;
- ``itags``: the default options (search past the first goal, then the improvement phase);
- ``itags improved``: ``improve_seconds=5``, for an operator who can wait a little;
- ``exact 2 s`` and ``exact 30 s``: the CP-SAT planner with ``time_limit`` 2 and 30 (wall
  clock, the itags hint included; ``deterministic_time`` high enough not to stop it first).

``gap`` is makespan / best known - 1, the best known being the shortest plan of any row
of this run or of ``best_known.json`` beside this file (``--update`` writes the shorter
ones back). A table per size gives the median and the worst gap and seconds of each
planner, then one line per size shows how itags' plan time and makespan grow. Targets
(2-core machine): 10x20 in <= 2 s with a median gap <= 1 % and a worst <= 3 %, 4x7 in
<= 0.1 s, 20x40 in <= 10 s.

    python benchmarks/bench_planners.py            # every size (about 8 minutes)
    python benchmarks/bench_planners.py --quick    # two seeds per size, no 30 s runs
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from dataclasses import dataclass
from pathlib import Path

from cemrs_core.app.manager import Plugins
from cemrs_core.base.errors import CemrsError
from cemrs_core.kit import paths as core_paths
from cemrs_core.scenarios.generate import sar_problem

BEST = Path(__file__).with_name("best_known.json")
SIZES = {"4x7": (4, 7, range(8)), "6x12": (6, 12, range(5)), "10x20": (10, 20, range(5)),
         "20x40": (20, 40, range(3))}
CONFIGS = [  # label, planner, options ("0" options a planner does not have are left out)
    ("itags paper", "itags", {"goal_nodes": "0", "improve_seconds": "0"}),
    ("itags", "itags", {}),
    ("itags improved", "itags", {"improve_seconds": "5"}),
    ("exact 2 s", "exact", {"time_limit": "2", "deterministic_time": "1000"}),
    ("exact 30 s", "exact", {"time_limit": "30", "deterministic_time": "1000"}),
]


@dataclass
class Run:
    label: str
    size: str
    problem: str
    makespan: float | None
    seconds: float


def cold() -> None:
    """Forget every path of the process, the core's and the itags plugin's."""
    core_paths._CACHE.clear()
    try:
        from cemrs_itags.motion.planner import clear_cache
    except ImportError:
        return
    clear_cache()


def options_for(plugins: Plugins, planner: str, options: dict[str, str]) -> dict[str, str] | None:
    """The options this installed planner knows (an unknown "0" option is the planner's
    default anyway); None when it lacks one that matters."""
    known = plugins.planner_spec(planner).options_model().model_fields
    if any(k not in known and v != "0" for k, v in options.items()):
        return None
    return {k: v for k, v in options.items() if k in known}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="two seeds per size, no 30 s runs")
    parser.add_argument("--sizes", default=",".join(SIZES), help="comma-separated, e.g. 4x7,10x20")
    parser.add_argument("--planners", default="itags,exact", help="which planners to run")
    parser.add_argument("--update", action="store_true", help=f"write shorter plans into {BEST.name}")
    args = parser.parse_args()
    plugins = Plugins.load()
    best: dict[str, float] = json.loads(BEST.read_text()) if BEST.exists() else {}
    runs: list[Run] = []
    configs = [c for c in CONFIGS if c[1] in args.planners.split(",") and not (args.quick and "30" in c[0])]
    clock = time.perf_counter()
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores at the start", flush=True)
    for size in args.sizes.split(","):
        robots, tasks, seeds = SIZES[size]
        for seed in list(seeds)[:2] if args.quick else seeds:
            domain = sar_problem(robots, tasks, seed)
            for label, name, options in configs:
                opts = options_for(plugins, name, options) if name in plugins.names("planner") else None
                if opts is None:
                    continue
                cold()
                began = time.perf_counter()
                try:
                    s = plugins.planner(name, opts, seed=0).plan(domain)
                except CemrsError as exc:
                    print(f"{label} on {domain.name}: {exc}", flush=True)
                    continue
                runs.append(Run(label, size, domain.name, s.makespan, time.perf_counter() - began))
                print(f"  {domain.name:<20} {label:<15} {s.makespan or float('nan'):>10.1f} "
                      f"{runs[-1].seconds:>7.2f} s", flush=True)
    for r in runs:
        if r.makespan is not None:
            best[r.problem] = min(best.get(r.problem, r.makespan), r.makespan)
    if args.update:
        BEST.write_text(json.dumps(dict(sorted(best.items())), indent=1) + "\n")
    report(runs, best, [c[0] for c in configs])
    print(f"bench took {time.perf_counter() - clock:.0f} s; load average {os.getloadavg()[0]:.1f} at the end")


def report(runs: list[Run], best: dict[str, float], labels: list[str]) -> None:
    sizes = list(dict.fromkeys(r.size for r in runs))
    print()
    print(f"{'size':<7}{'planner':<16}{'gap median':>11}{'gap worst':>10}{'s median':>10}{'s worst':>9}{'plans':>7}")
    for size in sizes:
        for label in labels:
            mine = [r for r in runs if r.size == size and r.label == label]
            if not mine:
                continue
            gaps = [r.makespan / best[r.problem] - 1 if r.makespan is not None else float("inf") for r in mine]
            secs = [r.seconds for r in mine]
            print(f"{size:<7}{label:<16}{100 * statistics.median(gaps):>10.2f}%{100 * max(gaps):>9.2f}%"
                  f"{statistics.median(secs):>10.2f}{max(secs):>9.2f}{len(mine):>7}")
    print()
    print("how itags (default options) grows:")
    for size in sizes:
        mine = [r for r in runs if r.size == size and r.label == "itags" and r.makespan is not None]
        if mine:
            print(f"  {size:<6} plan s median {statistics.median(r.seconds for r in mine):6.2f}, "
                  f"makespan median {statistics.median(r.makespan for r in mine if r.makespan):9.1f} s")


if __name__ == "__main__":
    main()
