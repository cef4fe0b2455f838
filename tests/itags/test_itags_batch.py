"""The numpy batch scheduler gives ``fast_schedule``'s values to the last bit."""

from __future__ import annotations

import random

import numpy as np
import pytest
from itags_support import tables_of

from cemrs_core.scenarios.generate import sar_problem
from cemrs_itags.options import ItagsOptions
from cemrs_itags.scheduling import batch as batch_module
from cemrs_itags.scheduling.batch import BatchScheduler
from cemrs_itags.scheduling.listsched import Precedence, fast_schedule
from cemrs_itags.search.best_first import AllocationSearch


@pytest.mark.parametrize("loop", ["small", "large"])
@pytest.mark.parametrize("robots, tasks, seed", [(4, 7, 0), (6, 12, 1), (10, 20, 4)])
def test_batch_values_equal_the_scalar_list_schedules(robots: int, tasks: int, seed: int, loop: str,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(batch_module, "LARGE_FROM", 10**12 if loop == "small" else 0)  # each loop on every batch
    d = sar_problem(robots, tasks, seed)
    t = tables_of(d)
    filler = AllocationSearch(t, ItagsOptions(default_plan_effort=0, default_plan_solver=0)).filler
    rng = random.Random(seed)
    options = [filler.alternatives(m, 3) for m in range(t.n_tasks)]
    plans = [tuple(rng.choice(options[m]) for m in range(t.n_tasks)) for _ in range(40)]
    durations = np.array([[t.task_time(m, c) for m, c in enumerate(p)] for p in plans])
    prec = Precedence.of(t.n_tasks, t.precedence)
    batch = BatchScheduler(t, prec)
    priority = [rng.random() * 1000 for _ in range(t.n_tasks)]
    for given in (None, priority):
        scalar = [fast_schedule(t, p, list(durations[k]), prec, priority=given) for k, p in enumerate(plans)]
        expected = [None if s is None else (s.makespan, s.flow) for s in scalar]
        assert batch.values(plans, durations, given) == expected
    assert any(len(c) == 3 for p in plans for c in p)  # three members' arrivals compared too
