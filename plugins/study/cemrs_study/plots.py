"""The study's figures, sized for one column of a paper, and the ablation's plot.

``figures(by_key, tests)`` draws what the report shows: remaining errors by kind (after the
paper's Figure 3), injected errors fixed against questions asked (``progress.py``) and
repairs against remaining errors (after its Figure 4). Each is 3.5 in wide with no text
under 8 pt, grouped by operator with every explainer in the same colour in every figure,
and written as PDF and PNG. A figure that would show nothing is not drawn: its ``Drawn``
says why, and report.md says it. Drawn with matplotlib's Agg backend and saved without
dates or software versions, so the same rows give the same bytes; nothing is jittered.
"""

from __future__ import annotations

import functools
import re
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ParamSpec, TypeVar

import matplotlib

matplotlib.use("Agg")  # no display; before pyplot is imported

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from cemrs_core.app import RunRow  # noqa: E402
from cemrs_study import stats  # noqa: E402
from cemrs_study.summary import Key, injected, values  # noqa: E402

WIDTH_IN = 3.5  # one column of a two-column paper
MIN_PT = 8.0  # the smallest text on a figure, at WIDTH_IN
PNG_DPI = 300
PNG_METADATA: dict[str, str | None] = {"Software": None}
PDF_METADATA: dict[str, str | None] = {"Creator": None, "Producer": None, "CreationDate": None}
STYLE: Any = {  # rcParams (Any: matplotlib types its keys as a Literal of every name)
    "font.size": MIN_PT, "axes.titlesize": MIN_PT, "axes.labelsize": MIN_PT, "xtick.labelsize": MIN_PT,
    "ytick.labelsize": MIN_PT, "legend.fontsize": MIN_PT, "figure.titlesize": MIN_PT + 1,
    "figure.labelsize": MIN_PT, "axes.linewidth": 0.6, "xtick.major.width": 0.6, "ytick.major.width": 0.6,
    "grid.linewidth": 0.5, "lines.linewidth": 1.2, "legend.handlelength": 1.6,
    "pdf.fonttype": 42,  # TrueType in the PDF: what journals ask for (not Type 3)
}
MARKERS = ("o", "s", "^", "D", "v", "P", "X")
# The paper's panel order: (a) RSE, (b) RTE, (c) TRE.
PANELS = (("RSE", "robot speeds φ"), ("RTE", "robot traits Q"), ("TRE", "task requirements Y*"))
BOOTSTRAP = 2000  # resamples of a bar's 95% confidence interval
P = ParamSpec("P")
R = TypeVar("R")


@dataclass
class Drawn:
    """One figure of the report: drawn (``figure``), or left out and why (``left_out``)."""

    stem: str  # the files: STEM.pdf, STEM.png
    alt: str
    caption: str = ""
    figure: Figure | None = None
    left_out: str = ""


def colours(explainers: Sequence[str]) -> dict[str, Any]:
    cmap = plt.get_cmap("tab10")
    return {e: cmap(i % 10) for i, e in enumerate(sorted(explainers))}


def mark_of(test: Mapping[str, Any]) -> str:
    """A test's mark as the tables give it (on the Holm-adjusted p); "" when no test was run."""
    p = test.get("p_holm", test.get("p"))
    return "" if p is None else str(test.get("mark") or stats.mark(p))


def marks_words() -> str:
    """'*** p < 0.001, ** p < 0.01, * p < 0.05, n.s. otherwise', from the marks the tables use."""
    return ", ".join(f"{m} p < {limit:g}" for limit, m in stats.MARKS) + ", n.s. otherwise"


def styled(draw: Callable[P, R]) -> Callable[P, R]:
    """Draws under STYLE: matplotlib reads a text's size when the text is made."""
    @functools.wraps(draw)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> R:
        with plt.rc_context(STYLE):
            return draw(*args, **kwargs)
    return wrapper


def panels_of(by_key: Mapping[Key, Any]) -> list[tuple[str, float]]:
    return sorted({(k.operator, k.threshold) for k in by_key})


def panel_name(operator: str, z: float, several_z: bool) -> str:
    return f"operator {operator}" + (f", Z = {z:g}" if several_z else "")


def short_name(operator: str, z: float, several_z: bool, prefix: str = "") -> str:
    """An operator (and Z) on a few short lines, for a tick or a facet: an option a line."""
    name, *options = re.split(r"[:,]", operator)
    return "\n".join([prefix + name, *options, *([f"Z = {z:g}"] if several_z else [])])


