"""Draws one problem of each family (10x20, seed 0) for docs/generate.md.

    .venv/bin/python benchmarks/draw_families.py docs/images/families.png
"""

from __future__ import annotations

import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from cemrs_core.app import FAMILIES  # noqa: E402


def main(out: str) -> int:
    fig, axes = plt.subplots(2, 4, figsize=(14, 7.2))
    with tempfile.TemporaryDirectory() as folder:
        for ax, family in zip(axes.flat, FAMILIES.values(), strict=False):
            d = family.make(10, 20, 0, folder)
            x0, y0, x1, y1 = d.map.bounds
            grid = d.map.occupancy
            if grid is not None:
                ax.imshow(grid.occupied, cmap="Greys", vmin=0, vmax=1.6, extent=(x0, x1, y0, y1),
                          interpolation="nearest")
            for poly in d.map.polygons:
                ax.add_patch(Polygon(poly, closed=True, color="0.75", lw=0))
            for a, b in d.precedence:
                ax.annotate("", d.task(b).origin, d.task(a).origin,
                            arrowprops={"arrowstyle": "->", "color": "tab:green", "lw": 0.8})
            for t in d.tasks:
                if t.destination is not None:
                    ax.plot([t.origin[0], t.destination[0]], [t.origin[1], t.destination[1]], ":", color="tab:red",
                            lw=0.8)
            ax.plot([t.origin[0] for t in d.tasks], [t.origin[1] for t in d.tasks], "o", color="tab:red", ms=4,
                    label="task (dotted: to its destination)")
            ax.plot([r.start[0] for r in d.robots], [r.start[1] for r in d.robots], "^", color="tab:blue", ms=6,
                    label="robot start")
            ax.set_xlim(x0, x1)
            ax.set_ylim(y0, y1)
            ax.set_aspect("equal")
            ax.set_title(f"{family.name}: {x1 - x0:,.0f} m x {y1 - y0:,.0f} m", fontsize=10)
            ax.tick_params(labelsize=7)
    last = axes.flat[-1]
    handles, labels = axes.flat[0].get_legend_handles_labels()
    handles.append(plt.Line2D([], [], color="tab:green", lw=0.8, marker=">", ms=4))
    labels.append("precedence (arrow to the later task)")
    last.legend(handles, labels, loc="center", fontsize=9, frameon=False)
    last.axis("off")
    fig.suptitle("One problem of each family: 10 robots, 20 tasks, seed 0 (grey: buildings, walls)", fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "families.png"))
