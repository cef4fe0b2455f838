"""The improvement phase: a local and large-neighbourhood search over the searched allocation.

Plans are judged as the exact scheduler judges them. A candidate allocation gets its list
schedules (``fast_schedule``: earliest start, critical path, and the orders of the best
exact schedule so far), whose times are exact for the orders they choose; the incumbent
is re-scheduled by CP-SAT (``scheduler.schedule``) at each local optimum, so its orders
guide the next candidates. One round:

1. **descent**: only tasks on the critical chain can shorten the plan, so the moves give a
   critical task another minimal coalition or swap one of its members, move another task
   off a robot of the chain, or drop a member a task can do without; tried in a seeded
   random order (in chunks scheduled side by side), the first that shortens the plan (then
   its sum of finish times) is taken;
2. at a local optimum, the ``FINALISTS`` near misses are re-timed by CP-SAT (a move whose
   orders the list rules miss);
3. **large neighbourhoods** (``repair``): the coalitions of ``FREE`` tasks (those of a few
   robots, one on the chain, or those starting in one stretch of time) and every robot's
   order are left to CP-SAT, up to ``REPAIRS`` times. When one frees every task (small
   problems) and finds nothing shorter, the plan is optimal and the phase stops;
4. else a kick: ``KICK`` tasks near the chain get random coalitions, and the descent goes on
   from there; the best plan ever seen is kept.

The phase is skipped when the default plan's CP-SAT model proved the optimum and the plan
has it. The budget is work, not time, so the same input gives the same plan on any machine
and under any load: an evaluation costs ``EVAL_SECONDS_PER_TASK`` per task, a re-scheduling
``POLISH_EVALS`` evaluations plus its deterministic seconds, a repair
``REPAIR_SECONDS_PER_ARC`` per arc of its model plus ``REPAIR_CLOCK`` per deterministic
second (all measured on the 2-core development machine); ``improve_seconds`` is spent in
those units.
"""

from __future__ import annotations

import heapq
import math
import random
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from cemrs_itags.options import ItagsOptions
from cemrs_itags.scheduling.listsched import FastSchedule, fast_schedule
from cemrs_itags.scheduling.scheduler import schedule
from cemrs_itags.scheduling.timing import Schedule, forward_pass
from cemrs_itags.search.fill import BATCH, Coalitions, Filler, out_of_time
from cemrs_itags.search.repair import repair
from cemrs_itags.tables import Tables

EVAL_SECONDS_PER_TASK = 40e-6  # one list-schedule evaluation per task, on the development machine
KICK = 3  # tasks given random coalitions when no move improves the plan
POLISH_SECONDS = 0.2  # CP-SAT deterministic seconds per re-scheduling of the incumbent
FREE = 10  # tasks whose coalitions one large-neighbourhood move hands to CP-SAT
ROBOTS = 4  # robots whose tasks are candidates for one such move
REPAIRS = 8  # such moves tried at a local optimum before a kick
REPAIR_SECONDS = 0.1  # CP-SAT deterministic seconds per move
REPAIR_SECONDS_PER_ARC = 300e-6  # building and presolving its model, per arc (development machine)
REPAIR_CLOCK = 6.0  # seconds per CP-SAT deterministic second there
FINALISTS = 4  # near misses of a descent re-timed by CP-SAT before a kick
FINALIST_SLACK = 0.03  # how much longer than the incumbent (by list schedule) a near miss may be
POLISH_EVALS = 150  # what building and presolving that model costs, in evaluations

Value = tuple[float, float]  # (makespan, sum of finishes)


@dataclass(frozen=True)
class Improvement:
    coalitions: Coalitions
    schedule: Schedule | None  # the best schedule found for them (None: nothing better than the input)
    evaluations: int
    polishes: int
    before: float  # makespan of the input's exact schedule
    after: float


def budget_units(seconds: float, n_tasks: int) -> float:
    """``improve_seconds`` as work: evaluations are costed per task, CP-SAT by its clock."""
    return seconds / (EVAL_SECONDS_PER_TASK * max(1, n_tasks))


