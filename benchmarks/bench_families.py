"""ITAGS on every problem family (``cemrs generate``) at 4x7 and 10x20, seed 0.

For each family and size: the seconds to generate the problem, its precedence pairs, and
ITAGS's makespan and plan seconds (default options, seed 0), its plan checked; then the
seconds to generate each family at 20x40. Exits 1 if a plan is infeasible or fails the
check: every family must be plannable at both sizes.

    .venv/bin/python benchmarks/bench_families.py
"""

from __future__ import annotations

import sys
import tempfile
import time

from cemrs_core.app import FAMILIES, Plugins
from cemrs_core.plugin import check_solution


def main() -> int:
    itags = Plugins.load().planner("itags", seed=0)
    failed = 0
    print(f"{'family':<10} {'size':>6} {'gen ms':>6} {'prec':>5} {'makespan s':>11} {'plan s':>7}  check")
    with tempfile.TemporaryDirectory() as folder:
        for size in ((4, 7), (10, 20)):
            for family in FAMILIES.values():
                start = time.perf_counter()
                domain = family.make(*size, 0, folder)
                made = time.perf_counter() - start
                start = time.perf_counter()
                solution = itags.plan(domain)
                took = time.perf_counter() - start
                problems = check_solution(domain, solution)
                ok = solution.feasible and not problems
                failed += not ok
                verdict = "ok" if ok else (problems[0] if problems else "infeasible")
                print(f"{family.name:<10} {size[0]:>3}x{size[1]:<2} {made * 1000:6.1f} {len(domain.precedence):5d} "
                      f"{solution.makespan if solution.feasible else float('nan'):11.1f} {took:7.2f}  {verdict}",
                      flush=True)
        print(f"\n{'family':<10} {'gen ms at 20x40':>15}")
        for family in FAMILIES.values():
            start = time.perf_counter()
            family.make(20, 40, 0, folder)
            print(f"{family.name:<10} {(time.perf_counter() - start) * 1000:15.1f}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
