"""``fast_schedule``'s values for many allocations at once, with numpy.

The search scores hundreds of children per expansion and the local searches try hundreds
of neighbours; each is a list schedule of a complete allocation, and the same steps run
for all of them side by side: per step, every ready task's earliest start (the latest of
its predecessors' finishes and its members' arrivals from where they stand), the task the
rule picks (least start, least start minus tail, or least priority; ties to the lower
index), its finish, and its members' new places and times. The float operations are the
ones the scalar scheduler does, in the same order, so the values are the same to the last
bit (a test compares them); only (makespan, sum of finishes) is returned, and a caller that
needs the routes asks ``fast_schedule`` for the one allocation it keeps.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from cemrs_itags.scheduling.listsched import Precedence
from cemrs_itags.tables import Tables

Value = tuple[float, float]  # (makespan, sum of finishes)
LARGE_FROM = 5000  # rows x tasks from which the incremental loop is faster (measured at 10x20 and 20x40)


class BatchScheduler:
    """The list schedules of one domain's tables, many allocations per call."""

    def __init__(self, tables: Tables, precedence: Precedence) -> None:
        self.n_robots, self.n_tasks = tables.n_robots, tables.n_tasks
        m_count = self.n_tasks
        # travel[n, p, m]: from task p's end (p < M) or robot n's start (p = M) to task m's origin
        self.travel = np.empty((self.n_robots, m_count + 1, m_count))
        for n in range(self.n_robots):
            self.travel[n, :m_count] = np.asarray(tables.move_time[n], dtype=float).reshape(m_count, m_count)
            self.travel[n, m_count] = tables.start_time[n]
        self.succ = np.zeros((m_count, m_count), dtype=bool)
        for m, after in enumerate(precedence.succ):
            self.succ[m, list(after)] = True
        self.indeg = np.asarray(precedence.indeg, dtype=np.int64)
        self.has_succ = np.asarray(self.succ.any(axis=1))
        self.prec = precedence

    def values(self, plans: Sequence[Sequence[Sequence[int]]], durations: np.ndarray,
               priority: Sequence[float] | None = None) -> list[Value | None]:
        """``fast_schedule``'s (makespan, flow) per plan (None: no valid schedule);
        ``durations[k, m]`` is beta_m of plan k's coalition."""
        if not plans:
            return []
        flat = [c for plan in plans for c in plan]
        slots = max(1, max(map(len, flat)))
        padded = {c: (*c, *(-1,) * (slots - len(c))) for c in set(flat)}  # one numpy call, not one per task
        members = np.array([padded[c] for c in flat], dtype=np.int64).reshape(len(plans), self.n_tasks, slots)
        # the rules' schedules side by side, one block of rows per rule: a third of the numpy
        # calls of running them one after another, for the same float operations
        tails = self._tails(durations)
        blocks = [np.zeros_like(durations), tails, *(() if priority is None else (tails,))]
        count = len(plans)
        given = None
        if priority is not None:
            given = np.zeros((count * len(blocks), self.n_tasks))
            given[-count:] = np.asarray(priority, dtype=float)
        found = self._rule(np.tile(members, (len(blocks), 1, 1)), np.tile(durations, (len(blocks), 1)),
                           np.concatenate(blocks), given, count * (len(blocks) - 1) if given is not None else None)
        best = tuple(a[:count] for a in found)
        for b in range(1, len(blocks)):
            rule = tuple(a[b * count:(b + 1) * count] for a in found)
            better = rule[2] & (~best[2] | (rule[0] < best[0]) | ((rule[0] == best[0]) & (rule[1] < best[1])))
            best = tuple(np.where(better, f, o) for f, o in zip(rule, best, strict=True))
        return [(float(best[0][k]), float(best[1][k])) if best[2][k] else None for k in range(count)]

    def _tails(self, durations: np.ndarray) -> np.ndarray:
        """``Precedence.tails`` per plan: a task's duration plus its longest chain after it."""
        tail = durations.copy()
        for m in self.prec.inner:
            tail[:, m] = durations[:, m] + tail[:, list(self.prec.succ[m])].max(axis=1)
        return tail

    def _rule(self, members: np.ndarray, durations: np.ndarray, tail: np.ndarray,
              given: np.ndarray | None, first_given: int | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(makespan, flow, valid) of the list schedule of every row: the ready task of least
        start minus ``tail``, or, from row ``first_given`` on, of least ``given`` priority.
        Two loops with the same float operations: for a small batch the fewest numpy calls
        win, for a large one the least work (the tests run both)."""
        small = members.shape[0] * members.shape[1] < LARGE_FROM
        return (self._small if small else self._large)(members, durations, tail, given, first_given)

    def _slots(self, members: np.ndarray) -> _Slots:
        k_count, m_count, slots = members.shape
        rows = np.arange(k_count)
        task = np.arange(m_count)[None, :]
        present = [members[:, :, j] >= 0 for j in range(slots)]
        robot = [np.where(present[j], members[:, :, j], 0) for j in range(slots)]
        return _Slots(rows, present, [rows[:, None] * self.n_robots + robot[j] for j in range(slots)],
                      [robot[j] * ((m_count + 1) * m_count) + task for j in range(slots)])

    def _small(self, members: np.ndarray, durations: np.ndarray, tail: np.ndarray,
               given: np.ndarray | None, first_given: int | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``_rule`` for few rows: every arrival computed again at each step (fewer numpy calls)."""
        k_count, m_count, slots = members.shape
        n_count = self.n_robots
        travel = self.travel.ravel()
        rows, present, cell, base = self._slots(members)
        avail = np.zeros(k_count * n_count)
        where = np.full(k_count * n_count, m_count)  # every robot at its start
        ready_at = np.zeros((k_count, m_count))
        indeg = np.broadcast_to(self.indeg, (k_count, m_count)).copy()
        placed = np.zeros((k_count, m_count), dtype=bool)
        makespan, flow = np.zeros(k_count), np.zeros(k_count)
        valid = np.ones(k_count, dtype=bool)
        by_order = None if first_given is None else (rows >= first_given)[:, None]
        with np.errstate(invalid="ignore"):
            for _ in range(m_count):
                start = ready_at
                for j in range(slots):  # the latest of the members' arrivals, as the scalar loop takes it
                    arrive = avail[cell[j]] + travel[base[j] + where[cell[j]] * m_count]
                    start = np.maximum(start, np.where(present[j], arrive, -np.inf))
                ready = (indeg == 0) & ~placed
                key = start - tail if by_order is None else np.where(by_order, given, start - tail)
                pick = np.where(ready, key, np.inf).argmin(axis=1)
                s = start[rows, pick]
                valid &= ready[rows, pick] & np.isfinite(s)
                f = s + durations[rows, pick]
                makespan = np.maximum(makespan, f)
                flow = flow + f
                placed[rows, pick] = True
                self._move(members, rows, pick, f, avail, where)
                after = self.succ[pick]
                ready_at = np.where(after, np.maximum(ready_at, f[:, None]), ready_at)
                indeg = indeg - after
        return makespan, flow, valid

    def _large(self, members: np.ndarray, durations: np.ndarray, tail: np.ndarray,
               given: np.ndarray | None, first_given: int | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``_rule`` for many rows: arrivals and precedence kept and updated where they change."""
        k_count, m_count, slots = members.shape
        n_count = self.n_robots
        travel = self.travel.ravel()
        rows, present2d, cell2d, base2d = self._slots(members)
        present = [p.ravel() for p in present2d]
        cell = [c.ravel() for c in cell2d]
        base = [b.ravel() for b in base2d]
        avail = np.zeros(k_count * n_count)
        where = np.full(k_count * n_count, m_count)  # every robot at its start
        # arrive[j]: when member j of each task would reach it from where it stands (-inf: no
        # member j). Only the robots of the task just placed move, so only their entries are
        # computed again (the same sums, so the same floats, at a fraction of the work).
        arrive = []
        for j in range(slots):
            a = avail[cell[j]] + travel[base[j] + where[cell[j]] * m_count]
            a[~present[j]] = -np.inf
            arrive.append(a.reshape(k_count, m_count))
        moved_flag = np.zeros(k_count * n_count, dtype=bool)
        ready_at = np.zeros((k_count, m_count))
        indeg = np.broadcast_to(self.indeg, (k_count, m_count)).copy()
        blocked = indeg > 0  # placed, or waiting on a predecessor
        makespan, flow = np.zeros(k_count), np.zeros(k_count)
        valid = np.ones(k_count, dtype=bool)
        by_order = None if first_given is None else (rows >= first_given)[:, None]
        with np.errstate(invalid="ignore"):
            for _ in range(m_count):
                start = ready_at
                for j in range(slots):  # the latest of the members' arrivals, as the scalar loop takes it
                    start = np.maximum(start, arrive[j])
                key = np.asarray(start - tail if by_order is None else np.where(by_order, given, start - tail))
                key[blocked] = np.inf
                pick = key.argmin(axis=1)
                s = start[rows, pick]
                valid &= ~blocked[rows, pick] & np.isfinite(s)
                f = s + durations[rows, pick]
                makespan = np.maximum(makespan, f)
                flow = flow + f
                blocked[rows, pick] = True
                moved = self._move(members, rows, pick, f, avail, where)
                moved_flag[moved] = True
                for j in range(slots):
                    stale = np.flatnonzero(moved_flag[cell[j]] & present[j])
                    if stale.size:
                        c = cell[j][stale]
                        arrive[j].ravel()[stale] = avail[c] + travel[base[j][stale] + where[c] * m_count]
                moved_flag[moved] = False
                after_rows = np.flatnonzero(self.has_succ[pick])  # only rows whose pick has successors
                if after_rows.size:
                    after = self.succ[pick[after_rows]]
                    sub = ready_at[after_rows]
                    ready_at[after_rows] = np.where(after, np.maximum(sub, f[after_rows, None]), sub)
                    left = indeg[after_rows] - after
                    indeg[after_rows] = left
                    blocked[after_rows] &= ~(after & (left == 0))
        return makespan, flow, valid

    def _move(self, members: np.ndarray, rows: np.ndarray, pick: np.ndarray, f: np.ndarray,
              avail: np.ndarray, where: np.ndarray) -> np.ndarray:
        """The members of each row's placed task become free at its finish, at its destination;
        their flat indices into K x N."""
        chosen = members[rows, pick]  # K x J
        held = np.nonzero(chosen >= 0)
        moved = held[0] * self.n_robots + chosen[held]
        avail[moved] = f[held[0]]
        where[moved] = pick[held[0]]
        return moved


class _Slots(NamedTuple):
    """Per member slot j (K x M): whether it is filled, and flat indices of its robot into
    K x N (``cell``) and of its travel from a robot's start or a task (``base``)."""

    rows: np.ndarray
    present: list[np.ndarray]
    cell: list[np.ndarray]
    base: list[np.ndarray]