class Improver:
    def __init__(self, tables: Tables, filler: Filler, options: ItagsOptions, seed: int) -> None:
        self.t = tables
        self.filler = filler
        self.opts = options
        self.seed = seed
        self.rng = random.Random(seed)
        self.options = [filler.alternatives(m) for m in range(tables.n_tasks)]
        self.evaluations = 0
        self.polishes = 0
        self.repairs = 0
        self.proven = False  # a repair freeing every task found nothing shorter: stop
        self.spent = 0.0  # work units used
        self._memo: dict[Coalitions, Value | None] = {}
        self._priority: list[float] | None = None
        self._near: list[Coalitions] = []  # the last descent's best candidates that were not better

    def run(self, coalitions: Coalitions, seconds: float) -> Improvement:
        budget = budget_units(seconds, self.t.n_tasks)
        best_s = known = self._polish(coalitions, None)  # S's own exact schedule: its orders lead
        before = best_s.makespan if best_s is not None else math.inf
        best_c = current = coalitions
        best_v = value = self._value(current)
        optimum = self.filler.optimum
        if value is None or best_v is None or (optimum is not None and before <= optimum + 1e-6):
            return Improvement(coalitions, best_s, self.evaluations, self.polishes, before, before)
        if self.t.n_tasks <= FREE and best_s is not None:  # small: CP-SAT can take every task at once
            step, exact = self._lns(current, best_s, budget)
            if step is not None:
                self._adopt(exact)
                best_c, best_s, known = step[0], exact, exact
                best_v = value = self._value(best_c) or step[1]
                current = best_c
        while self.spent < budget and not self.proven and not out_of_time():
            step = self._descend(current, value, budget)
            if step is None and self.spent < budget and value <= best_v and known is None:
                # a local optimum as good as the best: do exact orders open moves?
                known = self._polish(current, known)
                again = self._value(current)
                if again is not None and again < value:
                    value = again
                    step = (current, again)
            if step is None and self.spent < budget and value <= best_v and known is not None:
                step, timed = self._finalist(known.makespan)  # near misses, ordered by CP-SAT
                if step is not None:
                    known = timed
            if step is None and self.spent < budget and value <= best_v and known is not None:
                step, exact = self._lns(current, known, budget)
                if step is not None:
                    known = exact
                    self._adopt(exact)
                    step = (step[0], self._value(step[0]) or step[1])
            if step is None and self.proven:
                break
            if step is None:
                current, value = self._kick(best_c)
                known = None
                if value is None:
                    current, value, known = best_c, best_v, best_s
                continue
            if step[0] != current:
                known = None
            current, value = step
            if value < best_v:
                best_c, best_v, best_s = current, value, known
        if best_s is None:
            best_s = self._polish(best_c, None)
        after = best_s.makespan if best_s is not None else math.inf
        return Improvement(best_c, best_s, self.evaluations, self.polishes, before, after)

    # --- evaluation ---------------------------------------------------------------
    def _schedule(self, plan: Coalitions) -> FastSchedule | None:
        """The list schedule of ``plan`` with its routes (one evaluation)."""
        self.evaluations += 1
        self.spent += 1.0
        durations = [self.filler.duration(m, c) for m, c in enumerate(plan)]
        return fast_schedule(self.t, plan, durations, self.filler.prec, priority=self._priority)

    def _values(self, plans: Sequence[Coalitions]) -> list[Value | None]:
        """The values of ``plans`` (not counted: the callers count what they use)."""
        missing = list(dict.fromkeys(p for p in plans if p not in self._memo))
        if len(missing) >= BATCH:
            durations = np.array([[self.filler.duration(m, c) for m, c in enumerate(p)] for p in missing])
            for plan, value in zip(missing, self.filler.batch.values(missing, durations, self._priority),
                                   strict=True):
                self._memo[plan] = value
        else:
            for plan in missing:
                found = fast_schedule(self.t, plan, [self.filler.duration(m, c) for m, c in enumerate(plan)],
                                      self.filler.prec, priority=self._priority)
                self._memo[plan] = None if found is None else (found.makespan, found.flow)
        return [self._memo[p] for p in plans]

    def _value(self, plan: Coalitions) -> Value | None:
        self.evaluations += 1
        self.spent += 1.0
        return self._values([plan])[0]

    def _finalist(self, makespan: float) -> tuple[tuple[Coalitions, Value] | None, Schedule | None]:
        """The first of the last descent's ``FINALISTS`` best candidates whose exact schedule
        is shorter than ``makespan``: a move the list schedules' orders hide."""
        for plan in self._near:
            exact = self._polish(plan, None, adopt=False)
            if exact is not None and exact.makespan < makespan - 1e-9:
                self._adopt(exact)
                value = self._value(plan)
                if value is not None:
                    return (plan, value), exact
        return None, None

    def _lns(self, plan: Coalitions, known: Schedule, budget: float
             ) -> tuple[tuple[Coalitions, Value] | None, Schedule]:
        """Up to ``REPAIRS`` neighbourhoods of ``FREE`` tasks (the critical chain's first,
        then tasks sharing their robots) re-allocated by CP-SAT with every order free."""
        found = self._schedule(plan)
        chain = self._critical(plan, found)[0] if found is not None else []
        for _ in range(REPAIRS):
            if self.spent >= budget:
                break
            if self.rng.random() < 0.5:  # the tasks of a robot of the chain and of others
                lead = self.rng.choice(sorted({n for m in chain for n in plan[m]}) or [0])
                others = self.rng.sample([n for n in range(self.t.n_robots) if n != lead],
                                         min(ROBOTS - 1, self.t.n_robots - 1))
                mine = [m for m in range(self.t.n_tasks) if {lead, *others} & set(plan[m])]
                self.rng.shuffle(mine)
                free = set(mine[:FREE])
            else:  # the tasks that start in one stretch of time
                by_start = sorted(range(self.t.n_tasks), key=lambda m: (known.start[m], m))
                first = self.rng.randrange(max(1, self.t.n_tasks - FREE + 1))
                free = set(by_start[first:first + FREE])
            fixed = repair(self.t, self.opts, plan, known, sorted(free), REPAIR_SECONDS, self.seed)
            self.repairs += 1
            self.spent += budget_units(fixed.arcs * REPAIR_SECONDS_PER_ARC
                                       + fixed.deterministic_time * REPAIR_CLOCK, self.t.n_tasks)
            if fixed.schedule is not None:
                return (fixed.coalitions, (fixed.schedule.makespan, sum(fixed.schedule.finish))), fixed.schedule
            if fixed.proven:  # every task was free: no plan is shorter (to the model's resolution)
                self.proven = True
                break
        return None, known

    def _adopt(self, found: Schedule) -> None:
        if found.start != self._priority:
            self._priority = list(found.start)
            self._memo.clear()

    def _polish(self, plan: Coalitions, known: Schedule | None, adopt: bool = True) -> Schedule | None:
        """The exact schedule of ``plan`` (CP-SAT, hinted with its best list schedule); its
        starts become the order the list schedules follow (with ``adopt``)."""
        listed = self._schedule(plan)
        hint = None if listed is None else forward_pass(self.t, plan, listed.routes, self.t.precedence)
        options = self.opts.model_copy(update={"scheduler_time_limit": POLISH_SECONDS})
        exact = schedule(self.t, plan, self.t.precedence, options, self.seed, hint=hint)
        self.polishes += 1
        self.spent += POLISH_EVALS + exact.deterministic_time * budget_units(1.0, self.t.n_tasks)
        found = exact.schedule
        if known is not None and (found is None or known.makespan <= found.makespan):
            found = known
        if found is not None and adopt:
            self._adopt(found)
        return found

    # --- moves --------------------------------------------------------------------
    def _descend(self, plan: Coalitions, value: Value, budget: float) -> tuple[Coalitions, Value] | None:
        """The first candidate, in a seeded random order, that beats ``value``, scheduled in
        chunks that double from ``BATCH`` (few when improvements are easy, many side by side
        when they are rare); every candidate scheduled counts as work."""
        found = self._schedule(plan)
        if found is None:
            return None
        moves = list(dict.fromkeys(self._moves(plan, found)))
        self.rng.shuffle(moves)
        near: list[tuple[Value, Coalitions]] = []
        done, chunk = 0, BATCH
        while done < len(moves):
            allowed = moves[done:done + min(chunk, max(0, math.ceil(budget - self.spent)))]
            if not allowed:
                return None
            fresh = sum(p not in self._memo for p in dict.fromkeys(allowed))
            self.evaluations += fresh  # the work done, chunk by chunk: the same on every run
            self.spent += fresh
            scored = self._values(allowed)
            for i, got in enumerate(scored):
                if got is not None and got < value:
                    return allowed[i], got
            near += [(got, plan) for got, plan in zip(scored, allowed, strict=True)
                     if got is not None and got[0] <= value[0] * (1 + FINALIST_SLACK)]
            done += len(allowed)
            chunk *= 2
        self._near = [plan for _, plan in heapq.nsmallest(FINALISTS, near)]
        return None

    def _moves(self, plan: Coalitions, found: FastSchedule) -> Iterator[Coalitions]:
        chain, robots = self._critical(plan, found)
        for m in chain:
            yield from self._recoalitions(plan, m)
        for n in sorted(robots):
            for k in found.routes[n]:
                if k not in chain:
                    yield from (c for c in self._recoalitions(plan, k) if n not in c[k])
        for m in range(self.t.n_tasks):  # members a task can do without
            for n in plan[m]:
                rest = tuple(x for x in plan[m] if x != n)
                if rest and self.filler.covers(m, rest):
                    yield plan[:m] + (rest,) + plan[m + 1:]

    def _recoalitions(self, plan: Coalitions, m: int) -> Iterator[Coalitions]:
        """``plan`` with task m given another minimal coalition or one member swapped."""
        for alt in self.options[m]:
            if alt != plan[m]:
                yield plan[:m] + (alt,) + plan[m + 1:]
        for n in plan[m]:
            for other in self.filler.coverage.able[m]:
                if other in plan[m]:
                    continue
                swapped = tuple(sorted([*(x for x in plan[m] if x != n), other]))
                if self.filler.covers(m, swapped):
                    yield plan[:m] + (swapped,) + plan[m + 1:]

    def _critical(self, plan: Coalitions, found: FastSchedule) -> tuple[list[int], set[int]]:
        """The tasks of the chain that ends last, and the robots that link them."""
        timed = forward_pass(self.t, plan, found.routes, self.t.precedence)
        if timed is None:
            return [], set()
        prev = {(n, b): a for n, r in enumerate(found.routes) for a, b in zip(r, r[1:], strict=False)}
        preds: dict[int, list[int]] = {m: [] for m in range(self.t.n_tasks)}
        for a, b in self.t.precedence:
            preds[b].append(a)
        m = max(range(self.t.n_tasks), key=lambda k: (timed.finish[k], -k))
        chain, robots = [m], set(plan[m])
        while True:
            s = timed.start[m]
            nxt: int | None = None
            for p in preds[m]:
                if math.isclose(timed.finish[p], s, rel_tol=1e-12, abs_tol=1e-9):
                    nxt = p
            for n in plan[m]:
                before = prev.get((n, m))
                if before is not None and math.isclose(timed.finish[before] + self.t.move_time[n][before][m], s,
                                                       rel_tol=1e-12, abs_tol=1e-9):
                    nxt = before
                    robots.add(n)
            if nxt is None or nxt in chain:
                return chain, robots
            chain.append(nxt)
            robots |= set(plan[nxt])
            m = nxt

    def _kick(self, plan: Coalitions) -> tuple[Coalitions, Value | None]:
        """``plan`` with ``KICK`` tasks (the critical ones first) given random coalitions."""
        found = self._schedule(plan)
        chain = self._critical(plan, found)[0] if found is not None else []
        rest = [m for m in range(self.t.n_tasks) if m not in chain]
        self.rng.shuffle(rest)
        picked = (chain + rest)[:max(KICK, 1)] if len(chain) <= KICK else self.rng.sample(chain, KICK)
        out = plan
        for m in picked:
            choices = [c for c in self._recoalitions(out, m)]
            if choices:
                out = self.rng.choice(choices)
        return out, self._value(out)