def ok_rows(rows: Sequence[RunRow]) -> list[RunRow]:
    return [r for r in rows if not r.error]


def new_figure(height: float, rows: int) -> tuple[Figure, list[Any]]:
    """A column-wide figure of ``rows`` panels one above the other, sharing x."""
    fig, axes = plt.subplots(rows, 1, figsize=(WIDTH_IN, height), squeeze=False, sharex=True, layout="constrained")
    for ax in axes[:, 0]:
        ax.tick_params(labelsize=MIN_PT)  # kept for the ticks matplotlib makes later, when it draws
    return fig, list(axes[:, 0])


def key_legend(fig: Figure, handles: Sequence[Any]) -> None:
    """The key above the panels, in the figure's margin, in as many columns as fit the width."""
    renderer = fig.canvas.get_renderer()  # type: ignore[attr-defined]  # Agg's canvas has one
    for ncol in range(len(handles), 0, -1):
        key = fig.legend(handles=handles, loc="outside upper center", ncol=ncol, frameon=False, columnspacing=1.0,
                         handletextpad=0.5)
        if ncol == 1 or key.get_window_extent(renderer).width <= (WIDTH_IN - 0.1) * fig.dpi:
            return
        key.remove()


@styled
def save(drawn: Drawn, out: Path) -> list[Path]:
    """STEM.pdf and STEM.png of a drawn figure, at WIDTH_IN (no tight bounding box: the page stays that wide)."""
    if drawn.figure is None:
        return []
    pdf, png = out / f"{drawn.stem}.pdf", out / f"{drawn.stem}.png"
    drawn.figure.savefig(pdf, metadata=PDF_METADATA)
    drawn.figure.savefig(png, dpi=PNG_DPI, metadata=PNG_METADATA)
    plt.close(drawn.figure)
    return [pdf, png]


def figures(by_key: Mapping[Key, Sequence[RunRow]], tests: Sequence[Mapping[str, Any]]) -> list[Drawn]:
    """The report's figures in its order, each drawn or left out with the reason."""
    from cemrs_study.progress_plot import fixed_by_question

    return [remaining_errors(by_key, tests), fixed_by_question(by_key), repairs_vs_remaining(by_key)]


# --- remaining errors by kind ---------------------------------------------------------
def _ci(xs: Sequence[float], seed: int) -> tuple[float, float]:
    """95% percentile bootstrap interval of the mean (the mean itself for one run)."""
    a = np.asarray(xs, dtype=float)
    if len(a) < 2 or np.all(a == a[0]):
        return float(a.mean()), float(a.mean())
    means = np.random.default_rng(seed).choice(a, size=(BOOTSTRAP, len(a)), replace=True).mean(axis=1)
    low, high = np.percentile(means, [2.5, 97.5])
    return float(low), float(high)


def _bracket(ax: Any, x0: float, x1: float, mark: str) -> None:
    ax.plot([x0, x0, x1, x1], [103, 106, 106, 103], color="black", linewidth=0.7)
    ax.text((x0 + x1) / 2, 106.5, mark, ha="center", va="bottom")


