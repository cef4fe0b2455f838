"""The improvement phase: an iterated local search over the searched allocation.

Plans are judged as the exact scheduler judges them. A candidate allocation gets its list
schedules (``fast_schedule``: earliest start, critical path, and the orders of the best
schedule so far), whose times are exact for the orders they choose. List rules can start
a task of several robots too early and keep its members waiting; the plans that matter
(the incumbent at a local optimum, the near misses) therefore get their orders improved
by ``descend_orders`` (moves timed by the forward pass, no solver), and the incumbent is
re-scheduled by CP-SAT (``scheduler.schedule``) once per local optimum; the orders found
guide the next candidates. A small problem (at most ``FREE`` tasks) is first handed to
CP-SAT whole (``repair`` with every coalition and order free): a shorter plan, or the proof
that none exists and the phase stops. Then, one round:

1. **descent** over the neighbours of ``moves.Moves`` (the critical chain's coalitions,
   swaps, trades between tasks and between robots), tried in a seeded random order (in
   chunks scheduled side by side); the first that shortens the plan (then its sum of
   finish times) is taken;
2. at a local optimum, better orders of the plan itself, then of the ``FINALISTS`` near
   misses of the descent (within ``FINALIST_SLACK`` of it by list schedule);
3. else a kick: ``KICK`` tasks near the chain get random coalitions (the shortest of
   ``KICK_TRIES`` draws), and the descent goes on from there; the best plan ever seen is
   kept, and the phase ends early after ``STALE_KICKS`` kicks in a row found nothing better.

The phase is skipped when the default plan's CP-SAT model proved the optimum and the plan
has it. The budget is work, not time, so the same input gives the same plan on any machine
and under any load: an evaluation costs ``EVAL_SECONDS_PER_TASK`` per task, an order
descent ``LISTED_EVALS`` evaluations plus ``PASS_EVALS`` per forward pass, a
re-scheduling ``POLISH_EVALS`` evaluations plus its deterministic seconds, the whole-problem
repair ``REPAIR_SECONDS_PER_ARC`` per arc of its model plus ``REPAIR_CLOCK`` per
deterministic second (all measured on the 2-core development machine); ``improve_seconds``
is spent in those units.
"""

from __future__ import annotations

import heapq
import math
import random
from collections.abc import Sequence
from dataclasses import dataclass

from cemrs_itags.options import ItagsOptions
from cemrs_itags.scheduling.listsched import FastSchedule, fast_schedule
from cemrs_itags.scheduling.orders import descend_orders
from cemrs_itags.scheduling.scheduler import schedule
from cemrs_itags.scheduling.timing import Schedule
from cemrs_itags.search.fill import BATCH, Coalitions, Filler, out_of_time
from cemrs_itags.search.moves import Moves
from cemrs_itags.search.repair import repair
from cemrs_itags.tables import Tables

