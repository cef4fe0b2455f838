"""The bench's figures: the performance profile and the time-to-gap plot, PDF and PNG.

Sized for a paper's column (3.5 in wide, no font under 8 pt), drawn with matplotlib's Agg
backend and saved without dates or versions in their metadata, so the same rows give the
same bytes. Planners differ by line style and marker as well as colour, so the figures read
in grey too.
"""

from __future__ import annotations

import math
import re
import statistics
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # no display; before pyplot is imported

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import FuncFormatter, NullFormatter  # noqa: E402

from cemrs_bench.summary import rho  # noqa: E402

WIDTH = 3.5  # in: a two-column paper's column
STYLE: Any = {  # Any: matplotlib types its keys as literals
    "font.size": 8, "axes.labelsize": 8, "xtick.labelsize": 8, "ytick.labelsize": 8, "legend.fontsize": 8,
    "axes.linewidth": 0.6, "lines.linewidth": 1.2, "pdf.fonttype": 42,  # TrueType in the PDF: editable text
}
LINES: tuple[Any, ...] = ("-", "--", "-.", ":")
MARKERS = ("o", "s", "^", "D", "v", "P", "X")
TICKS = (1, 1.05, 1.1, 1.25, 1.5, 2, 3, 4, 6, 8, 16, 32, 64)  # tau on a log axis
PNG_METADATA: dict[str, str | None] = {"Software": None}
PDF_METADATA: dict[str, str | None] = {"Creator": None, "Producer": None, "CreationDate": None}


def _wrap(label: str, width: int = 30) -> str:
    """A long label (a ref with options) broken after its commas, so it fits a column."""
    lines, line = [], ""
    for token in re.findall(r"[^,: ]+[,:]? ?|[,: ]", label):
        if line and len(line) + len(token.rstrip()) > width:
            lines.append(line.rstrip())
            line = ""
        line += token
    return "\n".join([*lines, line.rstrip()])


def _spaced(ticks: Sequence[float], top: float) -> list[float]:
    """The ticks, each at least a tenth of the log axis from the one before (labels apart)."""
    kept: list[float] = []
    for t in ticks:
        if not kept or math.log(t / kept[-1]) >= 0.1 * math.log(top):
            kept.append(t)
    return kept


def _colour(i: int) -> Any:
    return plt.get_cmap("tab10")(i % 10)


def save(fig: Figure, stem: Path) -> list[Path]:
    """``stem``.pdf and ``stem``.png (300 dpi)."""
    paths = [stem.with_suffix(".pdf"), stem.with_suffix(".png")]
    fig.savefig(paths[0], metadata=PDF_METADATA)
    fig.savefig(paths[1], dpi=300, metadata=PNG_METADATA)
    plt.close(fig)
    return paths


def performance_profile(stem: Path, profile: Mapping[str, Any]) -> list[Path]:
    """rho_s(tau), the share of problems planner s solves within factor tau of the best plan
    found, against tau, one step line per planner."""
    ratios: Mapping[str, Sequence[float | None]] = profile["ratios"]
    finite = [r for rs in ratios.values() for r in rs if r is not None]
    top = max(finite, default=1.0)
    tau_max = max(1.01, 1 + (top - 1) * 1.08)
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(WIDTH, 2.6), layout="constrained")
        for i, (label, rs) in enumerate(ratios.items()):
            steps = sorted({1.0, *(r for r in rs if r is not None and r <= tau_max)})
            xs = [*steps, tau_max]
            ys = [rho(rs, t) for t in xs]
            ax.step(xs, ys, where="post", color=_colour(i), linestyle=LINES[i % len(LINES)], label=_wrap(label),
                    marker=MARKERS[i % len(MARKERS)], markevery=[0], markersize=4)
        ax.set_xlim(1.0, tau_max)
        if tau_max > 1.5:  # a log axis, as Dolan and More draw it: the factors near 1 keep their room
            ax.set_xscale("log", base=2)
            ax.set_xticks(_spaced([t for t in TICKS if t <= tau_max], tau_max))
            ax.xaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))
            ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlabel(r"$\tau$: makespan at most $\tau$ times the best plan found" + (
            " (log)" if tau_max > 1.5 else ""))
        ax.set_ylabel(r"share of problems, $\rho(\tau)$")
        ax.grid(True, linewidth=0.4, alpha=0.5)
        ax.legend(loc="lower right", frameon=True, framealpha=0.9)
        return save(fig, stem)


