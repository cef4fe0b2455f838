"""The bench's report: ``summary.json``, ``report.md`` and the figures, from the runs' rows.

``write_report(out, rows, planners, bounds, timings, optima)`` is what ``cemrs bench`` calls after its
runs; it only reads the rows (with their gaps), so a report can be rebuilt from a saved
runs.csv. The same rows give the same bytes in every file.
"""

from __future__ import annotations

import json
import os
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from cemrs_bench.rows import BenchRow
from cemrs_bench.summary import summarise, time_to_gap
from cemrs_core.plugin import write_atomic

NO_TRACE = ("No time-to-gap plot: no planner of this bench reports its incumbents over time "
            "(stats `incumbent_seconds`, as `exact` does).")
NO_TRACE_TIMINGS = "No time-to-gap plot: it is made of wall-clock times, which `--no-timings` leaves out."


def write_report(out: Path, rows: Sequence[BenchRow], planners: Sequence[str], bounds: dict[str, float],
                 timings: bool = True, optima: dict[str, float] | None = None) -> list[Path]:
    """Write summary.json, report.md, performance_profile.{pdf,png} and, when it shows
    something, time_to_gap.{pdf,png} into ``out``."""
    from cemrs_bench import plots  # matplotlib when a report is drawn, not when the CLI starts

    summary = summarise(rows, planners, bounds, timings, optima)
    found = time_to_gap(rows) if timings else {}
    traces = {label: found[label] for label in planners if label in found}  # in the order given
    summary["time_to_gap"] = {label: {p: [[round(t, 4), round(g, 6)] for t, g in steps] for p, steps in runs.items()}
                              for label, runs in traces.items()}
    paths = [out / "summary.json", out / "report.md"]
    figures = plots.performance_profile(out / "performance_profile", summary["profile"])
    why_no_trace = NO_TRACE_TIMINGS if not timings else None if traces else NO_TRACE
    if traces:
        sizes = {r.problem: r.size for r in rows}
        figures += plots.time_to_gap(out / "time_to_gap", traces, sizes, _points(rows, planners, set(traces)))
    # derived from runs.csv and rewritten each run, each through a temporary file and a rename
    write_atomic(paths[0], json.dumps(summary, sort_keys=True, indent=2, ensure_ascii=False) + "\n", force=True)
    write_atomic(paths[1], markdown(summary, why_no_trace), force=True)
    return paths + figures


def _points(rows: Sequence[BenchRow], planners: Sequence[str], traced: set[str]) -> list[dict[str, Any]]:
    """Each untraced planner's median seconds and gap to the best plan, per size."""
    out = []
    for label in planners:
        if label in traced:
            continue
        for size in dict.fromkeys(r.size for r in rows):
            mine = [r for r in rows if r.planner == label and r.size == size and r.solved
                    and r.gap_best is not None and r.seconds is not None]
            if mine:
                out.append({"planner": label, "size": size, "seconds": statistics.median(r.seconds or 0 for r in mine),
                            "gap": statistics.median(r.gap_best or 0 for r in mine)})
    return out


def _pct(x: float | None) -> str:
    return "—" if x is None else f"{100 * x:.2f} %"


def _s(x: float | None) -> str:
    return "—" if x is None else f"{x:.2f}"


def _cells(g: dict[str, Any], timings: bool) -> list[str]:
    valid = f"{g['solved']}/{g['problems']}"
    bad = [f"{g[k]} {k}" for k in ("invalid", "infeasible", "failed") if g[k]]
    cells = [valid + (f" ({', '.join(bad)})" if bad else ""),
             _pct(g["gap_best"]["median"]), _pct(g["gap_best"]["worst"]),
             _pct(g["gap_bound"]["median"]), _pct(g["gap_bound"]["worst"])]
    if timings:
        cells += [_s(g["seconds"]["median"]), _s(g["seconds"]["worst"])]
    return [*cells, str(g["time_limit_reached"])]


def _table(first: list[str], groups: Sequence[dict[str, Any]], timings: bool) -> list[str]:
    cols = [*first, "solved", "gap to best: median", "worst", "gap to bound: median", "worst",
            *(["seconds: median", "worst"] if timings else []), "time limit reached"]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for g in groups:
        lines.append("| " + " | ".join([*(str(g[k]) for k in first), *_cells(g, timings)]) + " |")
    return [*lines, ""]


