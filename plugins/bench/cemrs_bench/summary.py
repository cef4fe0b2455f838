"""The numbers of a bench: gaps, per planner x family x size, per problem, and the profile.

Every number is computed from the ``BenchRow``s of one bench (its planners on its problems).
A problem's *best plan* is the shortest solved plan of any of its planners; its *best bound*
the greatest proven lower bound, of a solved run's stats (``lower_bound``, as ``exact``
reports it) or of the ``--bounds`` file. ``gap_best = makespan / best - 1`` and ``gap_bound
= makespan / bound - 1``. Only solved runs (a plan, checked) have a gap; the others count as
never within any factor in the performance profile. Floats are rounded to 6 significant
digits, so the same rows give the same ``summary.json`` bytes.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Iterable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from cemrs_bench.rows import STATUSES, BenchRow, sort_key
from cemrs_core.plugin import CemrsError, load_json, read_text

# A plan this close to a bound is optimal: exact's model rounds its times down to 0.01 s
# (its resolution), and a bounds file may floor its bounds to 0.01 s
OPTIMUM_TOLERANCE = 1e-4  # of the plan's makespan
OPTIMUM_SECONDS = 0.05  # or this many seconds, whichever is more


def proves(bound: float | None, best: float | None) -> bool:
    """Whether ``bound`` proves ``best`` optimal (within ``OPTIMUM_TOLERANCE`` or ``OPTIMUM_SECONDS``)."""
    return best is not None and bound is not None and best - bound <= max(OPTIMUM_TOLERANCE * best, OPTIMUM_SECONDS)


def rnd(x: float | None) -> float | None:
    """6 significant digits; NaN and infinities become None, -0.0 becomes 0.0."""
    if x is None or not math.isfinite(x):
        return None
    return float(f"{x:.6g}") + 0.0


def load_bounds(path: Path) -> tuple[dict[str, float], dict[str, float]]:
    """``{problem: {"bound": x} | {"optimum": x}}`` (seconds): proven lower bounds, an optimum
    being one (``bound`` is read when both are given; other keys are not), and the optima; the
    bench's own reference set keeps them in ``benchmarks/reference/optima.json``."""
    doc = load_json(read_text(path, "bounds file"), str(path))
    if not isinstance(doc, dict):
        raise CemrsError(f"{path}: expected an object of problem -> {{\"optimum\": s}} or {{\"bound\": s}}")
    bounds: dict[str, float] = {}
    optima: dict[str, float] = {}
    for name, entry in doc.items():
        values = {k: entry.get(k) for k in ("bound", "optimum")} if isinstance(entry, dict) else {}
        given = {k: v for k, v in values.items() if v is not None}
        if not given or any(isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or v < 0
                            for v in given.values()):
            raise CemrsError(f"{path}: problem '{name}': expected {{\"optimum\": s}} or {{\"bound\": s}}, "
                             "a number of seconds >= 0")
        bounds[str(name)] = float(given["bound"] if "bound" in given else given["optimum"])
        if "optimum" in given:
            optima[str(name)] = float(given["optimum"])
    return bounds, optima


def bests(rows: Iterable[BenchRow], bounds: dict[str, float]) -> tuple[dict[str, float], dict[str, float]]:
    """Each problem's best plan and best bound (problems without one are left out)."""
    best: dict[str, float] = {}
    bound: dict[str, float] = {k: v for k, v in bounds.items() if v > 0}
    for r in rows:
        if r.solved and r.makespan is not None:
            best[r.problem] = min(best.get(r.problem, math.inf), r.makespan)
            if r.lower_bound is not None and r.lower_bound > 0:
                bound[r.problem] = max(bound.get(r.problem, 0.0), r.lower_bound)
    return best, bound


def with_gaps(rows: Sequence[BenchRow], bounds: dict[str, float]) -> list[BenchRow]:
    """The rows with ``gap_best`` and ``gap_bound`` computed among them."""
    best, bound = bests(rows, bounds)
    out = []
    for r in rows:
        if not r.solved or r.makespan is None:
            out.append(replace(r, gap_best=None, gap_bound=None))
            continue
        b = bound.get(r.problem)
        out.append(replace(r, gap_best=r.makespan / best[r.problem] - 1,
                           gap_bound=None if b is None else r.makespan / b - 1))
    return out


def _stat(xs: Sequence[float]) -> dict[str, float | None]:
    return {"median": rnd(statistics.median(xs)) if xs else None, "worst": rnd(max(xs)) if xs else None}


def _group(rows: Sequence[BenchRow], timings: bool) -> dict[str, Any]:
    solved = [r for r in rows if r.solved]
    answered = [r for r in rows if r.status != "failed" and r.seconds is not None]
    out: dict[str, Any] = {
        "problems": len(rows),
        **{status: sum(r.status == status for r in rows) for status in STATUSES},
        "time_limit_reached": sum(bool(r.time_limit_reached) for r in rows),
        "gap_best": _stat([r.gap_best for r in solved if r.gap_best is not None]),
        "gap_bound": {**_stat([r.gap_bound for r in solved if r.gap_bound is not None]),
                      "n": sum(r.gap_bound is not None for r in solved)},
    }
    if timings:
        out["seconds"] = _stat([r.seconds for r in answered if r.seconds is not None])
    return out


