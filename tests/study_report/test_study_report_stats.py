"""The study's statistics, checked by hand: Holm, the marks, Wilcoxon p on known pairings, effect
sizes, the pairing of runs, operators compared, and the same CSV giving the same report bytes."""

from __future__ import annotations

import csv
import json
from dataclasses import replace

import numpy as np
import pytest
from scipy.stats import mannwhitneyu, wilcoxon
from study_report_support import row, sample_rows

from cemrs_study import stats
from cemrs_study.report import markdown
from cemrs_study.runner import CSV_COLUMNS, read_rows
from cemrs_study.summary import summarise


def test_holm_on_a_hand_worked_example():
    # sorted: 0.005 x 4 = 0.02, 0.01 x 3 = 0.03, 0.03 x 2 = 0.06, 0.04 x 1 = 0.04 -> raised to 0.06
    assert stats.holm([0.01, 0.04, 0.03, 0.005]) == pytest.approx([0.03, 0.06, 0.06, 0.02])
    # a test that did not run is not in the family: m = 2 here
    assert stats.holm([0.02, None, 0.5]) == [pytest.approx(0.04), None, 0.5]
    assert stats.holm([0.4, 0.6]) == [0.8, 0.8]  # 0.4 x 2, then max(0.8, 0.6)
    assert stats.holm([0.7, 0.9]) == [1.0, 1.0]  # capped at 1
    assert stats.holm([]) == []


def test_marks_are_the_papers_on_the_adjusted_p():
    got = [stats.mark(p) for p in (0.0009, 0.001, 0.0099, 0.01, 0.033, 0.0499, 0.05, 0.8, None)]
    assert got == ["***", "**", "**", "*", "*", "*", "n.s.", "n.s.", None]


@pytest.mark.parametrize(("a", "b", "p", "w", "r"), [
    # six pairs, every difference positive and distinct: 2 x (1/64) of the sign assignments
    ([1, 2, 3, 4, 5, 6], [0] * 6, 2 / 64, 0, 1.0),
    # d = -1, 2, 3, 4, 5: R- = 1, R+ = 14; R+ >= 14 in 2 of 32 assignments, two-sided 4/32
    ([0, 2, 3, 4, 5], [1, 0, 0, 0, 0], 4 / 32, 1, 13 / 15),
    # Pratt: the zero takes rank 1, the rest ranks 2..6 all positive: p 2/32, r = 20/21
    ([0, 2, 3, 4, 5, 6], [0, 1, 1, 1, 1, 1], 2 / 32, 0, 20 / 21),
    # ties: |d| = 1, 1, 2 get ranks 1.5, 1.5, 3; R+ = 4.5 >= in 3 of 8 assignments, <= in 7 of 8
    ([0, 1, 2], [1, 0, 0], 0.75, 1.5, 0.5),
])
def test_wilcoxon_p_on_known_pairings(a, b, p, w, r):
    got = stats.signed_rank(a, b)
    assert (got.test, got.p, got.statistic) == ("wilcoxon", pytest.approx(p), w)
    assert got.effect == pytest.approx(r)
    assert got.effect_ci is not None and got.effect_ci[0] <= got.effect <= got.effect_ci[1]


def test_exact_p_is_scipys_permutation_p_with_ties_and_zeros():
    rng = np.random.default_rng(7)
    for n in [*rng.integers(2, 9, size=20), 11]:  # scipy enumerates every sign assignment up to 13 pairs
        d = rng.integers(-3, 4, size=n) * rng.choice([1.0, 0.5], size=n)
        if not d.any():
            continue
        ref = wilcoxon(d, zero_method="pratt")
        r_plus, p = stats.signed_rank_p(d)
        assert p == pytest.approx(ref.pvalue, abs=1e-12), d
        assert stats.signed_rank(list(d), [0.0] * n).statistic == pytest.approx(ref.statistic)


