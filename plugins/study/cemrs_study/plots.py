"""The study's two figures, after the paper's Figures 3 and 4.

Drawn with matplotlib's Agg backend and saved without the Software entry in the PNG's
metadata, so the same rows give the same bytes (the scatter's jitter has a fixed seed).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # no display; before pyplot is imported

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from cemrs_core.app import RunRow  # noqa: E402
from cemrs_study.summary import Key, injected, values  # noqa: E402

PNG_METADATA: dict[str, str | None] = {"Software": None}
MARKERS = ("o", "s", "^", "D", "v", "P", "X")
# The paper's panel order: (a) RSE, (b) RTE, (c) TRE.
PANELS = (("RSE", "robot speeds (φ)"), ("RTE", "robot traits (Q)"), ("TRE", "task requirements (Y*)"))


def colours(explainers: Sequence[str]) -> dict[str, Any]:
    cmap = plt.get_cmap("tab10")
    return {e: cmap(i % 10) for i, e in enumerate(sorted(explainers))}


def stars(p: float | None) -> str:
    """The paper's marks: * p < 0.01, ** p < 0.001."""
    if p is None:
        return ""
    return "**" if p < 0.001 else "*" if p < 0.01 else "n.s."


def _labels(keys: Sequence[Key], with_n: Sequence[int]) -> list[str]:
    several_ops = len({k.operator for k in keys}) > 1
    several_z = len({k.threshold for k in keys}) > 1
    out = []
    for key, n in zip(keys, with_n, strict=True):
        parts = [key.explainer, *([key.operator] if several_ops else []),
                 *([f"Z={key.threshold:g}"] if several_z else [])]
        # a label with options ("cemrs:style=paper") takes a line per option, or labels collide
        out.append("\n".join([p.replace(":", "\n").replace(",", "\n") for p in parts] + [f"n={n}"]))
    return out


def _ok(rows: Sequence[RunRow]) -> list[RunRow]:
    return [r for r in rows if not r.error]


def remaining_errors(path: Path, by_key: Mapping[Key, Sequence[RunRow]], tests: Sequence[Mapping[str, Any]]) -> Path:
    """Figure 3: RSE%, RTE%, TRE% per explainer (bar: mean, whisker: sd, dots: runs)."""
    keys = list(by_key)
    colour = colours(sorted({k.explainer for k in keys}))
    width = max(10.0, 1.0 + 0.9 * len(keys) * 3)
    fig, axes = plt.subplots(1, 3, figsize=(width, 4.8), sharey=True)
    for ax, (metric, words) in zip(axes, PANELS, strict=True):
        rng = np.random.default_rng(0)
        counts = []
        for i, key in enumerate(keys):
            xs = values(_ok(by_key[key]), metric)
            counts.append(len(xs))
            if not xs:
                ax.text(i, 3, "none\ninjected", ha="center", va="bottom", fontsize=8, color="grey")
                continue
            mean, sd = float(np.mean(xs)), float(np.std(xs, ddof=1)) if len(xs) > 1 else 0.0
            ax.bar(i, mean, width=0.6, color=colour[key.explainer], alpha=0.7, edgecolor="black", linewidth=0.6)
            # whiskers clipped to the 0-100 a percentage can take
            ax.errorbar(i, mean, yerr=[[min(sd, mean)], [min(sd, 100 - mean)]], fmt="none", ecolor="black",
                        capsize=5, linewidth=1)
            ax.scatter(i + rng.uniform(-0.2, 0.2, len(xs)), xs, s=9, color="black", alpha=0.45, zorder=3,
                       linewidths=0)
        _brackets(ax, keys, counts, metric, tests)
        ax.set_xticks(range(len(keys)), _labels(keys, counts), fontsize=9)
        ax.set_xlim(-0.6, len(keys) - 0.4)
        ax.set_title(f"{metric}%: errors in {words}", fontsize=10.5)
        ax.set_ylim(-4, 119)  # dots at 0 stay visible above the axis
        ax.set_yticks(range(0, 101, 20))
        ax.grid(axis="y", alpha=0.3)
        ax.set_axisbelow(True)
    axes[0].set_ylabel("injected errors still wrong at the end (%)")
    fig.suptitle("Remaining errors by kind (lower is better)", fontsize=13)
    handles = [Patch(facecolor="lightgrey", edgecolor="black", label="mean"),
               Line2D([], [], color="black", marker="_", markersize=10, linestyle="none", label="± sd"),
               Line2D([], [], color="black", marker="o", markersize=3, alpha=0.5, linestyle="none",
                      label="one run"),
               Line2D([], [], linestyle="none", label="Wilcoxon rank-sum: * p<0.01, ** p<0.001")]
    fig.legend(handles=handles, loc="lower center", ncol=4, frameon=False, fontsize=9)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(path, dpi=110, metadata=PNG_METADATA)
    plt.close(fig)
    return path


