"""The peers' ITAGS problems, planned and explained through the `cemrs` executable.

For each problem: `cemrs --format json plan FILE`, then one foil explained with
`cemrs --format json explain FILE --foil ...`. The foil is derived from the plan: the first
task (in file order) and the first robot not in its coalition ("r -> t": why is r not
assigned to t). The table reports plan_seconds and explain_seconds from the JSON stats (both
held to the target), and the wall time of each process (start-up and reading the map too).
A problem that fails is a FAILED row, and the script exits with status 1 after the table.
Targets (the planner issue): 4x7 <= 0.3 s, 10x20 <= 10 s.

Usage: python benchmarks/bench_import.py [--peers DIR] [--cemrs PATH]
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
PEERS = ROOT.parent / "shared" / "peers"
PROBLEMS = [
    ("itags-survivor-6r20t.json", "survivor, IROS grid map", 10.0),
    ("qitags-polypixel-10r20t.json", "polypixel, free space", 10.0),
    ("itags-survivor-6r5t.json", "survivor, IROS grid map", 10.0),
    ("qitags-polypixel-5r10t.json", "polypixel, free space", 10.0),
]


def _cemrs() -> str:
    local = ROOT / ".venv" / "bin" / "cemrs"
    if local.exists():
        return str(local)
    found = shutil.which("cemrs")
    if found is None:
        sys.exit("bench_import: no cemrs executable (make the venv first: make test)")
    return found


class Failed(Exception):
    pass


def _run(cmd: list[str]) -> tuple[dict[str, Any], float]:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        last = proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else f"exit status {proc.returncode}"
        raise Failed(f"`{' '.join(cmd[1:4])} ...` failed: {last}")
    return json.loads(proc.stdout), wall


def _foil(solution: dict[str, Any], robots: list[str]) -> str:
    allocation: dict[str, list[str]] = solution["allocation"]
    for task, coalition in allocation.items():
        for robot in robots:
            if robot not in coalition:
                return f"{robot} -> {task}"
    raise Failed("every robot is in every coalition; no why-not foil to ask")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--peers", type=Path, default=PEERS)
    parser.add_argument("--cemrs", default=None)
    args = parser.parse_args()
    if not (args.peers / PROBLEMS[0][0]).is_file():
        print(f"bench_import: skipped: the peers' problem files are not in {args.peers}")
        return
    cemrs = args.cemrs or _cemrs()
    header = (f"{'problem':<30} {'robots x tasks':>14} {'plan_s':>8} {'wall_s':>7} {'target':>9}  "
              f"{'explain_s':>9} {'wall_s':>7}  {'feasible':>8} {'makespan':>9}  foil")
    print(header)
    print("-" * len(header))
    failures = 0
    for name, _what, target in PROBLEMS:
        try:
            _row(cemrs, args.peers / name, name, target)
        except Failed as exc:
            failures += 1
            print(f"{name:<30} {'':>14} FAILED {exc}")
    if failures:
        sys.exit(f"bench_import: {failures} problem(s) failed")


def _row(cemrs: str, file: Path, name: str, target: float) -> None:
    path = str(file)
    plan, plan_wall = _run([cemrs, "--format", "json", "plan", path])
    solution = plan["solution"]
    robots = list(solution["robots"])
    size = f"{len(robots)} x {len(solution['tasks'])}"
    foil = _foil(solution, robots)
    explained, explain_wall = _run([cemrs, "--format", "json", "explain", path, "--foil", foil])
    plan_s = plan["stats"]["plan_seconds"]
    explain_s = explained["stats"]["explain_seconds"]
    ok = f"<={target:g} " + ("ok" if max(plan_s, explain_s) <= target else "SLOW")
    print(f"{name:<30} {size:>14} {plan_s:>8.2f} {plan_wall:>7.2f} {ok:>9}  {explain_s:>9.2f} "
          f"{explain_wall:>7.2f}  {str(explained['feasible']):>8} {solution['makespan']:>9.1f}  {foil}")


if __name__ == "__main__":
    main()
