"""Planners on the reference set: ``cemrs bench`` with ITAGS, the paper's ITAGS and exact at 2 s.

    python benchmarks/bench_reference.py                    # in make bench (about 5 minutes on 2 cores)
    python benchmarks/bench_reference.py --greedy           # and the docs' example greedy planner
    python benchmarks/bench_reference.py --planner exact-30s=exact:time_limit=30 -o build/bench-30

Runs ``cemrs bench`` on ``benchmarks/reference/`` (``make_reference.py`` wrote it) against its
proven optima (``optima.json``) with ``itags`` (its defaults), ``paper`` (ITAGS as the
paper had it: ``goal_nodes=0 improve_seconds=0``) and ``exact-2s`` (``exact:time_limit=2``),
plus any ``--planner`` given, into ``build/bench-reference/`` (emptied first; or ``-o DIR``,
where a bench resumes),
then prints the table per size and per family and size: how many plans were solved and
checked, the median and worst gap to the best plan found and to the best proven bound,
and the median and worst seconds. ``--greedy`` installs the example planner of
docs/examples/planner_greedy for the run, as a third party's is installed (a
distribution's metadata with its entry point, on PYTHONPATH). Seconds are this machine's
under its load; ``--workers 1`` (the default here) keeps runs from sharing its cores.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
REFERENCE = HERE / "reference"
GREEDY = HERE.parent / "docs" / "examples" / "planner_greedy"
FRESH = HERE.parent / "build" / "bench-reference"
PLANNERS = ["itags", "paper=itags:goal_nodes=0,improve_seconds=0", "exact-2s=exact:time_limit=2"]


def greedy_site(root: Path) -> Path:
    """The greedy example as an installed distribution: its metadata and entry point."""
    info = root / "cemrs_planner_greedy-0.1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: cemrs-planner-greedy\nVersion: 0.1.0\n")
    (info / "entry_points.txt").write_text("[cemrs]\ngreedy = cemrs_greedy.plugin\n")
    return root


def pct(x: float | None) -> str:
    return "—" if x is None else f"{100 * x:.2f}%"


def sec(x: float | None) -> str:
    return "—" if x is None else f"{x:.2f}"


def table(groups: list[dict[str, Any]], first: list[str]) -> None:
    head = [*first, "planner", "solved", "gap med", "gap worst", "bound med", "bound worst", "s med", "s worst",
            "limit"]
    rows = [[*(str(g[k]) for k in first), g["planner"], f"{g['solved']}/{g['problems']}",
             pct(g["gap_best"]["median"]), pct(g["gap_best"]["worst"]), pct(g["gap_bound"]["median"]),
             pct(g["gap_bound"]["worst"]), sec(g.get("seconds", {}).get("median")),
             sec(g.get("seconds", {}).get("worst")), str(g["time_limit_reached"])] for g in groups]
    widths = [max(len(r[i]) for r in [head, *rows]) for i in range(len(head))]
    for r in [head, *rows]:
        cells = zip(r, widths, strict=True)
        print("  ".join(c.ljust(w) if i <= len(first) else c.rjust(w) for i, (c, w) in enumerate(cells)))
    print()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--greedy", action="store_true", help="add the docs' example greedy planner")
    parser.add_argument("--planner", action="append", default=[], help="another planner, as cemrs bench takes it")
    parser.add_argument("-o", "--output", type=Path, help=f"the bench's folder, where it resumes (default: {FRESH}, "
                        "emptied first)")
    parser.add_argument("--workers", type=int, default=1, help="Dask workers (default 1: runs never share cores)")
    args = parser.parse_args()
    if not any(REFERENCE.glob("*.yaml")):
        sys.exit(f"no reference set in {REFERENCE}: run python benchmarks/make_reference.py")
    with tempfile.TemporaryDirectory(prefix="cemrs-bench-") as tmp:
        env = dict(os.environ)
        planners = [*PLANNERS, *args.planner]
        if args.greedy:
            site = greedy_site(Path(tmp) / "site")
            env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(site), str(GREEDY), env.get("PYTHONPATH")]))
            planners.append("greedy")
        out = args.output or FRESH
        if args.output is None and FRESH.exists():
            shutil.rmtree(FRESH)
        bounds = ["--bounds", str(REFERENCE / "optima.json")] if (REFERENCE / "optima.json").exists() else []
        print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores at the start", flush=True)
        clock = time.perf_counter()
        cmd = [sys.executable, "-m", "cemrs_core.cli", "bench", *(f"--planner={p}" for p in planners),
               str(REFERENCE), *bounds, "-o", str(out), "--workers", str(args.workers)]
        subprocess.run(cmd, check=True, env=env)
        summary = json.loads((out / "summary.json").read_text())
        print(f"\n{summary['problems']} problems, {summary['runs']} runs in {time.perf_counter() - clock:.0f} s; "
              f"load average {os.getloadavg()[0]:.1f} at the end; the report: {out / 'report.md'}\n")
        table(summary["overall"], [])
        table(summary["by_size"], ["size"])
        table(summary["groups"], ["family", "size"])


if __name__ == "__main__":
    main()
