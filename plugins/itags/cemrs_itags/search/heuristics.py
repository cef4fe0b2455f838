"""APR, NSQ and TETAQ: the heuristic of the allocation search (problem.md, "ITAGS").

- ``apr``: allocation percentage remaining, sum(max(Y* - A Q, 0)) / sum(Y*), one scalar
  over the whole matrix (0 when nothing is required).
- ``lambda_best``: the makespan with no travel and static durations only, i.e. the
  longest path of the durations w through the task network T.
- ``lambda_worst``: an upper bound on the makespan of every schedule the planner can
  return: the tasks one after another, each preceded by the longest travel any robot
  could make to its origin and taking its longest possible time, all at the slowest
  speed in the team: sum over m of (w_m + (max_p dist(p, origin_m) + dist(origin_m,
  destination_m)) / min phi), with p over robot starts and task destinations. Any
  earliest schedule meets it: in a topological order each task starts at most one such
  travel after the latest finish so far.
- ``nsq``: (lambda - lambda_best) / (lambda_worst - lambda_best); infinite when no
  schedule exists.
- ``tetaq``: w_apr * APR + w_nsq * NSQ.
"""

from __future__ import annotations

import math

import numpy as np

from cemrs_itags.scheduling.listsched import Precedence
from cemrs_itags.tables import Tables


def apr(required: np.ndarray, provided: np.ndarray) -> float:
    total = float(required.sum())
    if total <= 0:
        return 0.0
    return float(np.maximum(required - provided, 0.0).sum()) / total


def lambda_best(tables: Tables) -> float:
    order = Precedence.of(tables.n_tasks, tables.precedence)
    longest = [0.0] * tables.n_tasks
    for m in reversed(order.backward):  # every task after the tasks before it
        longest[m] += tables.work[m]
        for b in order.succ[m]:
            longest[b] = max(longest[b], longest[m])
    return max(longest, default=0.0)


def lambda_worst(tables: Tables) -> float:
    slowest = min(tables.speed)
    total = 0.0
    for m in range(tables.n_tasks):
        own = max((x for x in (v[m] for v in tables.task_len.values()) if math.isfinite(x)),
                  default=0.0)
        lengths = [t * tables.speed[n] for n in range(tables.n_robots)
                   for t in [tables.start_time[n][m], *(row[m] for row in tables.move_time[n])]
                   if math.isfinite(t)]
        total += tables.work[m] + (max(lengths, default=0.0) + own) / slowest
    return total


def nsq(makespan: float, best: float, worst: float) -> float:
    if math.isinf(makespan):
        return math.inf
    if worst <= best:
        return 0.0
    return (makespan - best) / (worst - best)


def tetaq(apr_value: float, nsq_value: float, w_apr: float, w_nsq: float) -> float:
    if math.isinf(nsq_value):
        return math.inf
    return w_apr * apr_value + w_nsq * nsq_value
