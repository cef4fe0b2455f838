"""APR, NSQ, TETAQ and the two makespan bounds, on small matrices and domains."""

from __future__ import annotations

import math

import numpy as np
import pytest
from itags_support import domain, tables_of

from cemrs_core.plugin import Allocation
from cemrs_itags.planner import ItagsPlanner
from cemrs_itags.search.heuristics import apr, lambda_best, lambda_worst, nsq, tetaq


def test_apr_is_the_remaining_shortfall_over_all_requirements() -> None:
    y = np.array([[4.0, 1.0], [2.0, 0.0]])  # sum 7
    assert apr(y, np.zeros_like(y)) == pytest.approx(1.0)
    assert apr(y, y) == 0.0
    # Excess on one entry never makes up for a shortfall on another.
    provided = np.array([[10.0, 0.0], [1.0, 5.0]])
    assert apr(y, provided) == pytest.approx((0 + 1 + 1 + 0) / 7)
    assert apr(np.zeros((2, 2)), np.zeros((2, 2))) == 0.0


def test_nsq_maps_the_makespan_between_the_bounds_and_tetaq_weights_both() -> None:
    assert nsq(100.0, 100.0, 300.0) == 0.0
    assert nsq(200.0, 100.0, 300.0) == pytest.approx(0.5)
    assert nsq(math.inf, 100.0, 300.0) == math.inf
    assert tetaq(0.4, 0.5, 0.5, 0.5) == pytest.approx(0.45)
    assert tetaq(0.4, 0.5, 1.0, 0.0) == pytest.approx(0.4)
    assert tetaq(0.0, math.inf, 0.5, 0.5) == math.inf


def test_lambda_best_is_the_longest_chain_of_static_durations() -> None:
    d = domain(robots=[("f1", "fast", (0, 0))],
               tasks=[{"name": "A", "origin": (10, 0), "duration": 5},
                      {"name": "B", "origin": (20, 0), "duration": 7},
                      {"name": "C", "origin": (30, 0), "duration": 11},
                      {"name": "D", "origin": (40, 0), "duration": 30}],
               precedence=[("A", "B"), ("B", "C")])
    assert lambda_best(tables_of(d)) == pytest.approx(30.0)  # D alone beats A-B-C (23)
    d2 = d.model_copy(update={"precedence": [("A", "B"), ("B", "C"), ("C", "D")]})
    assert lambda_best(tables_of(type(d).model_validate(d2.model_dump()))) == pytest.approx(53.0)


def test_lambda_worst_bounds_the_makespan_of_every_allocation() -> None:
    d = domain(robots=[("s1", "slow", (0, 0)), ("f1", "fast", (100, 100))],
               tasks=[{"name": "A", "origin": (10, 0), "destination": (10, 90), "duration": 5},
                      {"name": "B", "origin": (90, 10), "duration": 7},
                      {"name": "C", "origin": (50, 50), "duration": 2}],
               precedence=[("A", "C")])
    bound = lambda_worst(tables_of(d))
    planner = ItagsPlanner()
    names = ["s1", "f1"]
    for mask in range(1, 4 ** 3):
        coalitions = {}
        for i, task in enumerate("ABC"):
            bits = (mask >> (2 * i)) & 3
            coalitions[task] = [names[k] for k in range(2) if bits >> k & 1]
        if not all(coalitions.values()):
            continue
        s = planner.complete(d, Allocation(coalitions, d))
        assert s.feasible and s.makespan is not None and s.makespan <= bound + 1e-9
