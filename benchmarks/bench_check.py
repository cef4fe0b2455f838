"""The cost of checking every planner output against the timing semantics (``--no-check``).

For the built-in scenarios and generated problems of 4x7, 6x12, 10x20 and 20x40 (robots x
tasks), S is planned once through a checked pipeline; the table shows the planning time,
the time ``check_solution`` took on S, and the median time to answer the foils of
``bench_explain`` with the check on and off (S' is checked too when it is on).

    .venv/bin/python benchmarks/bench_check.py
"""

from __future__ import annotations

import statistics
import sys
import time
from collections.abc import Iterator

from bench_explain import foils

from cemrs_core.app.manager import Plugins
from cemrs_core.model.check import check_solution
from cemrs_core.model.domain import Domain
from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.scenarios.loader import builtin_names, load_scenario


def problems() -> Iterator[tuple[str, Domain]]:
    for name in builtin_names():
        yield name, load_scenario(name)
    for robots, tasks in ((4, 7), (6, 12), (10, 20), (20, 40)):
        yield f"{robots}x{tasks}", sar_problem(robots, tasks, 1)


def median_ms(fn: object, repeats: int = 3) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()  # type: ignore[operator]
        times.append((time.perf_counter() - start) * 1000)
    return statistics.median(times)


def main() -> int:
    plugins = Plugins.load()
    checked = plugins.pipeline("itags", "cemrs", check=True)
    unchecked = plugins.pipeline("itags", "cemrs", check=False)
    print(f"{'problem':<8} {'plan s':>7} {'check S ms':>11} {'share':>6} {'foils':>5} "
          f"{'explain ms':>11} {'unchecked':>10} {'overhead':>9}")
    shares: list[float] = []
    for name, domain in problems():
        system = checked.plan(domain)
        check_ms = median_ms(lambda d=domain, s=system: check_solution(d, s))
        plan_s = system.stats["plan_seconds"]
        share = check_ms / 1000 / plan_s * 100
        shares.append(share)
        asked = foils(domain, system) if system.feasible else []
        on = [median_ms(lambda q=q, d=domain, s=system: checked.explain(d, s, q)) for _, q in asked]
        off = [median_ms(lambda q=q, d=domain, s=system: unchecked.explain(d, s, q)) for _, q in asked]
        a, b = (statistics.median(on), statistics.median(off)) if asked else (0.0, 0.0)
        print(f"{name:<8} {plan_s:7.2f} {check_ms:11.2f} {share:5.1f}% {len(asked):5d} "
              f"{a:11.1f} {b:10.1f} {a - b:8.1f}ms")
    print(f"\nchecking S costs at most {max(shares):.1f}% of planning it (median {statistics.median(shares):.1f}%)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