def markdown(summary: dict[str, Any], why_no_trace: str | None) -> str:
    timings = summary["timings"]
    lines = ["# Planner bench", "", *_what_was_run(summary), ""]
    lines += ["## Each planner over every problem", "", *_table(["planner"], summary["overall"], timings)]
    lines += ["## By size", "", *_table(["size", "planner"], summary["by_size"], timings)]
    lines += ["## By family and size", "", *_table(["family", "size", "planner"], summary["groups"], timings)]
    lines += _definitions(timings)
    lines += ["## Performance profile", "",
              "![performance profile](performance_profile.png)", "",
              f"*Performance profile (Dolan and Moré) of the makespan over the {summary['profile']['problems']} "
              "problems some planner solved: for each planner, the share of problems whose checked plan is at "
              "most τ times the best plan any planner found, against τ (on a log axis when it reaches past 1.5). "
              "At τ = 1 it is the share of problems "
              "on which the planner found the best plan (ties count for each); a line that stays below 1 "
              "marks problems the planner did not solve. Also as performance_profile.pdf.*", ""]
    lines += ["## Time to gap", ""]
    if why_no_trace is None:
        lines += ["![time to gap](time_to_gap.png)", "",
                  "*Gap of the best plan found so far to the problem's best plan (of any planner), against the "
                  "seconds since the plan call began (log scale). Thin lines: each run of a planner that "
                  "reports its incumbents (the first step is its hint); thick lines: their median over the "
                  "problems of a size (drawn once more than half have a plan); colour: size. Markers: the "
                  "other planners' median seconds and median gap, per size. An incumbent's makespan is the "
                  "one the planner reports for it (exact: its model's, times rounded down to its resolution). "
                  "Also as time_to_gap.pdf.*", ""]
    else:
        lines += [why_no_trace, ""]
    lines += _problems(summary)
    lines += _failures(summary)
    return "\n".join(lines).rstrip("\n") + "\n"


def _what_was_run(summary: dict[str, Any]) -> list[str]:
    seeds = ", ".join(str(s) for s in summary["seed"])
    out = [f"- planners: {', '.join(summary['planners'])}",
           f"- problems: {summary['problems']} ({', '.join(summary['families'])}; sizes "
           f"{', '.join(summary['sizes'])} robots x tasks); runs: {summary['runs']}; seed {seeds}"]
    proven = sum(p["optimum_proven"] for p in summary["per_problem"])
    bounded = sum(p["bound"] is not None for p in summary["per_problem"])
    out.append(f"- proven lower bounds on {bounded} problems; the best plan found is a proven optimum on {proven}")
    if summary["unsolved"]:
        out.append(f"- solved by no planner: {', '.join(summary['unsolved'])}")
    if summary["bound_above_plan"]:
        out.append("- **a bound above a checked plan** (a stale --bounds file?): "
                   + ", ".join(summary["bound_above_plan"]))
    if summary["timings"]:
        out.append(f"- seconds: wall clock of each plan call, cold, on this machine ({os.cpu_count()} CPUs) under "
                   "its load at the time; they are not comparable across machines, and runs side by side on "
                   "a local cluster share its cores")
    else:
        out.append("- no seconds: --no-timings")
    return out


def _definitions(timings: bool) -> list[str]:
    out = ["*solved*: a plan, checked against the timing semantics; *gap to best*: makespan / the shortest "
           "plan of any planner on the problem − 1; *gap to bound*: makespan / the problem's best proven lower "
           "bound − 1, an upper bound on the distance to the optimum; medians and worsts are over the solved "
           "runs (an unsolved run has no gap); *time limit reached*: runs in which the wall clock, not the "
           "input, shaped the plan (the planner's stats)."]
    if timings:
        out[0] += " *seconds*: wall clock of the plan call."
    return [*out, ""]


def _problems(summary: dict[str, Any]) -> list[str]:
    planners = summary["planners"]
    lines = ["## Every problem", "", "Makespans in seconds; *best bound* from the planner named or the "
             "--bounds file; ✓: the optimum is proven (the best plan within 0.01 % or 0.05 s of the bound, "
             "a planner's proof, or the --bounds file's optimum reached).", "",
             "| problem | size | best bound | " + " | ".join(planners) + " |", "|" + "---|" * (3 + len(planners))]
    for p in summary["per_problem"]:
        bound = "—" if p["bound"] is None else f"{p['bound']:.1f} ({p['bound_from']})" + (
            " ✓" if p["optimum_proven"] else "")
        cells = []
        for label in planners:
            m, status = p["makespan"].get(label), p["status"].get(label)
            cell = "" if status is None else f"{m:.1f}" if m is not None else status
            cells.append(f"**{cell}**" if label in p["best_by"] else cell)
        lines.append(f"| {p['problem']} | {p['size']} | {bound} | " + " | ".join(cells) + " |")
    return [*lines, "", "Bold: the best plan found.", ""]


def _failures(summary: dict[str, Any]) -> list[str]:
    if not summary["failures"]:
        return []
    lines = ["## Failed runs and plans the check refused", ""]
    lines += [f"- {f['problem']}, {f['planner']} ({f['status']}): {f['error']}" for f in summary["failures"]]
    return [*lines, ""]