@styled
def remaining_errors(by_key: Mapping[Key, Sequence[RunRow]], tests: Sequence[Mapping[str, Any]]) -> Drawn:
    """RSE%, RTE%, TRE%: a panel each, bars grouped by operator, an explainer per bar."""
    drawn = Drawn("remaining_errors", "Remaining errors by kind")
    if not any(values(ok_rows(rows), metric) for rows in by_key.values() for metric, _ in PANELS):
        drawn.left_out = "no run had an injected error, so no error could remain"
        return drawn
    blocks, explainers = panels_of(by_key), sorted({k.explainer for k in by_key})
    colour, several_z = colours(explainers), len({z for _, z in blocks}) > 1
    width = 0.8 / len(explainers)
    fig, axes = new_figure(0.55 + 1.45 * len(PANELS), len(PANELS))
    counts: dict[str, set[int]] = {}
    gaps: set[str] = set()  # the words written where a bar is missing, for the caption
    for letter, ax, (metric, words) in zip("abc", axes, PANELS, strict=True):
        counts[metric] = set()
        for g, (operator, z) in enumerate(blocks):
            xs_of: dict[str, float] = {}
            for j, explainer in enumerate(explainers):
                x = g + (j - (len(explainers) - 1) / 2) * width
                xs = values(ok_rows(by_key.get(Key(operator, z, explainer), [])), metric)
                if not xs:
                    gap = "none" if Key(operator, z, explainer) in by_key else "not run"
                    gaps.add(gap)
                    ax.text(x, 2, gap, rotation=90, ha="center", va="bottom", color="dimgrey")
                    continue
                xs_of[explainer] = x
                counts[metric].add(len(xs))
                mean = float(np.mean(xs))
                low, high = _ci(xs, seed=g * 100 + j)
                ax.bar(x, mean, width=width * 0.9, color=colour[explainer], edgecolor="black", linewidth=0.5)
                ax.errorbar(x, mean, yerr=[[mean - low], [high - mean]], fmt="none", ecolor="black", capsize=2.5,
                            linewidth=0.9, capthick=0.9, zorder=3)
                at = Counter(xs)  # one circle per value taken, its area the runs with it: no jitter needed
                ax.scatter([x] * len(at), list(at), s=[7.0 * n for n in at.values()], facecolors="white",
                           edgecolors="black", linewidths=0.6, zorder=4)
            shown = list(xs_of)  # a bracket over each two neighbouring bars
            for a, b in zip(shown, shown[1:], strict=False):
                found = [t for t in tests if (t.get("operator"), t.get("threshold"), t.get("a"), t.get("b"),
                                              t.get("metric")) == (operator, z, a, b, metric)]
                if found and mark_of(found[0]):
                    _bracket(ax, xs_of[a], xs_of[b], mark_of(found[0]))
        ax.set_title(f"({letter}) {metric}: {words}", loc="left")
        ax.set_ylim(-3, 122)  # room for the brackets above 100
        ax.set_yticks([0, 25, 50, 75, 100])
        ax.grid(axis="y", alpha=0.35)
        ax.set_axisbelow(True)
        pad = 0.8 if len(blocks) == 1 else 0.5  # one group's bars not as wide as the figure
        ax.set_xlim(-pad, len(blocks) - 1 + pad)
    axes[-1].set_xticks(range(len(blocks)), [short_name(o, z, several_z) for o, z in blocks])
    axes[-1].set_xlabel("operator")
    fig.supylabel("injected errors still wrong at the end (%)")
    handles: list[Any] = [Patch(facecolor=colour[e], edgecolor="black", linewidth=0.5, label=e) for e in explainers]
    # a whisker as the bars have it, for the key (no point: nothing drawn, the limits are fixed)
    handles += [axes[0].errorbar([np.nan], [np.nan], yerr=[1.0], fmt="none", ecolor="black", capsize=2.5,
                                 linewidth=0.9, capthick=0.9, label="95% CI"),
                Line2D([], [], marker="o", markersize=4, color="white", markeredgecolor="black", markeredgewidth=0.6,
                       linestyle="none", label="runs")]
    key_legend(fig, handles)
    drawn.figure = fig
    drawn.caption = _remaining_caption(counts, tests, gaps, several=len(blocks) > 1)
    return drawn


def _runs_per_bar(counts: Mapping[str, set[int]]) -> str:
    """'runs per bar: 6 for RSE, 9 for RTE, 12 for TRE' (a range where bars differ)."""
    parts = []
    for metric, _ in PANELS:
        got = sorted(counts.get(metric, set()))
        if got:
            parts.append((f"{got[0]}" if len(got) == 1 else f"{got[0]} to {got[-1]}") + f" for {metric}")
    return "runs per bar: " + ", ".join(parts)


TEST_WORDS = {"wilcoxon": "the Wilcoxon signed-rank test (paired runs)", "mannwhitneyu": "the Mann-Whitney U test"}


GAP_WORDS = {"none": "\"none\": no run of that group had that kind injected.",
             "not run": "\"not run\": that explainer was not run with that operator."}