def _at(steps: Sequence[Sequence[float]], t: float) -> float:
    """The gap of the best plan found by time ``t`` (inf before the first)."""
    gap = math.inf
    for s, g in steps:
        if s > t:
            break
        gap = g
    return gap


def time_to_gap(stem: Path, traces: Mapping[str, Mapping[str, Sequence[Sequence[float]]]],
                sizes: Mapping[str, str], points: Sequence[Mapping[str, Any]]) -> list[Path]:
    """Gap to the best plan found against seconds: each traced run a thin line (its best plan so
    far), the median over a size's problems a thick one; ``points`` (other planners: planner,
    size, seconds, gap) one marker each, at their median seconds and gap."""
    order = sorted({sizes[p] for runs in traces.values() for p in runs} | {str(p["size"]) for p in points},
                   key=lambda s: tuple(int(x) for x in s.split("x")))
    colour = {size: _colour(i) for i, size in enumerate(order)}
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(WIDTH, 3.0), layout="constrained")
        handles: list[Any] = []
        for k, (label, runs) in enumerate(traces.items()):
            style = LINES[k % len(LINES)]
            for problem, steps in runs.items():
                xs = [s for s, _ in steps]
                ax.step(xs, [100 * g for _, g in steps], where="post", color=colour[sizes[problem]],
                        linewidth=0.5, alpha=0.35, linestyle=style)
            for size in order:
                mine = [steps for p, steps in runs.items() if sizes[p] == size]
                if not mine:
                    continue
                grid = sorted({s for steps in mine for s, _ in steps})
                med = [statistics.median([_at(steps, t) for steps in mine]) for t in grid]
                kept = [(t, 100 * g) for t, g in zip(grid, med, strict=True) if math.isfinite(g)]
                if kept:
                    ax.step([t for t, _ in kept], [g for _, g in kept], where="post", color=colour[size],
                            linewidth=1.6, linestyle=style)
            handles.append(Line2D([], [], color="black", linestyle=style, label=_wrap(f"{label} (median)")))
        for j, label in enumerate(dict.fromkeys(str(p["planner"]) for p in points)):
            marker = MARKERS[(j + 1) % len(MARKERS)]
            for p in points:
                if p["planner"] == label:
                    ax.plot([p["seconds"]], [100 * p["gap"]], marker=marker, linestyle="none", markersize=5,
                            markerfacecolor=colour[str(p["size"])], markeredgecolor="black", markeredgewidth=0.5)
            handles.append(Line2D([], [], marker=marker, linestyle="none", color="grey", markeredgecolor="black",
                                  markeredgewidth=0.5, label=_wrap(label)))
        handles += [Line2D([], [], color=colour[s], linewidth=3, label=s) for s in order]
        ax.set_xscale("log")
        ax.xaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("seconds since the plan call began (log)")
        ax.set_ylabel("gap to the best plan found, %")
        top = ax.get_ylim()[1]
        ax.set_ylim(-0.03 * top, top)  # a line at gap 0 stays clear of the axis
        ax.grid(True, which="major", linewidth=0.4, alpha=0.5)
        wide = max(len(line) for h in handles for line in str(h.get_label()).split("\n"))
        fig.legend(handles=handles, loc="outside upper center", frameon=False, ncol=3 if wide <= 14 else 2,
                   handlelength=1.8, columnspacing=1.0)  # above the axes: no line hides behind it
        return save(fig, stem)
