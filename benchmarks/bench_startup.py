"""How long the commands take from a fresh process, start-up included (issue 13's targets).

Each command runs ``RUNS`` times in a new interpreter (``.venv/bin/cemrs``); the table gives
the median and the worst wall-clock seconds and the target. ``cemrs plan sar-1`` includes
its planning, which it reports itself on stderr. Run on a quiet machine: the numbers are
wall time.

Two rows without cemrs give the floor: a bare interpreter, and one that only imports what
planning cannot do without (numpy, pydantic, click, PyYAML, OR-tools' CP-SAT extension)
and reads the installed entry points, as every command does. The byte-code of cemrs's own
modules is compiled first, as an install does (``PYTHONDONTWRITEBYTECODE`` would otherwise
make each run compile them again).

    .venv/bin/python benchmarks/bench_startup.py
"""

from __future__ import annotations

import compileall
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

RUNS = 7
CEMRS = str(Path(sys.executable).with_name("cemrs"))
ROOT = Path(__file__).resolve().parent.parent
FLOOR = ("import numpy, pydantic, click, yaml, importlib.metadata as m; "
         "from ortools.sat.python import cp_model_helper; m.entry_points(group='cemrs')")
COMMANDS: list[tuple[list[str], float | None]] = [  # arguments, target seconds (None: no target)
    (["--help"], 0.3), (["scenarios"], 0.3), (["plugins"], 0.3), (["plan", "sar-1"], 0.6),
    (["explain", "sar-1", "--foil", "ambulance1 -> D1"], None),
]


def timed(command: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True)
    return time.perf_counter() - start


def row(label: str, command: list[str], target: float | None) -> None:
    timed(command)  # the first run warms the file cache
    times = [timed(command) for _ in range(RUNS)]
    median = statistics.median(times)
    goal, ok = ("—", "") if target is None else (f"{target:.1f}", "yes" if median <= target else "NO")
    print(f"{label:<48} {median:>9.3f} {max(times):>8.3f} {goal:>7}  {ok}")


def main() -> None:
    for folder in [ROOT / "cemrs_core", *sorted((ROOT / "plugins").glob("*/cemrs_*"))]:
        compileall.compile_dir(str(folder), quiet=1)
    print(f"load average at the start: {os.getloadavg()[0]:.2f} (2 cores)")
    print(f"{'command':<48} {'median s':>9} {'worst s':>8} {'target':>7}  ok")
    row("python -c pass", [sys.executable, "-c", "pass"], None)
    row("python: the libraries planning needs (floor)", [sys.executable, "-c", FLOOR], None)
    for args, target in COMMANDS:
        row("cemrs " + " ".join(args), [CEMRS, *args], target)


if __name__ == "__main__":
    main()