def _remaining_caption(counts: Mapping[str, set[int]], tests: Sequence[Mapping[str, Any]], gaps: set[str],
                       several: bool) -> str:
    holm = any("p_holm" in t for t in tests)
    named = sorted({TEST_WORDS.get(str(t["test"]), str(t["test"])) for t in tests
                    if t.get("test") and t.get("p") is not None and t.get("compared", "explainers") == "explainers"})
    test = " or ".join(named) if named else "the test of the tables above"
    sentences = [
        "Injected errors still wrong at the end, as a share of those injected, for each kind: (a) robot speeds φ "
        "(RSE), (b) robot traits Q (RTE), (c) task requirements Y* (TRE); lower is better.",
        "Bars are grouped by operator, one per explainer, in the same colours in every figure.",
        f"A bar is the mean over the runs where that kind was injected ({_runs_per_bar(counts)}); its whisker the "
        f"95% bootstrap confidence interval of that mean (percentile, {BOOTSTRAP} resamples; none for a single run "
        "or equal values); the open circles the runs, one per value taken, its area proportional to the runs with "
        "that value (so nothing is jittered).",
        *(GAP_WORDS[g] for g in sorted(gaps)),
        f"A bracket joins two neighbouring bars and gives the mark of {test} between them "
        + ("(on the Holm-adjusted p, " if holm else "(on p, ")
        + f"as in the tables: {marks_words()}); the exact p-values are in the tables.",
    ]
    if several and holm:
        sentences.append("Holm's correction is over the metrics of one operator's comparison, so the same "
                         "difference can be marked differently for two operators.")
    if several:
        sentences.append("The operators are compared in the tables only.")
    return " ".join(sentences)


# --- repairs against remaining errors -------------------------------------------------
AREA = 12.0  # pt² of marker per run at one point


def _with_errors(rows: Sequence[RunRow]) -> list[RunRow]:
    return [r for r in ok_rows(rows) if injected(r) > 0]


def _sizes(most: int) -> list[int]:
    """The run counts the size key shows: 1, the largest, and one between."""
    return sorted({1, max(1, round(most / 2)), most})


@styled
def repairs_vs_remaining(by_key: Mapping[Key, Sequence[RunRow]]) -> Drawn:
    """Repairs against final remaining errors: a row of panels per operator (and Z), a column per explainer."""
    drawn = Drawn("repairs_vs_remaining", "Repairs against remaining errors")
    runs = [r for rows in by_key.values() for r in _with_errors(rows)]
    if not runs:
        drawn.left_out = "no run had an injected error"
        return drawn
    if all(r.repairs == injected(r) - r.remaining for r in runs):
        drawn.left_out = (f"every one of the {len(runs)} runs with injected errors made exactly one repair per error "
                          "it fixed and no other (no extraneous repair), so every point would lie on the line "
                          "repairs = injected − remaining and show only how many errors were fixed, which the "
                          "tables give")
        return drawn
    blocks, explainers = panels_of(by_key), sorted({k.explainer for k in by_key})
    colour, several_z = colours(explainers), len({z for _, z in blocks}) > 1
    fig, grid = plt.subplots(len(blocks), len(explainers), figsize=(WIDTH_IN, 0.75 + 1.55 * len(blocks)),
                             squeeze=False, sharex=True, sharey=True, layout="constrained")
    xmax = max(max(r.remaining for r in runs), max(injected(r) for r in runs))
    ymax = max(max(r.repairs for r in runs), xmax)
    most = 1
    for row, (operator, z) in enumerate(blocks):
        for col, explainer in enumerate(explainers):
            ax = grid[row][col]
            ax.tick_params(labelsize=MIN_PT)
            rows = _with_errors(by_key.get(Key(operator, z, explainer), []))
            for n in sorted({injected(r) for r in rows}):
                ax.plot([0, n], [n, 0], linestyle="--", color="dimgrey", linewidth=0.9, zorder=2)
            points = sorted(Counter((r.remaining, r.repairs) for r in rows).items())  # drawn in one order
            most = max([most, *(n for _, n in points)])
            ax.scatter([x for (x, _), _ in points], [y for (_, y), _ in points], s=[AREA * n for _, n in points],
                       marker="o", color=colour[explainer], edgecolors="black", linewidths=0.5, zorder=3)
            if not rows:
                ax.text(0.5, 0.5, "no run\nwith errors" if Key(operator, z, explainer) in by_key else "not run",
                        transform=ax.transAxes, ha="center", va="center", color="dimgrey")
            if row == 0:
                ax.set_title(explainer, color="black")
            if col == len(explainers) - 1:  # the row's operator, at its right as in a grid of facets
                ax.annotate(short_name(operator, z, several_z, "operator "), xy=(1.04, 0.5), xycoords="axes fraction",
                            rotation=270, ha="left", va="center")
            ax.xaxis.set_major_locator(MaxNLocator(nbins=10 if len(explainers) < 3 else 3, integer=True))
            ax.yaxis.set_major_locator(MaxNLocator(nbins="auto", integer=True))
            ax.set_xlim(-0.6, xmax + 0.6)
            ax.set_ylim(-0.6, ymax + 0.6)
            ax.grid(alpha=0.35)
            ax.set_axisbelow(True)
    fig.supxlabel("errors remaining at the end (entries of D ≠ D*)")
    fig.supylabel("repairs (changes made to D)")
    handles: list[Any] = [Line2D([], [], marker="o", color="lightgrey", markeredgecolor="black", markeredgewidth=0.5,
                                 linestyle="none", markersize=(AREA * n) ** 0.5, label=f"{n} run" + "s" * (n > 1))
                          for n in _sizes(most)]
    handles.append(Line2D([], [], linestyle="--", color="dimgrey", linewidth=0.9, label="no repair wasted"))
    key_legend(fig, handles)
    drawn.figure = fig
    wasted = sum(1 for r in runs if r.repairs != injected(r) - r.remaining)
    drawn.caption = (
        "Repairs made (every change to D) against the errors remaining at the end (every entry of D that differs "
        "from D*, injected or introduced), over the runs with injected errors: a row of panels per operator, a "
        "column per explainer (its colour as in the other figures), so that no marker hides another and none "
        "needs moving (nothing is jittered). A circle stands for the runs at one point, its area proportional to "
        "their number (the key gives three sizes). The dashed line is an operator that wastes no repair: each "
        "sets one wrong entry right, so repairs = injected − remaining (one line per number of injected errors). "
        f"No run can lie below it; a run above it made repairs that fixed nothing ({wasted} of the {len(runs)} "
        "runs here); runs further left ended with fewer errors.")
    return drawn


