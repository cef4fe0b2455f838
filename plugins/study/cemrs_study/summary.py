"""The numbers of a study: per explainer x operator x Z, and Wilcoxon tests between explainers.

Every number is computed from ``RunRow``s as ``cemrs_core.app.scoring`` defines them. Runs whose
``error`` is set are counted as failed and left out of every other number. Floats are rounded
to 6 significant digits, so the same rows give the same ``summary.json`` bytes.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from itertools import combinations
from typing import Any

from cemrs_core.app import RunRow

# (metric, RunRow count field, words): the paper's three remaining-error percentages.
KINDS: tuple[tuple[str, str, str], ...] = (
    ("RTE", "robot_errors", "robot-trait"),
    ("TRE", "task_errors", "task-requirement"),
    ("RSE", "speed_errors", "robot-speed"),
)
_COUNT = {metric: field for metric, field, _ in KINDS}
TESTED = ("RTE", "TRE", "RSE", "fixed_pct", "extraneous")
METRIC_WORDS = {"RTE": "RTE%", "TRE": "TRE%", "RSE": "RSE%", "fixed_pct": "errors fixed %",
                "changing_fixed_pct": "errors that change S fixed %",
                "costly_fixed_pct": "errors that cost something fixed %",
                "extraneous": "extraneous corrections"}

# What the paper measured with 22 people (CE-MRS / CMAoE); None where it shows only a figure.
PAPER: dict[str, dict[str, float | None]] = {
    "fixed_mean": {"cemrs": 62.7, "cmaoe": 29.5},
    "fixed_sd": {"cemrs": 23.5, "cmaoe": 9.4},
    "extraneous_mean": {"cemrs": 1.33, "cmaoe": 5.24},
    "extraneous_sd": {"cemrs": 0.60, "cmaoe": 5.63},
    "IDP_pct": {"cemrs": 77.3, "cmaoe": 69.7},
    "IDA_pct": {"cemrs": 18.2, "cmaoe": 22.7},
}


def rnd(x: float | None) -> float | None:
    """6 significant digits; NaN and infinities become None, -0.0 becomes 0.0."""
    if x is None or not math.isfinite(x):
        return None
    return float(f"{x:.6g}") + 0.0


def injected(row: RunRow) -> int:
    return row.robot_errors + row.task_errors + row.speed_errors


def still_wrong(row: RunRow, metric: str) -> int:
    """Injected errors of one kind still wrong at the end (the percentage times the count)."""
    count = getattr(row, _COUNT[metric])
    pct = getattr(row, metric)
    return 0 if pct is None else round(pct * count / 100)


def fixed_pct(row: RunRow) -> float | None:
    """Share of all injected errors set right at the end (None when none was injected)."""
    n = injected(row)
    if n == 0:
        return None
    return 100.0 * (n - sum(still_wrong(row, m) for m, _, _ in KINDS)) / n


def changing_fixed_pct(row: RunRow) -> float | None:
    """Share of the injected errors that change S (on their own) set right at the end."""
    if not row.changing:
        return None
    return 100.0 * (row.changing - (row.changing_wrong or 0)) / row.changing


def costly_fixed_pct(row: RunRow) -> float | None:
    """Share of the injected errors that change S to a plan D* scores differently, set right."""
    if not row.costly:
        return None
    return 100.0 * (row.costly - (row.costly_wrong or 0)) / row.costly


def _extraneous(row: RunRow) -> float | None:
    return float(row.extraneous) if injected(row) > 0 else None


# Per-run value of each metric the summary averages (None: not applicable to that run).
VALUES: dict[str, Callable[[RunRow], float | None]] = {
    "RTE": lambda r: r.RTE, "TRE": lambda r: r.TRE, "RSE": lambda r: r.RSE,
    "fixed_pct": fixed_pct, "changing_fixed_pct": changing_fixed_pct, "costly_fixed_pct": costly_fixed_pct,
    "extraneous": _extraneous,
    "UE": lambda r: r.UE,
    "foils": lambda r: float(r.foils), "repairs": lambda r: float(r.repairs),
}


def values(rows: Iterable[RunRow], metric: str) -> list[float]:
    """The metric over the runs where it applies, sorted so that sums do not depend on row order."""
    return sorted(v for v in (VALUES[metric](r) for r in rows) if v is not None)


def stat(xs: Sequence[float]) -> dict[str, Any]:
    """n, mean and sample sd (sd None below two values)."""
    return {"n": len(xs), "mean": rnd(statistics.fmean(xs)) if xs else None,
            "sd": rnd(statistics.stdev(xs)) if len(xs) > 1 else None}


def _pct(flags: Iterable[int | None]) -> float | None:
    got = [f for f in flags if f is not None]
    return rnd(100.0 * sum(got) / len(got)) if got else None


@dataclass(frozen=True, order=True)
class Key:
    operator: str
    threshold: float
    explainer: str


def groups(rows: Iterable[RunRow]) -> dict[Key, list[RunRow]]:
    out: dict[Key, list[RunRow]] = {}
    for row in rows:
        out.setdefault(Key(row.operator, row.threshold, row.explainer), []).append(row)
    return dict(sorted(out.items()))


def summarise_group(key: Key, rows: Sequence[RunRow]) -> dict[str, Any]:
    ok = [r for r in rows if not r.error]
    inj = {field.split("_")[0]: sum(getattr(r, field) for r in ok) for _, field, _ in KINDS}
    left = {field.split("_")[0]: sum(still_wrong(r, m) for r in ok) for m, field, _ in KINDS}
    group: dict[str, Any] = {
        "explainer": key.explainer, "operator": key.operator, "threshold": key.threshold,
        "runs": len(ok), "failed": len(rows) - len(ok),
        "runs_with_errors": sum(1 for r in ok if injected(r) > 0),
        "injected": {**inj, "total": sum(inj.values())},
        "fixed": {**{k: inj[k] - left[k] for k in inj}, "total": sum(inj.values()) - sum(left.values())},
        # pooled over runs: of all injected errors of a kind, the share still wrong at the end
        "remaining_pct": {k: rnd(100.0 * left[k] / inj[k]) if inj[k] else None for k in inj},
        "introduced": sum(r.introduced for r in ok),
        # the injected errors that change S on their own, pooled (runs that did not count them left out)
        "changing": _pooled(ok, "changing"),
        "costly": _pooled(ok, "costly"),
        "IDP_pct": _pct(r.IDP for r in ok), "IDA_pct": _pct(r.IDA for r in ok),
    }
    for metric in ("RTE", "TRE", "RSE", "fixed_pct", "changing_fixed_pct", "costly_fixed_pct", "extraneous", "UE"):
        group[metric] = stat(values(ok, metric))
    for metric in ("foils", "repairs"):
        xs = values(ok, metric)
        group[metric] = {**stat(xs), "total": int(sum(xs))}
    return group


def _pooled(rows: Sequence[RunRow], field: str) -> dict[str, Any]:
    """Errors of a ``changing``/``costly`` column over the runs that counted them, and how many were fixed."""
    counted = [r for r in rows if getattr(r, field) is not None]
    n = sum(getattr(r, field) or 0 for r in counted)
    fixed = n - sum(getattr(r, f"{field}_wrong") or 0 for r in counted)
    return {"runs": len(counted), "injected": n, "fixed": fixed, "fixed_pct": rnd(100.0 * fixed / n) if n else None}


def wilcoxon(a: Sequence[float], b: Sequence[float], name_a: str, name_b: str,
             what: str) -> tuple[float | None, float | None, str]:
    """Rank-sum test (scipy.stats.ranksums) of a against b, or None and why it was not run.

    A side with no value has nothing to rank. When every value on both sides is the same the
    ranks carry no information (the statistic is 0 by construction), so no p is given either.
    One constant side against a varying one is a proper test and is run.
    """
    for name, xs in ((name_a, a), (name_b, b)):
        if not xs:
            return None, None, f"no {name} run with {what}"
    if len(set(a) | set(b)) == 1:
        return None, None, f"every value is {rnd(a[0])} on both sides"
    from scipy.stats import ranksums  # scipy when a test is run, not when the CLI starts

    result = ranksums(a, b)
    return rnd(float(result.statistic)), rnd(float(result.pvalue)), ""


_APPLIES = {"RTE": "robot-trait errors", "TRE": "task-requirement errors", "RSE": "robot-speed errors",
            "fixed_pct": "errors", "extraneous": "errors"}


def tests(by_key: dict[Key, list[RunRow]]) -> list[dict[str, Any]]:
    """Each pair of explainers, for each operator and Z, on each metric of ``TESTED``."""
    blocks: dict[tuple[str, float], dict[str, list[RunRow]]] = {}
    for key, rows in by_key.items():
        blocks.setdefault((key.operator, key.threshold), {})[key.explainer] = [r for r in rows if not r.error]
    out: list[dict[str, Any]] = []
    for (operator, threshold), by_explainer in sorted(blocks.items()):
        for a, b in combinations(sorted(by_explainer), 2):
            for metric in TESTED:
                xa, xb = values(by_explainer[a], metric), values(by_explainer[b], metric)
                statistic, p, note = wilcoxon(xa, xb, a, b, _APPLIES[metric])
                out.append({"operator": operator, "threshold": threshold, "a": a, "b": b, "metric": metric,
                            "n_a": len(xa), "n_b": len(xb), "statistic": statistic, "p": p, "note": note})
    return out


def summarise(rows: Sequence[RunRow]) -> dict[str, Any]:
    """The whole ``summary.json`` document."""
    by_key = groups(rows)
    ok = [r for r in rows if not r.error]
    return {
        "format": 1,
        "runs": len(rows), "failed": len(rows) - len(ok),
        "runs_with_errors": sum(1 for r in ok if injected(r) > 0),
        "scenarios": len({r.scenario for r in rows}), "seeds": len({r.seed for r in rows}),
        "kinds": sorted({r.kind for r in rows}),
        "explainers": sorted({r.explainer for r in rows}), "operators": sorted({r.operator for r in rows}),
        "thresholds": sorted({r.threshold for r in rows}),
        "groups": [summarise_group(k, g) for k, g in by_key.items()],
        "tests": tests(by_key),
        "paper": PAPER,
    }