def _size_key(size: str) -> tuple[int, int]:
    robots, _, tasks = size.partition("x")
    return int(robots), int(tasks)


def summarise(rows: Sequence[BenchRow], planners: Sequence[str], bounds: dict[str, float],
              timings: bool = True, optima: dict[str, float] | None = None) -> dict[str, Any]:
    """Everything report.md and the figures say, as summary.json holds it (docs/bench.md).
    A problem's optimum is proven by a bound that ``proves`` its best plan, by a solved run
    that says its plan, the best, is optimal (``exact``'s ``optimal``), or by an optimum of
    the bounds file that the best plan reaches (``optima``)."""
    rows = sorted(rows, key=sort_key)
    best, bound = bests(rows, bounds)
    families = sorted({r.family for r in rows})
    sizes = sorted({r.size for r in rows}, key=_size_key)
    groups = []
    for family in families:
        for size in sizes:
            for label in planners:
                mine = [r for r in rows if r.family == family and r.size == size and r.planner == label]
                if mine:
                    groups.append({"planner": label, "family": family, "size": size, **_group(mine, timings)})
    by_size = [{"planner": label, "size": size, **_group(mine, timings)}
               for size in sizes for label in planners
               if (mine := [r for r in rows if r.size == size and r.planner == label])]
    overall = [{"planner": label, **_group([r for r in rows if r.planner == label], timings)} for label in planners]
    problems = []
    for name in sorted({r.problem for r in rows}, key=lambda n: sort_key(next(r for r in rows if r.problem == n))):
        mine = [r for r in rows if r.problem == name]
        b, lb = best.get(name), bound.get(name)
        problems.append({
            "problem": name, "family": mine[0].family, "size": mine[0].size, "best": rnd(b),
            "best_by": sorted({r.planner for r in mine if r.solved and r.makespan == b}),
            "bound": rnd(lb), "bound_from": _bound_from(name, mine, bounds, lb),
            "optimum_proven": proves(lb, b) or (b is not None and (
                any(r.solved and r.optimal and r.makespan == b for r in mine)
                or (name in (optima or {}) and b <= (optima or {})[name] * (1 + 1e-9)))),
            "makespan": {r.planner: rnd(r.makespan) for r in mine},
            "status": {r.planner: r.status for r in mine},
        })
    return {
        "runs": len(rows), "planners": list(planners), "problems": len(problems), "families": families,
        "sizes": sizes, "timings": timings, "seed": sorted({r.seed for r in rows}),
        "overall": overall, "by_size": by_size, "groups": groups, "per_problem": problems,
        "profile": profile(rows, planners),
        "unsolved": [p["problem"] for p in problems if p["best"] is None],
        "bound_above_plan": sorted(n for n, lb in bound.items() if n in best and lb > best[n] * (1 + 1e-9)),
        "failures": [{"problem": r.problem, "planner": r.planner, "status": r.status, "error": r.error}
                     for r in rows if r.status in ("failed", "invalid")],
    }


def _bound_from(name: str, rows: Sequence[BenchRow], bounds: dict[str, float], lb: float | None) -> str | None:
    if lb is None:
        return None
    if bounds.get(name) == lb:
        return "--bounds"
    return next((r.planner for r in rows if r.solved and r.lower_bound == lb), None)


def profile(rows: Sequence[BenchRow], planners: Sequence[str]) -> dict[str, Any]:
    """Dolan and More's performance profile of the makespan: each planner's ratio
    ``makespan / best plan`` on every problem some planner solved (None: not solved by it),
    sorted; rho(tau) is the share of those problems whose ratio is at most tau."""
    best, _ = bests(rows, {})
    ratios: dict[str, list[float | None]] = {}
    for label in planners:
        mine = {r.problem: r.makespan for r in rows if r.planner == label and r.solved}
        rs = [m / best[p] if (m := mine.get(p)) is not None else math.inf for p in sorted(best)]
        ratios[label] = [rnd(r) for r in sorted(rs)]
    return {"problems": len(best), "ratios": ratios}


def rho(ratios: Sequence[float | None], tau: float) -> float:
    """The share of problems a planner solves within factor ``tau`` of the best."""
    return sum(r is not None and r <= tau for r in ratios) / len(ratios) if ratios else 0.0


def time_to_gap(rows: Sequence[BenchRow]) -> dict[str, dict[str, list[list[float]]]]:
    """Per planner whose stats carry incumbents, per problem it solved: the gap of its best plan
    so far to the problem's best plan (of any planner), as [seconds, gap] steps (each where a
    shorter plan came, and the last where the call ended)."""
    best, _ = bests(rows, {})
    out: dict[str, dict[str, list[list[float]]]] = {}
    for r in rows:
        if not r.incumbents or not r.solved:
            continue
        steps: list[list[float]] = []
        low = math.inf
        for t, m in r.incumbents:
            if m < low:
                low = m
                # an incumbent in a model's rounded times may sit a hair under the plan it becomes
                steps.append([t, max(0.0, m / best[r.problem] - 1)])
        if steps and r.seconds is not None and r.seconds > steps[-1][0]:
            steps.append([r.seconds, steps[-1][1]])  # the line runs on to the end of the call
        out.setdefault(r.planner, {})[r.problem] = steps
    return out
