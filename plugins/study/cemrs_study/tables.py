"""report.md's tables of tests (``summary["tests"]``) and its sentence on what IDA rewards."""

from __future__ import annotations

from itertools import groupby
from typing import Any

from cemrs_study import stats
from cemrs_study.summary import METRIC_WORDS

IDA_WORDS = (
    "**What IDA rewards.** IDA counts a run right when the operator's final verdict on D (it looks right, or "
    "not) matches whether D equals D\\* at the end. An operator whose explainer led to no repairs is still "
    "looking at a plan that looks wrong, says so, and is right: an explainer that leads to no repairs scores "
    "high. One who repaired the errors that change S sees the plan it expected and calls D right, though "
    "errors that change no plan remain, and scores 0. Read IDA beside the row under it: of the runs that "
    "ended with an error left in D, the share in which the operator called D right.")


def called_right_cell(group: dict[str, Any]) -> str:
    """'pct (called right / runs with an error left)', or '—' when no run ended with an error."""
    c = group.get("called_right_with_error_left") or {}
    return "—" if not c.get("runs") else f"{c['pct']:.1f} ({c['called_right']}/{c['runs']})"


def _intro() -> list[str]:
    marks = ", ".join(f"{m} p < {limit:g}" for limit, m in reversed(stats.MARKS))
    return [
        "Runs pair when they worked the same corrupted scenario: explainers are compared on runs of the same "
        "scenario type, seed, operator and Z, operators on runs of the same scenario type, seed, explainer and "
        "Z. (The paper compared 11 people per explainer, unpaired; our explainers see the same scenarios.)", "",
        "- **Paired runs**: the Wilcoxon signed-rank test on the per-run differences (first minus second), "
        "two-sided. Zero differences (a pair with the same value, common here) are handled by Pratt's method "
        "(`zero_method=\"pratt\"`): ranked with the others, then left out of the rank sums, which is more "
        "conservative than dropping them before ranking. Tied differences share their average rank, and the "
        "p is exact, conditional on the ties and zeros: R+ over every assignment of signs (what "
        "`scipy.stats.wilcoxon`'s permutation test gives; scipy enumerates them only up to 13 pairs). "
        f"Beyond {stats.EXACT_PAIRS} pairs, scipy's normal approximation. W is the smaller of R+ and R−.",
        "- **Runs that do not pair** (none of the other side worked the same scenario and seed: a CSV of "
        "another design) get the Mann-Whitney U test (rank-sum, `scipy.stats.mannwhitneyu`, two-sided; "
        "exact up to 8 runs a side without ties, else the normal approximation with tie and continuity "
        "corrections). U is the first side's. When only some runs lack a partner, the pairs are tested and "
        "the rest left out (the note says how many).",
        "- **Effect sizes**, positive when the first side's values are higher: for the Wilcoxon test the "
        "matched-pairs rank-biserial r = (R+ − R−) / (the sum of all ranks, the zeros' included), so pairs "
        "with no difference pull r towards 0; for the rank-sum test Cliff's delta (P(a > b) − P(a < b), the "
        "rank-biserial 2U / (n₁n₂) − 1). Each has a 95% bootstrap CI (`scipy.stats.bootstrap`, BCa, "
        f"{stats.BOOTSTRAP_RESAMPLES} resamples of the pairs or of each side, seed {stats.BOOTSTRAP_SEED}: "
        "the same runs give the same interval); where BCa is undefined because every resample gives the "
        "same effect, the percentile interval, then one point. A bootstrap of a few pairs cannot reach past "
        "the values seen: [−1.00, −1.00] from six pairs says every resample went the same way, not that the "
        "effect is known exactly.",
        "- **Holm's step-down correction** across the metrics of each table (one pair compared, at one "
        "operator or explainer and Z; the tests that ran). The marks are the paper's, on the Holm-adjusted "
        f"p: {marks}, n.s. otherwise. Lower is better for RTE, TRE, RSE and extraneous corrections; higher "
        "for errors fixed.", ""]


def _p(p: float | None) -> str:
    return "—" if p is None else f"{p:.3g}"


def _mean(x: float | None, metric: str) -> str:
    return "—" if x is None else f"{x:.2f}" if metric == "extraneous" else f"{x:.1f}"


def _effect(t: dict[str, Any]) -> str:
    if t["effect"] is None:
        return "—"
    symbol = "r" if t["test"] == "wilcoxon" else "δ"
    ci = "" if t["effect_ci"] is None else f" [{t['effect_ci'][0]:.2f}, {t['effect_ci'][1]:.2f}]"
    return f"{symbol} = {t['effect']:.2f}{ci}".replace("-", "−")


def _row(t: dict[str, Any]) -> str:
    test = "—" if t["test"] is None else "Wilcoxon" if t["paired"] else "Mann-Whitney U"
    n = f"{t['n']} pairs ({t['n_differ']} differ)" if t["paired"] else f"{t['n_a']} / {t['n_b']}"
    statistic = "—" if t["statistic"] is None else f"{'W' if t['paired'] else 'U'} = {t['statistic']:g}"
    p = t["note"] if t["p"] is None else _p(t["p"]) + (f" ({t['note']})" if t["note"] else "")
    return (f"| {METRIC_WORDS[t['metric']]} | {test} | {n} | {_mean(t['mean_a'], t['metric'])} | "
            f"{_mean(t['mean_b'], t['metric'])} | {statistic} | {p} | {_p(t.get('p_holm'))} | {t['mark'] or '—'} | "
            f"{_effect(t)} |")


def tests_section(summary: dict[str, Any]) -> list[str]:
    """'## Paired tests': the method in words, then a table per pair compared, explainers then operators."""
    several_z = len(summary["thresholds"]) > 1
    out = ["## Paired tests", "", *_intro()]
    for compared, held in (("explainers", "operator"), ("operators", "explainer")):
        out += [f"### {compared.capitalize()} compared", ""]
        mine = [t for t in summary["tests"] if t.get("compared", "explainers") == compared]
        if not mine:
            out += [f"Only one {compared[:-1]} was run: nothing to compare.", ""]
            continue
        for (fixed, z, a, b), table in groupby(mine, key=lambda t: (t[held], t["threshold"], t["a"], t["b"])):
            where = ", ".join([f"{held} {fixed}"] + ([f"Z = {z:g}"] if several_z else []))
            out += [f"#### {a} vs {b} ({where})", "",
                    f"| metric | test | n | mean {a} | mean {b} | statistic | p | p (Holm) | mark | "
                    "effect [95% CI] |", "|---|---|---|---|---|---|---|---|---|---|"]
            out += [_row(t) for t in table] + [""]
    return out