def _brackets(ax: Any, keys: Sequence[Key], counts: Sequence[int], metric: str,
              tests: Sequence[Mapping[str, Any]]) -> None:
    """A bracket with the test's stars over each neighbouring pair of explainers that was tested."""
    for i in range(len(keys) - 1):
        a, b = keys[i], keys[i + 1]
        if (a.operator, a.threshold) != (b.operator, b.threshold) or not counts[i] or not counts[i + 1]:
            continue
        found = [t for t in tests if (t["operator"], t["threshold"], t["a"], t["b"], t["metric"])
                 == (a.operator, a.threshold, a.explainer, b.explainer, metric)]
        mark = stars(found[0]["p"]) if found else ""
        if not mark:
            continue
        ax.plot([i, i, i + 1, i + 1], [104, 106, 106, 104], color="black", linewidth=0.8)
        ax.text(i + 0.5, 107, mark, ha="center", va="bottom", fontsize=10)


def _dodge(explainer: str, point: tuple[int, int], points: Mapping[str, Counter[tuple[int, int]]]) -> float:
    """Explainers that share a point are set side by side, so none hides another."""
    sharing = [e for e in sorted(points) if point in points[e]]
    return 0.0 if len(sharing) < 2 else (sharing.index(explainer) - (len(sharing) - 1) / 2) * 0.2


def repairs_vs_remaining(path: Path, by_key: Mapping[Key, Sequence[RunRow]]) -> Path:
    """Figure 4: repairs against final remaining errors, one panel per operator (and Z)."""
    panels = sorted({(k.operator, k.threshold) for k in by_key})
    explainers = sorted({k.explainer for k in by_key})
    colour = colours(explainers)
    several_z = len({z for _, z in panels}) > 1
    fig, axes = plt.subplots(1, len(panels), figsize=(1.0 + 5.6 * len(panels), 5.0), squeeze=False,
                             sharey=True)
    xmax, ymax = 1, 1
    for ax, (operator, z) in zip(axes[0], panels, strict=True):
        totals: set[int] = set()
        handles: list[Any] = []
        points: dict[str, Counter[tuple[int, int]]] = {}
        for explainer in explainers:
            rows = [r for r in _ok(by_key.get(Key(operator, z, explainer), [])) if injected(r) > 0]
            if rows:
                totals |= {injected(r) for r in rows}
                points[explainer] = Counter((r.remaining, r.repairs) for r in rows)
                xmax = max(xmax, *(r.remaining for r in rows))
                ymax = max(ymax, *(r.repairs for r in rows))
        layers: list[tuple[int, int, float, int]] = []  # (-runs, explainer, x, y): the largest drawn first
        for j, explainer in enumerate(explainers):
            if explainer not in points:
                continue
            layers += [(-n, j, x + _dodge(explainer, (x, y), points), y) for (x, y), n in points[explainer].items()]
            runs = sum(points[explainer].values())
            handles.append(Line2D([], [], marker=MARKERS[j % len(MARKERS)], color=colour[explainer],
                                  markeredgecolor="black", linestyle="none", markersize=8,
                                  label=f"{explainer} ({runs} runs)"))
        for minus, j, x, y in sorted(layers):  # so a small marker is never hidden under a large one
            ax.scatter([x], [y], s=[-32 * minus], marker=MARKERS[j % len(MARKERS)], color=colour[explainers[j]],
                       alpha=0.75, edgecolors="black", linewidths=0.5, zorder=3)
        for n in sorted(totals):
            ax.plot([0, n], [n, 0], linestyle="--", color="dimgrey", linewidth=1.2, zorder=2)
            xmax, ymax = max(xmax, n), max(ymax, n)
        if totals:
            line = (f"perfectly efficient user: repairs = {min(totals)} − remaining" if len(totals) == 1
                    else "perfectly efficient user: repairs = injected − remaining")
            handles.append(Line2D([], [], linestyle="--", color="dimgrey", label=line))
            handles.append(Line2D([], [], linestyle="none", label="marker area ∝ runs at that point"))
        else:
            ax.text(0.5, 0.5, "no run with injected errors", transform=ax.transAxes, ha="center", color="grey")
        ax.set_title(f"operator {operator}" + (f", Z={z:g}" if several_z else ""), fontsize=11)
        ax.set_xlabel("final remaining errors (entries of D ≠ D*)")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        ax.grid(alpha=0.3)
        ax.set_axisbelow(True)
        if handles:
            ax.legend(handles=handles, loc="upper right", fontsize=9, framealpha=0.9)
    for ax in axes[0]:
        ax.set_xlim(-0.6, xmax + 0.6)
        ax.set_ylim(-0.6, ymax * 1.3 + 0.6)  # room for the legend above the points
    axes[0][0].set_ylabel("repairs (changes made to D)")
    fig.suptitle("Repairs against final remaining errors, per run with errors", fontsize=12)
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata=PNG_METADATA)
    plt.close(fig)
    return path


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
