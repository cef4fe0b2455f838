"""The numbers of a study: per explainer x operator x Z, and paired tests between explainers and operators.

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
from cemrs_study import stats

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
        "called_right_with_error_left": _called_right(ok),
    }
    for metric in ("RTE", "TRE", "RSE", "fixed_pct", "changing_fixed_pct", "costly_fixed_pct", "extraneous", "UE"):
        group[metric] = stat(values(ok, metric))
    for metric in ("foils", "repairs"):
        xs = values(ok, metric)
        group[metric] = {**stat(xs), "total": int(sum(xs))}
    return group


def _called_right(rows: Sequence[RunRow]) -> dict[str, Any]:
    """Runs that ended with an entry of D still wrong in which the operator called D right (IDA 0):
    what IDA hides, since an operator left looking at a wrong plan says so and scores 1."""
    left = [r for r in rows if r.remaining > 0 and r.IDA is not None]
    called = sum(1 for r in left if r.IDA == 0)
    return {"runs": len(left), "called_right": called, "pct": rnd(100.0 * called / len(left)) if left else None}


def _pooled(rows: Sequence[RunRow], field: str) -> dict[str, Any]:
    """Errors of a ``changing``/``costly`` column over the runs that counted them, and how many were fixed."""
    counted = [r for r in rows if getattr(r, field) is not None]
    n = sum(getattr(r, field) or 0 for r in counted)
    fixed = n - sum(getattr(r, f"{field}_wrong") or 0 for r in counted)
    return {"runs": len(counted), "injected": n, "fixed": fixed, "fixed_pct": rnd(100.0 * fixed / n) if n else None}


_APPLIES = {"RTE": "robot-trait errors", "TRE": "task-requirement errors", "RSE": "robot-speed errors",
            "fixed_pct": "errors", "extraneous": "errors"}
PairKey = tuple[str, str, int]  # (scenario, type, seed): runs with the same key worked the same corrupted scenario


def paired_values(rows: Iterable[RunRow], metric: str) -> dict[PairKey, float]:
    """The metric by (scenario, type, seed); a key two runs of one side share pairs with nothing."""
    seen: dict[PairKey, float] = {}
    twice: set[PairKey] = set()
    for r in rows:
        v = VALUES[metric](r)
        if v is None:
            continue
        key = (r.scenario, r.kind, r.seed)
        if key in seen:
            twice.add(key)
        seen[key] = v
    return {k: v for k, v in seen.items() if k not in twice}


def compare(rows_a: Sequence[RunRow], rows_b: Sequence[RunRow], metric: str, a: str, b: str) -> dict[str, Any]:
    """One metric of side a against side b: Wilcoxon signed-rank on the runs that pair, the
    Mann-Whitney U test when none does; the effect and its bootstrap CI (a higher: positive)."""
    xa, xb = values(rows_a, metric), values(rows_b, metric)
    entry: dict[str, Any] = {"metric": metric, "a": a, "b": b, "n_a": len(xa), "n_b": len(xb)}
    empty = next((name for name, xs in ((a, xa), (b, xb)) if not xs), None)
    if empty is not None:
        return {**entry, "paired": False, "test": None, "n": 0, "n_differ": None, "unpaired": len(xa) + len(xb),
                "zero_method": None, **_untested(f"no {empty} run with {_APPLIES[metric]}")}
    pa, pb = paired_values(rows_a, metric), paired_values(rows_b, metric)
    common = sorted(pa.keys() & pb.keys())
    if common:
        ya, yb = [pa[k] for k in common], [pb[k] for k in common]
        outcome = stats.signed_rank(ya, yb)
        unpaired = len(xa) + len(xb) - 2 * len(common)
        entry |= {"paired": True, "n": len(common), "n_differ": sum(1 for x, y in zip(ya, yb, strict=True) if x != y),
                  "unpaired": unpaired, "zero_method": stats.ZERO_METHOD}
    else:
        ya, yb = xa, xb
        outcome = stats.rank_sum(ya, yb)
        entry |= {"paired": False, "n": len(ya) + len(yb), "n_differ": None, "unpaired": len(ya) + len(yb),
                  "zero_method": None}
    got = outcome.as_dict()
    if entry["paired"] and entry["unpaired"] and not got["note"]:
        k = entry["unpaired"]
        got["note"] = f"{k} run{'s' * (k > 1)} without a partner left out"
    return {**entry, **got, "statistic": rnd(got["statistic"]), "p": rnd(got["p"]), "effect": rnd(got["effect"]),
            "effect_ci": None if got["effect_ci"] is None else [rnd(x) for x in got["effect_ci"]],
            "mean_a": rnd(statistics.fmean(ya)), "mean_b": rnd(statistics.fmean(yb))}


def _untested(note: str) -> dict[str, Any]:
    return {"p_method": "", "statistic": None, "p": None, "effect": None, "effect_name": None, "effect_ci": None,
            "effect_ci_method": "", "mean_a": None, "mean_b": None, "note": note}


def _family(entries: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Holm's correction across the metrics of one comparison (one table); marks on the adjusted p."""
    for entry, adjusted in zip(entries, stats.holm([e["p"] for e in entries]), strict=True):
        entry["p_holm"] = rnd(adjusted)
        entry["mark"] = stats.mark(entry["p_holm"])
    return entries


def tests(by_key: dict[Key, list[RunRow]]) -> list[dict[str, Any]]:
    """Each pair of explainers for each operator and Z, then each pair of operators for each
    explainer and Z, on each metric of ``TESTED``; Holm's correction within each pair's metrics."""
    ok = {k: [r for r in rows if not r.error] for k, rows in by_key.items()}
    out: list[dict[str, Any]] = []
    for compared in ("explainers", "operators"):
        blocks: dict[tuple[str, float], dict[str, list[RunRow]]] = {}
        for key, rows in ok.items():
            held, side = (key.operator, key.explainer) if compared == "explainers" else (key.explainer, key.operator)
            blocks.setdefault((held, key.threshold), {})[side] = rows
        for (held, threshold), sides in sorted(blocks.items()):
            fixed = {"operator": held, "explainer": None} if compared == "explainers" else \
                {"operator": None, "explainer": held}
            for a, b in combinations(sorted(sides), 2):
                out += _family([{"compared": compared, **fixed, "threshold": threshold,
                                 **compare(sides[a], sides[b], metric, a, b)} for metric in TESTED])
    return out


def summarise(rows: Sequence[RunRow]) -> dict[str, Any]:
    """The whole ``summary.json`` document."""
    by_key = groups(rows)
    ok = [r for r in rows if not r.error]
    return {
        "format": 2,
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
