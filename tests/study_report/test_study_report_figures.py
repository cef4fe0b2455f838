"""The study's figures as a paper needs them: a column wide, 8 pt text, PDF and PNG, grouped by
operator and explainer, captions that say what each mark is, and figures left out that would show nothing."""

from __future__ import annotations

import csv
import re
from dataclasses import replace

import pytest
from matplotlib.colors import to_hex
from matplotlib.text import Text
from study_report_support import row, sample_rows

from cemrs_core.app import COLUMNS, RunRow, Score
from cemrs_study.plots import figures, save
from cemrs_study.progress_plot import curve
from cemrs_study.report import write_report
from cemrs_study.runner import RunSpec, read_rows, run_one
from cemrs_study.summary import groups, summarise

COLUMNS_BEFORE = (
    "scenario", "kind", "explainer", "operator", "seed", "threshold", "robot_errors", "task_errors", "speed_errors",
    "RTE", "TRE", "RSE", "remaining", "introduced", "repairs", "extraneous", "UE", "IDP", "IDA", "foils", "words",
    "critical", "changing", "changing_wrong", "costly", "costly_wrong", "error")


def two_operators() -> list[RunRow]:
    """The sample runs for operator expectant and again for operator human."""
    rows = sample_rows()
    return rows + [replace(r, operator="human") for r in rows]


def drawn(rows: list[RunRow]):
    return {d.stem: d for d in figures(groups(rows), summarise(rows)["tests"])}


@pytest.fixture(scope="module")
def made():
    return drawn(two_operators())


def texts(fig):
    fig.canvas.draw()  # ticks are made when the figure is drawn: their labels must be 8 pt too
    return [t for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()]


@pytest.mark.parametrize("stem", ["remaining_errors", "fixed_by_question", "repairs_vs_remaining"])
def test_a_column_wide_and_no_text_under_8_pt(made, stem, tmp_path):
    d = made[stem]
    assert d.figure is not None and d.left_out == ""
    assert d.figure.get_size_inches()[0] == pytest.approx(3.5)
    found = texts(d.figure)
    assert len(found) > 10
    small = [(t.get_text(), t.get_fontsize()) for t in found if t.get_fontsize() < 8]
    assert small == []
    pdf, png = save(d, tmp_path)
    assert (pdf.name, png.name) == (f"{stem}.pdf", f"{stem}.png")
    box = re.search(rb"/MediaBox \[ 0 0 ([\d.]+) ([\d.]+) \]", pdf.read_bytes())
    assert box is not None and float(box.group(1)) == pytest.approx(3.5 * 72)  # points: the page is 3.5 in wide
    assert b"CreationDate" not in pdf.read_bytes()


def test_bars_are_grouped_by_operator_an_explainer_each_in_one_colour_everywhere(made):
    fig = made["remaining_errors"].figure
    ax = fig.axes[2]  # (c) TRE: every sample run has task errors
    bars = sorted(ax.patches, key=lambda p: p.get_x())
    assert len(bars) == 4  # two operators x two explainers
    key = {t.get_text(): to_hex(h.get_facecolor()) for t, h in zip(fig.legends[0].get_texts(),
                                                                    fig.legends[0].legend_handles, strict=True)
           if t.get_text() in ("cemrs", "cmaoe")}
    assert [to_hex(b.get_facecolor()) for b in bars] == [key["cemrs"], key["cmaoe"]] * 2
    assert [t.get_text() for t in ax.get_xticklabels()] == ["expectant", "human"]
    # the means: TRE of cemrs 0, 0, 50 and of cmaoe 50, 100, 0
    assert [round(b.get_height(), 4) for b in bars] == [round(50 / 3, 4), 50.0] * 2
    lines = made["fixed_by_question"].figure.legends[0]
    assert {t.get_text(): to_hex(h.get_color()) for t, h in zip(lines.get_texts(), lines.legend_handles,
                                                                 strict=True)} == key


def test_the_curve_is_errors_fixed_after_k_questions_pooled():
    rows = [r for r in sample_rows() if r.explainer == "cemrs"]
    # right after 0..3 questions: 0;3;5;5 + 0;2;3;4 + 0;1;3;3 over 15 injected; the error-free run adds nothing
    assert curve(rows) == pytest.approx([0.0, 40.0, 220 / 3, 80.0])
    s = next(g for g in summarise(rows)["groups"])
    assert curve(rows)[-1] == pytest.approx(100 * s["fixed"]["total"] / s["injected"]["total"])
    # a run that stopped asking counts with what it had; one without the record is left out
    short = [replace(rows[0], foils=1, fixed_after="0;5"), replace(rows[1], fixed_after="")]
    assert curve(short) == [0.0, 100.0]