def test_every_pair_equal_is_not_tested():
    got = stats.signed_rank([3, 5], [3, 5])
    assert (got.p, got.effect, got.note) == (None, None, "every pair is equal (2 pairs)")


def test_rank_sum_and_cliffs_delta():
    got = stats.rank_sum([1, 2, 3], [4, 5, 6])
    assert (got.test, got.statistic, got.p, got.effect) == ("mannwhitneyu", 0, pytest.approx(2 / 20), -1.0)
    # of the 4 comparisons 2 > 1 wins, 2 = 2 ties, 0 < 1 and 0 < 2 lose: delta = (1 - 2) / 4
    got = stats.rank_sum([2, 0], [1, 2])
    assert got.effect == pytest.approx(-0.25)
    assert got.p == pytest.approx(mannwhitneyu([2, 0], [1, 2]).pvalue)


def test_bootstrap_interval_is_seeded():
    a, b = [5, 1, 4, 8, 2, 9, 3], [4, 2, 1, 5, 2, 3, 3]
    first, second = stats.signed_rank(a, b), stats.signed_rank(a, b)
    assert first.effect_ci == second.effect_ci and first.ci_method == "BCa"
    low, high = first.effect_ci
    assert -1 <= low < first.effect < high <= 1


def test_explainers_pair_on_scenario_and_seed():
    tests = {t["metric"]: t for t in summarise(sample_rows())["tests"]}
    rte = tests["RTE"]  # cemrs 0, 50, 0 against cmaoe 100, 100, 100: d = -100, -50, -100
    assert (rte["compared"], rte["operator"], rte["explainer"], rte["paired"], rte["test"]) == (
        "explainers", "expectant", None, True, "wilcoxon")
    assert (rte["n"], rte["n_differ"], rte["unpaired"], rte["zero_method"]) == (3, 3, 0, "pratt")
    # ranks 1, 2.5, 2.5 all negative: R+ = 0 in 1 of 8 assignments, two-sided 2/8; r = -6/6
    assert (rte["p"], rte["statistic"], rte["effect"]) == (0.25, 0.0, -1.0)
    fixed = tests["fixed_pct"]  # 100, 80, 60 against 40, 0, 40: d = 60, 80, 20, exact 2/8
    assert (fixed["p"], fixed["effect"], fixed["mean_a"], fixed["mean_b"]) == (0.25, 1.0, 80.0, 26.6667)
    for t in tests.values():
        for key in ("metric", "a", "b", "paired", "test", "n", "statistic", "p", "p_holm", "effect", "effect_ci",
                    "mark"):
            assert key in t, key


def test_runs_that_do_not_pair_get_the_rank_sum_test():
    rows = [replace(r, seed=r.seed + 10) if r.explainer == "cmaoe" else r for r in sample_rows()]
    fixed = next(t for t in summarise(rows)["tests"] if t["metric"] == "fixed_pct")
    assert (fixed["paired"], fixed["test"], fixed["n"], fixed["effect_name"]) == (False, "mannwhitneyu", 6,
                                                                                  "Cliff's delta")
    assert fixed["p"] == pytest.approx(mannwhitneyu([100, 80, 60], [40, 0, 40]).pvalue, rel=1e-5)
    assert fixed["effect"] == 1.0  # every cemrs run fixed more than every cmaoe run


def test_a_failed_run_leaves_its_partner_out():
    rows = sample_rows()
    rows[0] = replace(rows[0], error="boom")  # cemrs, seed 0
    fixed = next(t for t in summarise(rows)["tests"] if t["metric"] == "fixed_pct")
    assert (fixed["paired"], fixed["n"], fixed["unpaired"]) == (True, 2, 1)
    assert fixed["note"] == "1 run without a partner left out"


def _six_seeds() -> list:
    """cemrs fixes every robot-trait error; cmaoe leaves 1..6 of 6: both tested metrics p = 2/64."""
    out = [row("cemrs", s, robot=6, repairs=6) for s in range(6)]
    return out + [row("cmaoe", s, robot=6, left=(s + 1, 0, 0), repairs=5 - s) for s in range(6)]


