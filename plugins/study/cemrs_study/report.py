"""The study's report: ``summary.json``, ``report.md`` and the figures (PDF and PNG), from the runs' rows.

``write_report(out, rows)`` is what ``cemrs study`` calls after its runs; it only reads the
rows, so a report can be rebuilt from a saved ``runs.csv`` (``runner.read_rows``). The same
rows give the same bytes in every file.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from cemrs_core.app import RunRow
from cemrs_core.plugin import write_atomic
from cemrs_study.summary import KINDS, PAPER, groups, summarise
from cemrs_study.tables import IDA_WORDS, called_right_cell, tests_section

# A kind of error is "mostly unfixed" by an explainer when more than this share of it remains.
UNFIXED_PCT = 75.0
_KIND_FIELD = {metric: field.split("_")[0] for metric, field, _ in KINDS}
_KIND_WORDS = {metric: words for metric, _, words in KINDS}

if TYPE_CHECKING:
    from cemrs_study.plots import Drawn


def write_report(out: Path, rows: Sequence[RunRow]) -> list[Path]:
    """Write summary.json, report.md and each figure that shows something (STEM.pdf, STEM.png) into ``out``."""
    from cemrs_study import plots  # matplotlib when a report is drawn, not when the CLI starts

    out.mkdir(parents=True, exist_ok=True)
    summary = summarise(rows)
    drawn = plots.figures(groups(rows), summary["tests"])
    paths = [out / "summary.json", out / "report.md"]
    # Derived from runs.csv and rewritten each run, each through a temporary file and a rename.
    write_atomic(paths[0], json.dumps(summary, sort_keys=True, indent=2, ensure_ascii=False) + "\n", force=True)
    write_atomic(paths[1], markdown(summary, drawn), force=True)
    for figure in drawn:
        paths += plots.save(figure, out)
        if figure.figure is None:  # left out now: an earlier report's files of it would contradict report.md
            for old in (out / f"{figure.stem}.pdf", out / f"{figure.stem}.png"):
                old.unlink(missing_ok=True)
    return paths


def _num(x: float | None, digits: int = 1) -> str:
    return "—" if x is None else f"{x:.{digits}f}"


def _ms(stat: dict[str, Any], digits: int = 1) -> str:
    """'mean ± sd (n=k)', or '—' without values."""
    if not stat["n"]:
        return "—"
    sd = "" if stat["sd"] is None else f" ± {stat['sd']:.{digits}f}"
    return f"{stat['mean']:.{digits}f}{sd} (n={stat['n']})"


def _name(group: dict[str, Any], several_ops: bool, several_z: bool) -> str:
    extra = ([f"operator {group['operator']}"] if several_ops else []) + (
        [f"Z = {group['threshold']:g}"] if several_z else [])
    return f"**{group['explainer']}**" + (f" ({', '.join(extra)})" if extra else "")


def _paper(metric: str, explainer: str, digits: int = 1) -> str:
    mean = PAPER.get(f"{metric}_mean", PAPER.get(metric, {})).get(explainer)
    sd = PAPER.get(f"{metric}_sd", {}).get(explainer)
    return "—" if mean is None else f"{mean:.{digits}f}" + ("" if sd is None else f" ± {sd:.{digits}f}")


def _pooled_cell(g: dict[str, Any], field: str) -> str:
    c = g.get(field) or {}
    if not c.get("injected"):
        return "—"
    return f"{c['fixed_pct']:.1f} ({c['fixed']}/{c['injected']})"


# (label, how a group's cell is written, the paper's figure for CE-MRS / CMAoE people)
_ROWS: list[tuple[str, Any, Any]] = [
    ("errors fixed, % of injected (mean ± sd)", lambda g: _ms(g["fixed_pct"]), lambda e: _paper("fixed", e)),
    ("errors that change S, % fixed (pooled: fixed / injected)", lambda g: _pooled_cell(g, "changing"),
     lambda e: "—"),
    ("… of those, errors whose plan D* scores differently", lambda g: _pooled_cell(g, "costly"), lambda e: "—"),
    ("extraneous corrections per scenario with errors", lambda g: _ms(g["extraneous"], 2),
     lambda e: _paper("extraneous", e, 2)),
    ("IDP, % right before explanations", lambda g: _num(g["IDP_pct"]), lambda e: _paper("IDP_pct", e)),
    ("IDA, % right at the end (see below: it rewards fixing nothing)", lambda g: _num(g["IDA_pct"]),
     lambda e: _paper("IDA_pct", e)),
    ("… runs ending with an error left that the operator called right, % (of those runs)", called_right_cell,
     lambda e: "—"),
    ("RTE % (robot traits)", lambda g: _ms(g["RTE"]), lambda e: "Fig. 3b"),
    ("TRE % (task requirements)", lambda g: _ms(g["TRE"]), lambda e: "Fig. 3c"),
    ("RSE % (robot speeds)", lambda g: _ms(g["RSE"]), lambda e: "Fig. 3a"),
    ("UE, repairs per error fixed", lambda g: _ms(g["UE"], 2), lambda e: "Fig. 4"),
    ("foils asked per run", lambda g: _ms(g["foils"]), lambda e: "—"),
    ("repairs per run", lambda g: _ms(g["repairs"]), lambda e: "—"),
]


def markdown(summary: dict[str, Any], figures: Sequence[Drawn] = ()) -> str:
    """report.md; ``figures`` (``plots.figures``) gives its figures section, none without them."""
    several_ops = len(summary["operators"]) > 1
    several_z = len(summary["thresholds"]) > 1
    lines = ["# CE-MRS study report", "", *_what_was_run(summary), ""]
    lines += ["## Our numbers beside the paper's", "",
              "The paper's figures are 22 people (11 per explainer) working six scenarios; ours are simulated "
              "operators. Mean ± sd is over runs (the paper's over participants); n is the number of runs "
              "the number applies to.", ""]
    for block in _blocks(summary):
        title = ", ".join(([f"operator {block[0]['operator']}"]) + ([f"Z = {block[0]['threshold']:g}"] if several_z
                                                                    else []))
        cols = [g["explainer"] for g in block]
        lines += [f"### {title}", "", "| metric | " + " | ".join(cols) + " | paper CE-MRS | paper CMAoE |",
                  "|---|" + "---|" * (len(cols) + 2)]
        for label, cell, paper in _ROWS:
            lines.append(f"| {label} | " + " | ".join(cell(g) for g in block)
                         + f" | {paper('cemrs')} | {paper('cmaoe')} |")
        lines.append("")
    lines += [IDA_WORDS, ""]
    lines += tests_section(summary)
    lines += _remaining(summary, several_ops, several_z)
    lines += _notes(summary, several_ops, several_z)
    lines += _figures(figures)
    return "\n".join(lines).rstrip("\n") + "\n"


def _what_was_run(summary: dict[str, Any]) -> list[str]:
    failed = f"; {summary['failed']} failed, left out of every number below" if summary["failed"] else ""
    out = [f"- runs: {summary['runs']}{failed}; {summary['runs_with_errors']} with injected errors",
           f"- scenarios: {summary['scenarios']}; seeds: {summary['seeds']}; kinds of corruption: "
           + (", ".join(summary["kinds"]) or "none"),
           f"- explainers: {', '.join(summary['explainers'])}; operators: {', '.join(summary['operators'])}; "
           f"Z: {', '.join(f'{z:g}' for z in summary['thresholds'])}"]
    for g in summary["groups"]:
        inj, fixed = g["injected"], g["fixed"]
        out.append(f"- {g['explainer']} / {g['operator']} / Z = {g['threshold']:g}: {g['runs']} runs"
                   + (f" scored ({g['failed']} more failed)" if g["failed"] else "")
                   + f", {inj['total']} errors injected ({inj['robot']} robot-trait, {inj['task']} task-requirement, "
                   f"{inj['speed']} robot-speed), {fixed['total']} fixed, {g['introduced']} introduced, "
                   f"{g['foils']['total']} foils, {g['repairs']['total']} repairs")
    return out


def _blocks(summary: dict[str, Any]) -> list[list[dict[str, Any]]]:
    """The groups of one operator and Z together, explainers in name order."""
    blocks: dict[tuple[str, float], list[dict[str, Any]]] = {}
    for g in summary["groups"]:
        blocks.setdefault((g["operator"], g["threshold"]), []).append(g)
    return [blocks[k] for k in sorted(blocks)]


def _remaining(summary: dict[str, Any], several_ops: bool, several_z: bool) -> list[str]:
    out = ["## Remaining errors by kind", "",
           "Injected errors still wrong at the end, pooled over runs (still wrong / injected), and the "
           "per-run mean ± sd over the runs where that kind was injected (Figure 3's bars).", "",
           "| explainer | RTE (robot traits) | TRE (task requirements) | RSE (robot speeds) |", "|---|---|---|---|"]
    for g in summary["groups"]:
        cells = []
        for metric, _, _ in KINDS:
            kind = _KIND_FIELD[metric]
            n, pct = g["injected"][kind], g["remaining_pct"][kind]
            cells.append("none injected" if not n else
                         f"{n - g['fixed'][kind]} / {n} ({pct:.1f}%); {_ms(g[metric])}")
        out.append(f"| {_name(g, several_ops, several_z)} | " + " | ".join(cells) + " |")
    return out + [""]


def unfixed(summary: dict[str, Any]) -> list[str]:
    """One sentence per explainer and kind of error of which more than UNFIXED_PCT % remains."""
    several_ops, several_z = len(summary["operators"]) > 1, len(summary["thresholds"]) > 1
    out = []
    for g in summary["groups"]:
        for metric, _, words in KINDS:
            kind = _KIND_FIELD[metric]
            n, pct = g["injected"][kind], g["remaining_pct"][kind]
            if n and pct is not None and pct > UNFIXED_PCT:
                who = g["explainer"] + "".join(
                    ([f" with operator {g['operator']}"] if several_ops else [])
                    + ([f" at Z = {g['threshold']:g}"] if several_z else []))
                out.append(f"{who} leaves {pct:.0f}% of {words} errors unfixed "
                           f"({n - g['fixed'][kind]} of {n} injected, over {g['runs_with_errors']} runs with errors).")
    return out


def _notes(summary: dict[str, Any], several_ops: bool, several_z: bool) -> list[str]:
    found = unfixed(summary)
    out = ["## Notes", ""]
    if found:
        out += [f"- {line}" for line in found]
    else:
        out.append(f"- No explainer leaves more than {UNFIXED_PCT:.0f}% of any kind of error unfixed.")
    if summary["failed"]:
        out.append(f"- {summary['failed']} runs failed; their errors are in runs.csv (column `error`).")
    return out + [""]


def _literal(text: str) -> str:
    """Asterisks as text (D*, the marks), not Markdown emphasis."""
    return text.replace("*", "\\*")


def _figures(figures: Sequence[Drawn]) -> list[str]:
    """Each drawn figure with its caption (what every mark is), then why any other was left out."""
    if not figures:
        return []
    out = ["## Figures", "",
           "Each figure is 3.5 in wide, one column of a paper, with no text under 8 pt: the PDF for a paper, "
           "the PNG (300 dpi) shown here. Operators and explainers are grouped the same way and each explainer "
           "has the same colour in every figure.", ""]
    number = 0
    for f in figures:
        if f.figure is None:
            continue
        number += 1
        out += [f"![{f.alt}]({f.stem}.png)", "",
                f"**Figure {number}.** {_literal(f.caption)} Files: [{f.stem}.pdf]({f.stem}.pdf), "
                f"[{f.stem}.png]({f.stem}.png).", ""]
    out += [f"- `{f.stem}` ({f.alt.lower()}) is left out: {f.left_out}." for f in figures if f.figure is None]
    return out + [""]
