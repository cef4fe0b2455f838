"""Writes the reference set of ``cemrs bench``, and its proven optima.

    python benchmarks/make_reference.py            # the problems, by cemrs generate
    python benchmarks/make_reference.py --optima   # optima.json: exact with a long time limit on each

The problems are every family of ``cemrs generate`` at the sizes and seeds of ``SIZES`` (but
for ``SEEDS``),
written into ``benchmarks/reference/`` (the grid family's maps in ``maps/``); the families
are seeded, so writing them again gives the same bytes. ``--optima`` runs ``cemrs bench``
with ``exact`` alone, ``time_limit`` ``--time-limit`` seconds (default 120) and a
``deterministic_time`` that does not stop it first, on one worker (so that the wall clock
it is given is its own), into ``build/reference-optima/`` (an interrupted run resumes), and
writes ``optima.json``: for each problem exact's lower bound (``bound``, seconds, floored to
0.01 s) and its plan, as ``optimum`` when exact proved it (``optimal``: its model's optimum,
times rounded down to 0.01 s) or the bound does (within 0.01 % or 0.05 s), else as ``plan``,
and the run (``by``). ``cemrs bench --bounds
benchmarks/reference/optima.json`` reads the bounds.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REFERENCE = HERE / "reference"
OPTIMA = REFERENCE / "optima.json"
CEMRS = [sys.executable, "-m", "cemrs_core.cli"]
# (robots, tasks, seeds 0 .. n-1): small, the paper's size, and large
SIZES = ((4, 7, 3), (10, 20, 3), (20, 40, 2))
# The grid family's motion planning on its floor plans takes ITAGS 15-25 s a problem at 4x7
# and 10x20 and about 4 minutes at 20x40 (its 60 s time limit passed): fewer seeds, no 20x40,
# so that make bench stays within about ten minutes on two cores.
SEEDS = {("grid", 4, 7): 2, ("grid", 10, 20): 1, ("grid", 20, 40): 0}


def families() -> list[str]:
    from cemrs_core.scenarios.families import FAMILIES

    return list(FAMILIES)


def generate() -> None:
    REFERENCE.mkdir(exist_ok=True)
    for family in families():
        for robots, tasks, n in SIZES:
            seeds = SEEDS.get((family, robots, tasks), n)
            if not seeds:
                continue
            subprocess.run([*CEMRS, "generate", family, "-n", str(seeds), "--robots", str(robots),
                            "--tasks", str(tasks), "--seed", "0", "-o", str(REFERENCE), "--force"], check=True)


def optima(time_limit: float, workers: int) -> None:
    out = HERE.parent / "build" / "reference-optima"
    planner = f"exact:deterministic_time=3600,time_limit={time_limit:g}"  # as the bench writes its ref
    subprocess.run([*CEMRS, "bench", "--planner", planner, str(REFERENCE), "-o", str(out),
                    "--workers", str(workers)], check=True)
    from cemrs_bench.rows import read_rows
    from cemrs_bench.summary import proves

    found: dict[str, dict[str, object]] = {}
    rows = [r for r in read_rows(out / "runs.csv") if r.ref == planner and r.solved]
    for r in sorted(rows, key=lambda r: r.problem):
        if r.lower_bound is None or r.lower_bound <= 0 or r.makespan is None:
            continue
        # the CSV's 4 decimals may round a bound up: floored to 0.01 s below it, it stays one
        bound = math.floor((r.lower_bound - 1e-4) * 100) / 100
        proven = bool(r.optimal) or proves(bound, r.makespan)  # exact proved its model's optimum, or the bound does
        found[r.problem] = {("optimum" if proven else "plan"): r.makespan, "bound": bound, "by": planner}
    OPTIMA.write_text(json.dumps(found, indent=1, sort_keys=True) + "\n")
    proven_n = sum("optimum" in v for v in found.values())
    print(f"wrote {OPTIMA}: {proven_n} optima and {len(found) - proven_n} bounds, of {len(rows)} problems")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--optima", action="store_true", help="run exact on the set and write optima.json")
    parser.add_argument("--time-limit", type=float, default=120.0, help="exact's time_limit per problem, seconds")
    parser.add_argument("--workers", type=int, default=1, help="Dask workers for --optima")
    args = parser.parse_args()
    if args.optima:
        optima(args.time_limit, args.workers)
    else:
        generate()


if __name__ == "__main__":
    main()