def test_holm_across_the_metrics_of_a_table_turns_p_0031_into_ns():
    tests = {t["metric"]: t for t in summarise(_six_seeds())["tests"]}
    for metric in ("RTE", "fixed_pct"):
        assert tests[metric]["p"] == pytest.approx(2 / 64, rel=1e-5)
        assert tests[metric]["p_holm"] == pytest.approx(4 / 64, rel=1e-5)  # two tests ran: m = 2
        assert tests[metric]["mark"] == "n.s."
    assert tests["TRE"]["p_holm"] is None and tests["TRE"]["mark"] is None
    assert tests["extraneous"]["note"] == "every pair is equal (6 pairs)"
    text = markdown(summarise(_six_seeds()))
    assert "| RTE% | Wilcoxon | 6 pairs (6 differ) | 0.0 | 58.3 | W = 0 | 0.0312 | 0.0625 | n.s. | r = −1.00" in text


def test_operators_are_compared_too():
    rows = sample_rows() + [replace(r, operator="human") for r in sample_rows()]
    tests = summarise(rows)["tests"]
    ops = [t for t in tests if t["compared"] == "operators"]
    assert {(t["explainer"], t["operator"], t["a"], t["b"]) for t in ops} == {
        ("cemrs", None, "expectant", "human"), ("cmaoe", None, "expectant", "human")}
    assert all(t["note"].startswith("every pair is equal") for t in ops if t["test"])  # the same runs
    text = markdown(summarise(rows))
    assert "### Operators compared" in text and "#### expectant vs human (explainer cmaoe)" in text


def test_ida_says_what_it_rewards_and_the_share_called_right():
    s = summarise(sample_rows())
    # runs with an error left: cemrs seeds 1 and 2 (IDA 0: called right), cmaoe all three (IDA 0, 1, 0)
    cemrs, cmaoe = (next(g for g in s["groups"] if g["explainer"] == e) for e in ("cemrs", "cmaoe"))
    assert cemrs["called_right_with_error_left"] == {"runs": 2, "called_right": 2, "pct": 100.0}
    assert cmaoe["called_right_with_error_left"] == {"runs": 3, "called_right": 2, "pct": rnd_pct(2, 3)}
    text = markdown(s)
    assert "an explainer that leads to no repairs scores high" in text
    assert "| … runs ending with an error left that the operator called right, % (of those runs) | 100.0 (2/2) | " \
           "66.7 (2/3) |" in text
    assert "* p < 0.05, ** p < 0.01, *** p < 0.001, n.s. otherwise" in text


def rnd_pct(k: int, n: int) -> float:
    return float(f"{100 * k / n:.6g}")


def _write_csv(path, rows) -> None:
    with path.open("w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=CSV_COLUMNS)
        writer.writeheader()
        for r in rows:
            writer.writerow({**r.as_csv(), "planner": "itags", "budget": "20"})


def test_same_csv_same_report_bytes(tmp_path):
    rows = sample_rows() + [replace(r, operator="human") for r in sample_rows()]
    _write_csv(tmp_path / "a.csv", rows)
    _write_csv(tmp_path / "b.csv", list(reversed(rows)))
    # what write_report writes into summary.json and report.md (its figures are another test's)
    one, two = (summarise(read_rows(tmp_path / name)) for name in ("a.csv", "b.csv"))
    assert json.dumps(one, sort_keys=True, indent=2) == json.dumps(two, sort_keys=True, indent=2)
    assert markdown(one).encode() == markdown(two).encode()
    tests = one["tests"]
    assert any(t["effect_ci_method"] == "BCa" for t in tests)  # a bootstrap that resampled, not only points
    assert all(t["effect_ci"] is None or len(t["effect_ci"]) == 2 for t in tests)
