"""The bench's numbers from rows a test writes: gaps, the profile, families, bounds files."""

from __future__ import annotations

from pathlib import Path

import pytest
from bench_support import cemrs, error_line

from cemrs_bench.problems import family_of
from cemrs_bench.rows import BenchRow, as_csv, parse
from cemrs_bench.summary import load_bounds, profile, rho, summarise, time_to_gap, with_gaps


def row(problem: str, planner: str, status: str = "solved", makespan: float | None = None, **kw: object) -> BenchRow:
    return BenchRow(problem, "fam", "4x7", planner, planner, 0, status, makespan, **kw)  # type: ignore[arg-type]


RUNS = [row("p1", "a", makespan=100.0), row("p1", "b", makespan=110.0, lower_bound=95.0),
        row("p2", "a", makespan=200.0), row("p2", "b", "failed", error="boom"),
        row("p3", "a", "infeasible"), row("p3", "b", "invalid", error="the check: ...")]


def test_gaps_are_to_the_best_plan_and_the_best_bound() -> None:
    got = {(r.problem, r.planner): r for r in with_gaps(RUNS, {"p2": 150.0})}
    assert got[("p1", "a")].gap_best == 0 and got[("p1", "b")].gap_best == pytest.approx(0.1)
    assert got[("p1", "a")].gap_bound == pytest.approx(100 / 95 - 1)
    assert got[("p2", "a")].gap_bound == pytest.approx(200 / 150 - 1)
    assert got[("p2", "b")].gap_best is None and got[("p3", "b")].gap_best is None


def test_the_profile_counts_an_unsolved_problem_as_never_within_any_factor() -> None:
    prof = profile(with_gaps(RUNS, {}), ["a", "b"])
    assert prof["problems"] == 2  # p3: no planner solved it
    assert prof["ratios"] == {"a": [1.0, 1.0], "b": [1.1, None]}
    assert rho(prof["ratios"]["b"], 1.0) == 0 and rho(prof["ratios"]["b"], 1.1) == 0.5
    assert rho(prof["ratios"]["b"], 100) == 0.5 and rho(prof["ratios"]["a"], 1.0) == 1


def test_the_summary_counts_each_status_and_names_the_unsolved() -> None:
    s = summarise(with_gaps(RUNS, {}), ["a", "b"], {})
    b = next(g for g in s["overall"] if g["planner"] == "b")
    assert (b["solved"], b["failed"], b["invalid"], b["infeasible"]) == (1, 1, 1, 0)
    assert s["unsolved"] == ["p3"] and [f["problem"] for f in s["failures"]] == ["p2", "p3"]


def test_time_to_gap_follows_the_best_plan_so_far_to_the_end_of_the_call() -> None:
    runs = [row("p1", "x", makespan=100.0, seconds=5.0, incumbents=((1.0, 130.0), (2.0, 140.0), (3.0, 100.0))),
            row("p1", "y", makespan=104.0)]
    assert time_to_gap(runs) == {"x": {"p1": [[1.0, pytest.approx(0.3)], [3.0, 0.0], [5.0, 0.0]]}}


def test_a_row_reads_back_as_it_was_written() -> None:
    r = row("p1", "x", makespan=100.12345, seconds=1.5, time_limit_reached=True, optimal=False,
            incumbents=((0.5, 120.0), (1.0, 100.12345)), error="a, b")
    back = parse(as_csv(r))
    assert back.makespan == 100.1235 and back.incumbents == ((0.5, 120.0), (1.0, 100.1235))
    assert back.time_limit_reached is True and back.optimal is False and back.error == "a, b"


@pytest.mark.parametrize(("name", "family"), [("districts-10x20-seed3", "districts"), ("sar-2", "sar"),
                                              ("grid-4x7-seed0", "grid"), ("my_town", "my_town")])
def test_a_problem_family_is_its_name_without_size_and_seed(name: str, family: str) -> None:
    assert family_of(name) == family


@pytest.mark.parametrize("text", ['[1, 2]', '{"p": 3}', '{"p": {"optimum": -1}}', '{"p": {"bound": "x"}}'])
def test_a_bounds_file_that_is_not_problem_to_bound_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                                text: str) -> None:
    bounds = tmp_path / "b.json"
    bounds.write_text(text)
    line = error_line(cemrs(capsys, "bench", "--planner", "itags", "sar-1", "--bounds", str(bounds),
                            "-o", str(tmp_path / "o")))
    assert str(bounds) in line and "expected" in line


def test_a_bounds_file_gives_its_bound_and_its_optimum_and_a_plan_reaching_it_is_proven(tmp_path: Path) -> None:
    path = tmp_path / "optima.json"  # a bound of 99.5 alone would prove nothing
    path.write_text('{"p1": {"optimum": 100.03, "bound": 99.5, "by": "exact"}, "p2": {"bound": 150}}')
    bounds, optima = load_bounds(path)
    assert bounds == {"p1": 99.5, "p2": 150.0} and optima == {"p1": 100.03}
    runs = with_gaps([row("p1", "a", makespan=100.03), row("p2", "a", makespan=200.0)], bounds)
    got = {p["problem"]: p for p in summarise(runs, ["a"], bounds, optima=optima)["per_problem"]}
    assert got["p1"]["optimum_proven"] and not got["p2"]["optimum_proven"]
    assert got["p1"]["bound_from"] == "--bounds"