# (key in an ablation point, axis label, line colour)
ABLATION_CURVES = (("critical", "critical factors\nper explanation", "tab:purple"),
                   ("words", "words per\nexplanation", "tab:blue"),
                   ("fixed_pct", "errors fixed\n(% of injected)", "tab:green"))


def ablation_plot(path: Path, doc: Mapping[str, Any]) -> Path:
    """The Z sweep: critical factors, words and errors fixed against Z, one axis each; the knee marked."""
    points = doc["points"]
    knee = doc["knee"]
    fig, axes = plt.subplots(len(ABLATION_CURVES), 1, figsize=(7.5, 7.5), sharex=True)
    for ax, (key, label, colour) in zip(axes, ABLATION_CURVES, strict=True):
        got = [(p["z"], p[key]) for p in points if p[key] is not None]
        if got:
            ax.plot([z for z, _ in got], [v for _, v in got], marker="o", color=colour, linewidth=1.6)
        else:
            ax.text(0.5, 0.5, "no value at any Z", transform=ax.transAxes, ha="center", color="grey")
        if key == knee["curve"] and len(got) >= 3:
            # the chord Kneedle measures from, so a reader sees why this point is the knee
            ax.plot([got[0][0], got[-1][0]], [got[0][1], got[-1][1]], linestyle=":", color="grey",
                    linewidth=1, label="chord (first to last Z)")
            at = [v for z, v in got if knee["z"] is not None and z == knee["z"]]
            if at:
                ax.scatter([knee["z"]], at, s=160, facecolors="none", edgecolors="red", linewidths=1.8, zorder=4,
                           label="knee: furthest from the chord")
            ax.legend(loc="best", fontsize=8)
        if knee["z"] is not None:
            ax.axvline(knee["z"], color="red", linestyle="--", linewidth=1)
        if key == "fixed_pct":
            ax.set_ylim(-5, 105)
        ax.set_ylabel(label, fontsize=9)
        ax.grid(alpha=0.3)
    if knee["z"] is not None:
        axes[0].annotate(f"knee Z = {knee['z']:g}", xy=(knee["z"], 1.0), xycoords=("data", "axes fraction"),
                         xytext=(4, -14), textcoords="offset points", color="red", fontsize=9)
    axes[-1].set_xlabel("threshold Z (a schedule factor is critical when |relative change| > Z)")
    zs = [p["z"] for p in points]
    # every Z of the sweep is a tick; turned, so that close values (0.025, 0.05) do not overlap
    axes[-1].set_xticks(zs, [f"{z:g}" for z in zs], fontsize=8, rotation=45, ha="right")
    seeds = f"{doc['seeds']} seed" + ("" if doc["seeds"] == 1 else "s")
    title = f"Ablation of Z: explainer {doc['explainer']}, operator {doc['operator']}, {seeds}"
    if knee["z"] is None:
        title += f"\nno knee: {knee['note']}"
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata=PNG_METADATA)
    plt.close(fig)
    return path
