"""write_report on hand-made rows: the numbers, the tests, the files and their bytes."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest
from PIL import Image
from scipy.stats import wilcoxon
from study_report_support import row, sample_rows

from cemrs_study.report import markdown, unfixed, write_report
from cemrs_study.summary import fixed_pct, rnd, summarise


@pytest.fixture
def rows():
    return sample_rows()


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """One report of the sample rows, shared: drawing the figures is the slow part."""
    out = tmp_path_factory.mktemp("report")
    return out, write_report(out, sample_rows())


FIGURES = ["remaining_errors", "fixed_by_question", "repairs_vs_remaining"]
NAMES = ["summary.json", "report.md", *(f"{stem}.{ext}" for stem in FIGURES for ext in ("pdf", "png"))]


def group(summary, explainer, threshold=0.1):
    return next(g for g in summary["groups"] if (g["explainer"], g["threshold"]) == (explainer, threshold))


def test_the_report_and_each_figure_as_pdf_and_png_are_written(written, rows):
    _, paths = written
    assert [p.name for p in paths] == NAMES
    assert all(p.is_file() and p.stat().st_size > 0 for p in paths)
    assert json.loads(paths[0].read_text()) == summarise(rows)


def test_summary_numbers_match_a_hand_count(rows):
    s = summarise(rows)
    assert (s["runs"], s["failed"], s["runs_with_errors"], s["scenarios"], s["seeds"]) == (8, 0, 6, 2, 3)
    cemrs, cmaoe = group(s, "cemrs"), group(s, "cmaoe")
    assert cemrs["injected"] == {"robot": 6, "task": 6, "speed": 3, "total": 15}
    assert cemrs["fixed"] == {"robot": 5, "task": 5, "speed": 2, "total": 12}
    assert cmaoe["fixed"] == {"robot": 0, "task": 3, "speed": 1, "total": 4}
    # fixed %: cemrs 100, 80, 60; cmaoe 40, 0, 40 (the runs without errors do not count)
    assert cemrs["fixed_pct"] == {"n": 3, "mean": 80.0, "sd": 20.0}
    assert cmaoe["fixed_pct"] == {"n": 3, "mean": rnd(80 / 3), "sd": rnd(23.0940108)}
    # RTE: cemrs 0, 50, 0; cmaoe 100 each
    assert cemrs["RTE"] == {"n": 3, "mean": rnd(50 / 3), "sd": rnd(28.8675135)}
    assert cmaoe["RTE"] == {"n": 3, "mean": 100.0, "sd": 0.0}
    assert cmaoe["remaining_pct"] == {"robot": 100.0, "task": 50.0, "speed": rnd(200 / 3)}
    # extraneous per scenario with errors: cemrs 0, 1, 1; cmaoe 4, 3, 3
    assert cemrs["extraneous"]["mean"] == rnd(2 / 3) and cmaoe["extraneous"]["mean"] == rnd(10 / 3)
    # UE = repairs / fixed: cemrs 5/5, 5/4, 4/3; cmaoe 6/2, (nothing fixed), 5/2
    assert cemrs["UE"]["mean"] == rnd((1 + 1.25 + 4 / 3) / 3)
    assert cmaoe["UE"] == {"n": 2, "mean": 2.75, "sd": rnd(0.35355339)}
    # IDP over every run: seed 0 wrong, seeds 1, 2 and the error-free run right; IDA 1, 0, 0 and 1
    assert (cemrs["IDP_pct"], cemrs["IDA_pct"]) == (75.0, 50.0)
    assert (cmaoe["IDP_pct"], cmaoe["IDA_pct"]) == (75.0, 50.0)
    assert cemrs["foils"]["total"] == 9 and cemrs["repairs"]["total"] == 14
    assert cemrs["runs"] == 4 and cemrs["runs_with_errors"] == 3


def test_fixed_pct_is_over_all_injected_errors():
    assert fixed_pct(row("x", 0, robot=2, task=2, speed=1, left=(1, 1, 0))) == 60.0
    assert fixed_pct(row("x", 0)) is None


@pytest.mark.parametrize(("metric", "a", "b"), [
    ("RTE", [0, 50, 0], [100, 100, 100]),
    ("TRE", [0, 0, 50], [50, 100, 0]),
    ("RSE", [0, 0, 100], [0, 100, 100]),
    ("fixed_pct", [100, 80, 60], [40, 0, 40]),
    ("extraneous", [0, 1, 1], [4, 3, 3]),
])
def test_wilcoxon_is_scipys_signed_rank_on_the_same_pairs(rows, metric, a, b):
    test = next(t for t in summarise(rows)["tests"] if t["metric"] == metric)
    expected = wilcoxon(a, b, zero_method="pratt")  # a[i], b[i]: the two explainers on seed i
    assert (test["a"], test["b"], test["n_a"], test["n_b"], test["note"]) == ("cemrs", "cmaoe", 3, 3, "")
    assert (test["paired"], test["test"], test["n"]) == (True, "wilcoxon", 3)
    assert test["statistic"] == pytest.approx(expected.statistic, rel=1e-5)
    assert test["p"] == pytest.approx(expected.pvalue, rel=1e-5)


def test_no_test_when_a_side_is_empty_or_every_value_is_equal():
    rows = [row("cemrs", s, robot=1, left=(0, 0, 0), repairs=1) for s in range(2)]
    rows += [row("cmaoe", s, robot=1, task=1, left=(0, 0, 0), repairs=2) for s in range(2)]
    tests = {t["metric"]: t for t in summarise(rows)["tests"]}
    assert tests["TRE"]["p"] is None and tests["TRE"]["note"] == "no cemrs run with task-requirement errors"
    assert tests["RSE"]["note"] == "no cemrs run with robot-speed errors"
    assert tests["RTE"]["statistic"] is None and tests["RTE"]["note"] == "every pair is equal (2 pairs)"


def test_same_rows_same_bytes_whatever_their_order(tmp_path, written, rows):
    again = write_report(tmp_path, list(reversed(rows)))
    for a, b in zip(written[1], again, strict=True):
        assert a.read_bytes() == b.read_bytes(), a.name


@pytest.mark.parametrize("name", [f"{stem}.png" for stem in FIGURES])
def test_figures_are_real_images(written, name):
    with Image.open(written[0] / name) as image:
        image.load()
        assert image.format == "PNG"
        assert image.width >= 600 and image.height >= 400
        grey = image.convert("L")
        low, high = grey.getextrema()
        assert high - low > 100
        assert len(grey.getcolors(maxcolors=1 << 16) or []) > 20  # drawn, not a flat field
        assert "Software" not in image.info  # nothing in the file changes from one machine or day to the next


def test_report_sets_our_numbers_beside_the_paper(written):
    text = (written[0] / "report.md").read_text()
    for figure in ("62.7 ± 23.5", "29.5 ± 9.4", "1.33 ± 0.60", "5.24 ± 5.63", "77.3", "69.7", "18.2", "22.7"):
        assert figure in text
    assert "| errors fixed, % of injected (mean ± sd) | 80.0 ± 20.0 (n=3) | 26.7 ± 23.1 (n=3) |" in text
    p = wilcoxon([0, 50, 0], [100, 100, 100], zero_method="pratt").pvalue
    assert f"| RTE% | Wilcoxon | 3 pairs (3 differ) | 16.7 | 100.0 | W = 0 | {p:.3g} |" in text
    assert "cmaoe leaves 100% of robot-trait errors unfixed (6 of 6 injected, over 3 runs with errors)" in text
    assert "](remaining_errors.png)" in text and "](repairs_vs_remaining.png)" in text
    assert "repairs = injected − remaining" in text


def test_note_names_only_kinds_mostly_unfixed(rows):
    assert unfixed(summarise(rows)) == [
        "cmaoe leaves 100% of robot-trait errors unfixed (6 of 6 injected, over 3 runs with errors)."]
    fixed_all = [row("cemrs", s, robot=2, left=(0, 0, 0), repairs=2) for s in range(3)]
    assert unfixed(summarise(fixed_all)) == []


def test_failed_runs_are_counted_and_left_out(rows):
    failed = replace(rows[0], error="planner 'itags' failed: boom", seed=9)
    s = summarise([*rows, failed])
    assert s["failed"] == 1 and group(s, "cemrs")["failed"] == 1
    assert group(s, "cemrs")["fixed_pct"] == group(summarise(rows), "cemrs")["fixed_pct"]
    scored = sum(1 for r in rows if r.explainer == "cemrs")
    assert f"- cemrs / expectant / Z = 0.1: {scored} runs scored (1 more failed), " in markdown(s)


def test_each_threshold_is_a_group_of_its_own(rows):
    more = rows + [replace(r, threshold=0.3) for r in rows]
    s = summarise(more)
    assert s["thresholds"] == [0.1, 0.3]
    assert [(g["explainer"], g["threshold"]) for g in s["groups"]] == [
        ("cemrs", 0.1), ("cmaoe", 0.1), ("cemrs", 0.3), ("cmaoe", 0.3)]
    assert len(s["tests"]) == 10
    text = markdown(s)
    assert "### operator expectant, Z = 0.3" in text
    assert "cmaoe at Z = 0.3 leaves 100% of robot-trait errors unfixed" in text


def test_rounding_is_stable():
    assert rnd(-0.0) == 0.0 and str(rnd(-0.0)) == "0.0"
    assert rnd(float("nan")) is None and rnd(None) is None
    assert rnd(1 / 3) == 0.333333 and rnd(1.23456789e-9) == 1.23457e-9
