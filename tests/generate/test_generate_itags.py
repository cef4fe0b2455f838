"""ITAGS, the default planner, plans a problem of every family, and its plan passes the check.

4x7 for every family and 10x20 for all but the grid (about 25 s of motion planning on this
machine: benchmarks/bench_families.py plans it, with the table of makespans and seconds).
"""

from __future__ import annotations

import pytest

from cemrs_core.app import FAMILIES, Plugins
from cemrs_core.plugin import check_solution

CASES = [(name, 4, 7) for name in FAMILIES] + [(name, 10, 20) for name in FAMILIES if name != "grid"]


@pytest.fixture(scope="module")
def itags():
    return Plugins.load().planner("itags", seed=0)


@pytest.mark.parametrize(("name", "n_robots", "n_tasks"), CASES, ids=[f"{n}-{r}x{t}" for n, r, t in CASES])
def test_itags_plans_every_family(itags, tmp_path, name, n_robots, n_tasks) -> None:
    domain = FAMILIES[name].make(n_robots, n_tasks, 0, tmp_path)
    solution = itags.plan(domain)
    assert solution.feasible, solution.causes
    assert check_solution(domain, solution) == []
    assert set(solution.tasks) == {t.name for t in domain.tasks}
