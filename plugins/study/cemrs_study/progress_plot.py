"""Injected errors fixed against questions asked: how fast each explainer leads an operator to the errors.

Read from the ``fixed_after`` column of runs.csv (the injected errors right after 0, 1, ...
questions). After k questions a group's share is pooled over its runs with injected errors:
the errors they had set right by then over all the errors injected in them; a run that
stopped asking before k counts with what it had when it stopped, so the last point of a curve
is the group's pooled share fixed at the end.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from matplotlib.lines import Line2D
from matplotlib.ticker import MaxNLocator

from cemrs_core.app import RunRow
from cemrs_study.plots import (
    MARKERS,
    Drawn,
    colours,
    key_legend,
    new_figure,
    ok_rows,
    panel_name,
    panels_of,
    styled,
)
from cemrs_study.summary import Key, injected


def _recorded(row: RunRow) -> list[int] | None:
    """The run's counts after 0 .. foils questions, or None when it did not record them."""
    got = row.fixed_by_question()
    return got if got is not None and len(got) == row.foils + 1 else None


def curve(rows: Sequence[RunRow]) -> list[float]:
    """The pooled % of injected errors fixed after 0, 1, ... questions, to the longest run's last question."""
    runs = [(injected(r), got) for r in ok_rows(rows) if injected(r) > 0 and (got := _recorded(r)) is not None]
    total = sum(n for n, _ in runs)
    if not total:
        return []
    longest = max(len(got) for _, got in runs)
    return [100.0 * sum(got[min(k, len(got) - 1)] for _, got in runs) / total for k in range(longest)]


@styled
def fixed_by_question(by_key: Mapping[Key, Sequence[RunRow]]) -> Drawn:
    """A panel per operator (and Z), a line per explainer."""
    drawn = Drawn("fixed_by_question", "Injected errors fixed against questions asked")
    with_errors = [r for rows in by_key.values() for r in ok_rows(rows) if injected(r) > 0]
    unrecorded = sum(1 for r in with_errors if _recorded(r) is None)
    if not with_errors:
        drawn.left_out = "no run had an injected error"
        return drawn
    if unrecorded == len(with_errors):
        drawn.left_out = ("no run with injected errors recorded what it had fixed after each question (column "
                          "`fixed_after` of runs.csv is empty: runs of an earlier version, or of the console); a study "
                          "run afresh, into another directory, records it")
        return drawn
    curves = {key: curve(rows) for key, rows in by_key.items()}
    if all(len(c) <= 1 for c in curves.values()):
        drawn.left_out = "no operator asked a question, so every curve would be a single point at 0 questions"
        return drawn
    blocks, explainers = panels_of(by_key), sorted({k.explainer for k in by_key})
    colour, several_z = colours(explainers), len({z for _, z in blocks}) > 1
    fig, axes = new_figure(0.6 + 1.65 * len(blocks), len(blocks))
    longest = max(len(c) for c in curves.values())
    # the first explainer's line the widest, drawn first: where two lines coincide, both show
    wide = {e: 1.0 + 1.0 * (len(explainers) - 1 - j) / max(1, len(explainers) - 1) for j, e in enumerate(explainers)}
    for ax, (operator, z) in zip(axes, blocks, strict=True):
        for j, explainer in enumerate(explainers):
            ys = curves.get(Key(operator, z, explainer), [])
            if ys:
                ax.plot(range(len(ys)), ys, drawstyle="steps-post", color=colour[explainer], linewidth=wide[explainer])
                ax.plot(range(len(ys)), ys, linestyle="none", marker=MARKERS[j % len(MARKERS)],
                        markersize=3.0 + wide[explainer], color=colour[explainer], markeredgecolor="black",
                        markeredgewidth=0.4)
        ax.set_title(panel_name(operator, z, several_z), loc="left")
        ax.set_ylabel("injected errors fixed (%)")
        ax.set_ylim(-4, 104)
        ax.set_yticks([0, 25, 50, 75, 100])
        ax.set_xlim(-0.4, longest - 0.6)
        ax.xaxis.set_major_locator(MaxNLocator(nbins="auto", integer=True))
        ax.grid(alpha=0.35)
        ax.set_axisbelow(True)
    axes[-1].set_xlabel("questions asked")
    key_legend(fig, [Line2D([], [], color=colour[e], linewidth=wide[e], marker=MARKERS[j % len(MARKERS)],
                            markersize=3.0 + wide[e], markeredgecolor="black", markeredgewidth=0.4, label=e)
                     for j, e in enumerate(explainers)])
    drawn.figure = fig
    left = (f" {unrecorded} runs with errors did not record it (an earlier version's rows) and are left out."
            if unrecorded else "")
    per_line = sorted({sum(1 for r in ok_rows(rows) if injected(r) > 0 and _recorded(r) is not None)
                       for rows in by_key.values()})
    n = f"{per_line[0]}" if len(per_line) == 1 else f"{per_line[0]} to {per_line[-1]}"
    drawn.caption = (
        "How fast each explainer leads an operator to the errors: the share of injected errors set right after "
        "k questions (k = 0: before the first; one question: one round of foils asked, or a consultation of the "
        "diagnosis), one panel per operator, one line per explainer. A point is pooled over the group's runs "
        f"with injected errors ({n} runs per line): the errors they had set right after k questions and the "
        "repairs that followed, over all the errors injected in them (pooled, so the last point is not the "
        "tables' per-run mean). A run that stopped asking before k counts with what it had set right when it "
        "stopped, so each line is flat once its runs have stopped and ends at the group's longest run; an error "
        "set right and later made wrong again counts only while it is right. Each explainer has its marker, and "
        "the lines narrow in the order of the key, so that where two coincide the wider shows around the "
        "narrower." + left)
    return drawn