EVAL_SECONDS_PER_TASK = 40e-6  # one list-schedule evaluation per task, on the development machine
KICK = 3  # tasks given random coalitions when no move improves the plan
KICK_TRIES = 8  # such random plans drawn; the shortest is the kick
STALE_KICKS = 3  # kicks in a row that find nothing better before the phase stops (no 10x20 run had time for more)
POLISH_SECONDS = 0.2  # CP-SAT deterministic seconds per re-scheduling of the incumbent
FREE = 10  # most tasks of a problem whose every coalition and order CP-SAT is given at once
REPAIR_SECONDS = 0.1  # CP-SAT deterministic seconds for it
REPAIR_SECONDS_PER_ARC = 300e-6  # building and presolving its model, per arc (development machine)
REPAIR_CLOCK = 6.0  # seconds per CP-SAT deterministic second there
FINALISTS = 16  # near misses of a descent given better orders before a kick
FINALIST_SLACK = 0.08  # how much longer than the incumbent (by list schedule) a near miss may be
ORDER_PASSES = 400  # forward passes one order descent may spend
LISTED_EVALS = 3  # one scalar list schedule with its routes, in evaluations
PASS_EVALS = 0.06  # what one timed order (``timing.Timer``) costs, in evaluations
POLISH_EVALS = 30  # what building and presolving that model costs, in evaluations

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
        self.moves = Moves(tables, filler)
        self.evaluations = 0
        self.polishes = 0
        self.proven = False  # CP-SAT, given every task, found nothing shorter: stop
        self.spent = 0.0  # work units used
        self._memo: dict[Coalitions, Value | None] = {}
        self._priority: list[float] | None = None
        self._orders: dict[Coalitions, Schedule | None] = {}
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
            step, exact = self._solve_all(current, best_s)
            if step is not None:
                self._adopt(exact)
                best_c, best_s, known = step[0], exact, exact
                best_v = value = self._value(best_c) or step[1]
                current = best_c
        stale = 0  # kicks since the best plan last improved
        while self.spent < budget and not self.proven and not out_of_time():
            step = self._descend(current, value, budget)
            if step is None and self.spent < budget:
                step = self._reordered(current, value)  # better orders of its own open moves
            if step is None and self.spent < budget and value <= best_v and known is None:
                # a local optimum as good as the best: do exact orders open moves?
                known = self._polish(current, known)
                again = self._value(current)
                if again is not None and again < value:
                    value = again
                    step = (current, again)
            if step is None and self.spent < budget and value <= best_v and known is not None:
                step, timed = self._finalist(known.makespan)  # near misses, better ordered
                if step is not None:
                    known = timed
            if step is None:
                stale += 1
                if stale > STALE_KICKS:
                    break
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
                stale = 0
        if best_s is None:
            best_s = self._polish(best_c, None)
        after = best_s.makespan if best_s is not None else math.inf
        return Improvement(best_c, best_s, self.evaluations, self.polishes, before, after)

    # --- evaluation ---------------------------------------------------------------
    def _schedule(self, plan: Coalitions) -> FastSchedule | None:
        """The list schedule of ``plan`` with its routes (one evaluation)."""
        self.evaluations += 1
        self.spent += 1.0
        return fast_schedule(self.t, plan, self._durations(plan), self.filler.prec, priority=self._priority)

    def _durations(self, plan: Coalitions) -> list[float]:
        return [self.filler.duration(m, c) for m, c in enumerate(plan)]

    def _values(self, plans: Sequence[Coalitions]) -> list[Value | None]:
        """The values of ``plans`` (not counted: the callers count what they use)."""
        return self.filler.scored(plans, self._memo, self._priority)

    def _value(self, plan: Coalitions) -> Value | None:
        self.evaluations += 1
        self.spent += 1.0
        return self._values([plan])[0]

    def _counted(self, plans: Sequence[Coalitions]) -> list[Value | None]:
        """The values of ``plans``, each one not scheduled before counted as work."""
        fresh = sum(p not in self._memo for p in dict.fromkeys(plans))
        self.evaluations += fresh  # the work done, not the plans asked: the same on every run
        self.spent += fresh
        return self._values(plans)

    def _finalist(self, makespan: float) -> tuple[tuple[Coalitions, Value] | None, Schedule | None]:
        """The first of the last descent's ``FINALISTS`` best candidates whose schedule, with
        its orders improved, is shorter than ``makespan``: a move the list rules' orders hide."""
        for plan in self._near:
            exact = self._ordered(plan)
            if exact is not None and exact.makespan < makespan - 1e-9:
                self._adopt(exact)
                value = self._value(plan)
                if value is not None:
                    return (plan, value), exact
        return None, None

    def _solve_all(self, plan: Coalitions, known: Schedule) -> tuple[tuple[Coalitions, Value] | None, Schedule]:
        """Every task's coalition and every robot's order left to CP-SAT at once (a small
        problem): a shorter plan, or the proof that none exists."""
        fixed = repair(self.t, self.opts, plan, known, range(self.t.n_tasks), REPAIR_SECONDS, self.seed)
        self.spent += budget_units(fixed.arcs * REPAIR_SECONDS_PER_ARC
                                   + fixed.deterministic_time * REPAIR_CLOCK, self.t.n_tasks)
        if fixed.schedule is not None:
            return (fixed.coalitions, (fixed.schedule.makespan, sum(fixed.schedule.finish))), fixed.schedule
        self.proven = fixed.proven  # no plan is shorter (to the model's resolution)
        return None, known

    def _ordered(self, plan: Coalitions) -> Schedule | None:
        """``plan``'s list schedule with its orders improved by ``descend_orders``."""
        if plan in self._orders:
            return self._orders[plan]
        listed = self._schedule(plan)
        self.spent += LISTED_EVALS - 1
        found = None if listed is None else descend_orders(self.t, plan, listed.routes, self.t.precedence,
                                                           ORDER_PASSES)
        if found is not None:
            self.spent += found.passes * PASS_EVALS
        self._orders[plan] = None if found is None else found.schedule
        return self._orders[plan]

    def _reordered(self, plan: Coalitions, value: Value) -> tuple[Coalitions, Value] | None:
        """``plan`` again, when better orders than its list schedule's shorten it."""
        found = self._ordered(plan)
        if found is None or (found.makespan, sum(found.finish)) >= value:
            return None
        self._adopt(found)
        again = self._value(plan)
        return None if again is None or again >= value else (plan, again)

    def _adopt(self, found: Schedule) -> None:
        if found.start != self._priority:
            self._priority = list(found.start)
            self._memo.clear()

    def _polish(self, plan: Coalitions, known: Schedule | None) -> Schedule | None:
        """The exact schedule of ``plan`` (CP-SAT, hinted with its list schedule's orders as
        ``descend_orders`` leaves them); its starts become the order the list schedules follow."""
        hint = self._ordered(plan)
        options = self.opts.model_copy(update={"scheduler_time_limit": POLISH_SECONDS})
        exact = schedule(self.t, plan, self.t.precedence, options, self.seed, hint=hint)
        self.polishes += 1
        self.spent += POLISH_EVALS + exact.deterministic_time * budget_units(1.0, self.t.n_tasks)
        found = exact.schedule
        if known is not None and (found is None or known.makespan <= found.makespan):
            found = known
        if found is not None:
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
        moves = list(dict.fromkeys(self.moves.neighbours(plan, found)))
        self.rng.shuffle(moves)
        near: list[tuple[Value, Coalitions]] = []
        done, chunk = 0, BATCH
        while done < len(moves):
            allowed = moves[done:done + min(chunk, max(0, math.ceil(budget - self.spent)))]
            if not allowed:
                return None
            scored = self._counted(allowed)
            for i, got in enumerate(scored):
                if got is not None and got < value:
                    return allowed[i], got
            near += [(got, plan) for got, plan in zip(scored, allowed, strict=True)
                     if got is not None and got[0] <= value[0] * (1 + FINALIST_SLACK)]
            done += len(allowed)
            chunk *= 2
        self._near = [plan for _, plan in heapq.nsmallest(FINALISTS, near)]
        return None

    def _kick(self, plan: Coalitions) -> tuple[Coalitions, Value | None]:
        """The shortest of ``KICK_TRIES`` copies of ``plan`` with ``KICK`` tasks (the critical
        ones first) given random coalitions: a jump out of the local optimum, but not so far
        that the descent spends its budget coming back."""
        found = self._schedule(plan)
        chain = self.moves.critical(plan, found)[0] if found is not None else []
        tries: list[Coalitions] = []
        for _ in range(KICK_TRIES):
            rest = [m for m in range(self.t.n_tasks) if m not in chain]
            self.rng.shuffle(rest)
            picked = (chain + rest)[:max(KICK, 1)] if len(chain) <= KICK else self.rng.sample(chain, KICK)
            out = plan
            for m in picked:
                choices = list(self.moves.recoalitions(out, m))
                if choices:
                    out = self.rng.choice(choices)
            tries.append(out)
        scored = [(v, i) for i, v in enumerate(self._counted(tries)) if v is not None]
        if not scored:
            return tries[0], None
        value, i = min(scored)
        return tries[i], value