def test_a_figure_that_would_show_nothing_is_left_out_and_the_report_says_why(tmp_path):
    # every run fixed what it repaired, no more: each point on the dashed line
    rows = [row("cemrs", s, robot=2, left=(s % 2, 0, 0), repairs=2 - s % 2, foils=2, fixed_after=f"0;1;{2 - s % 2}")
            for s in range(3)]
    (tmp_path / "repairs_vs_remaining.png").write_bytes(b"an earlier report's")
    paths = write_report(tmp_path, rows)
    names = [p.name for p in paths]
    assert "repairs_vs_remaining.png" not in names and "repairs_vs_remaining.pdf" not in names
    assert not (tmp_path / "repairs_vs_remaining.png").exists()  # a stale figure would contradict report.md
    assert "fixed_by_question.pdf" in names
    text = (tmp_path / "report.md").read_text()
    assert "](repairs_vs_remaining.png)" not in text
    assert ("- `repairs_vs_remaining` (repairs against remaining errors) is left out: every one of the 3 runs with "
            "injected errors made exactly one repair per error it fixed") in text
    # an older CSV's rows (no record per question): that figure is left out, the others stay
    old = drawn([replace(r, fixed_after="") for r in sample_rows()])
    assert old["fixed_by_question"].figure is None and "`fixed_after`" in old["fixed_by_question"].left_out
    assert old["remaining_errors"].figure is not None and old["repairs_vs_remaining"].figure is not None


def test_captions_say_what_each_mark_is(tmp_path):
    write_report(tmp_path, two_operators())
    text = (tmp_path / "report.md").read_text()
    figures_part = text[text.index("## Figures"):]
    assert figures_part.count("**Figure ") == 3
    for words in ("A bar is the mean", "95% bootstrap confidence interval", "open circles the runs",
                  "Holm-adjusted", r"\*\*\* p < 0.001", "nothing is jittered", "area proportional",
                  "repairs = injected − remaining", "after k questions", "counts with what it had set right"):
        assert words in figures_part, words


def test_no_marker_is_moved_off_its_point(made):
    for stem in ("remaining_errors", "repairs_vs_remaining"):
        for ax in made[stem].figure.axes:
            for points in ax.collections:
                offsets = points.get_offsets()
                if stem == "repairs_vs_remaining":  # (remaining, repairs): whole numbers, drawn where they are
                    assert (offsets == offsets.round()).all()
                else:  # every circle of a bar on the bar's centre line
                    assert len({round(float(x), 9) for x in offsets[:, 0]}) <= 1


def test_runs_record_errors_fixed_after_each_question_and_keep_the_old_columns(tmp_path):
    assert COLUMNS == (*COLUMNS_BEFORE, "fixed_after")
    spec = RunSpec("sar-2", (3, 1, 1), "2", "cemrs", "expectant", 0)
    got = run_one(spec)
    counts = got.fixed_by_question()
    assert not got.error and counts is not None and len(counts) == got.foils + 1 >= 2
    assert counts[0] == 0  # nothing is repaired before the first question
    assert counts[-1] == 5 - (got.remaining - got.introduced)  # the score's fixed errors at the end
    # a CSV written before the column existed still reads, the column empty
    path = tmp_path / "runs.csv"
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=[*COLUMNS_BEFORE, "planner", "budget"], lineterminator="\n")
        writer.writeheader()
        writer.writerow({**{k: v for k, v in got.as_csv().items() if k != "fixed_after"}, "planner": "itags",
                         "budget": "20"})
    assert [r.as_csv() for r in read_rows(path)] == [{**got.as_csv(), "fixed_after": ""}]


def test_a_count_per_question_is_checked_against_the_questions():
    s = Score({"robot": 1, "task": 0, "speed": 0}, {"robot": 0, "task": 0, "speed": 0}, 0, 0, 1, 0, 1, 1)
    fields = {"scenario": "sar-1", "kind": "x", "explainer": "cemrs", "operator": "expectant", "seed": 0,
              "threshold": 0.1, "foils": 2}
    assert RunRow.of(s, **fields, fixed_after=[0, 0, 1]).fixed_after == "0;0;1"
    with pytest.raises(ValueError, match="4 counts for 2 questions"):
        RunRow.of(s, **{**fields, "foils": 2}, fixed_after=[0, 0, 1, 1])
