"""A bench's rows: ``BenchRow`` (one planner on one problem) and runs.csv.

Rows are appended to the CSV as they finish, flushed, so an interrupted bench loses no
finished run, and the whole file is rewritten sorted when the bench ends (the same rows:
the same bytes, whatever order they finished in). Numbers are written to 4 decimals
(gaps, fractions, to 6), and every row is used as the CSV holds it, so a resumed bench
reports what a fresh one does. The columns are ``COLUMNS``; docs/bench.md says what each
holds.
"""

from __future__ import annotations

import contextlib
import csv
import io
import math
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, fields
from pathlib import Path

from cemrs_core.plugin import CemrsError

# what a run ended in: a checked plan, no plan (the planner's answer), a plan the check
# refused, or no answer at all (the planner raised, its process died, or --timeout passed)
STATUSES = ("solved", "infeasible", "invalid", "failed")
Key = tuple[str, str, int]  # (problem, planner's ref, seed): what a resumed bench finds a run by


@dataclass(frozen=True)
class BenchRow:
    problem: str
    family: str
    size: str
    planner: str  # the label (LABEL=... on the command line, else the ref)
    ref: str  # NAME[:K=V,...], options sorted
    seed: int
    status: str
    makespan: float | None = None  # s, of a solved run
    seconds: float | None = None  # wall clock of plan(), cold; None with --no-timings
    time_limit_reached: bool | None = None  # None: the run gave no stats
    lower_bound: float | None = None  # s, proven by the planner (exact's stats.lower_bound)
    optimal: bool | None = None  # the planner says it proved its plan optimal (None: it does not say)
    incumbents: tuple[tuple[float, float], ...] | None = None  # (seconds, makespan) as the planner found them
    gap_best: float | None = None  # makespan / best plan of any planner of the bench - 1
    gap_bound: float | None = None  # makespan / best proven lower bound - 1
    error: str = ""  # what failed, what the check found, or the planner's causes of no plan

    @property
    def key(self) -> Key:
        return (self.problem, self.ref, self.seed)

    @property
    def solved(self) -> bool:
        return self.status == "solved" and self.makespan is not None


COLUMNS = tuple(f.name for f in fields(BenchRow))
_FLOATS4 = ("makespan", "seconds", "lower_bound")
_FLOATS6 = ("gap_best", "gap_bound")
_BOOLS = ("time_limit_reached", "optimal")


def _num(x: float | None, digits: int) -> str:
    if x is None or not math.isfinite(x):
        return ""
    return f"{x:.{digits}f}"


def as_csv(row: BenchRow) -> dict[str, str]:
    out = {name: str(getattr(row, name)) for name in COLUMNS}
    for name in _FLOATS4:
        out[name] = _num(getattr(row, name), 4)
    for name in _FLOATS6:
        out[name] = _num(getattr(row, name), 6)
    for name in _BOOLS:
        value = getattr(row, name)
        out[name] = "" if value is None else str(value).lower()
    out["incumbents"] = "" if row.incumbents is None else " ".join(f"{t:.4f}:{m:.4f}" for t, m in row.incumbents)
    out["error"] = " ".join(row.error.split())
    return out


def _float(text: str) -> float | None:
    return None if text == "" else float(text)


def _bool(text: str) -> bool | None:
    if text == "":
        return None
    if text not in ("true", "false"):
        raise ValueError(f"expected true or false, got {text!r}")
    return text == "true"


def _incumbents(text: str) -> tuple[tuple[float, float], ...] | None:
    if text == "":
        return None
    pairs = []
    for item in text.split():
        t, _, m = item.partition(":")
        pairs.append((float(t), float(m)))
    return tuple(pairs)


def parse(values: dict[str, str]) -> BenchRow:
    if values["status"] not in STATUSES:
        raise ValueError(f"status {values['status']!r} is not one of {', '.join(STATUSES)}")
    return BenchRow(
        problem=values["problem"], family=values["family"], size=values["size"], planner=values["planner"],
        ref=values["ref"], seed=int(values["seed"]), status=values["status"],
        makespan=_float(values["makespan"]), seconds=_float(values["seconds"]),
        time_limit_reached=_bool(values["time_limit_reached"]), lower_bound=_float(values["lower_bound"]),
        optimal=_bool(values["optimal"]), incumbents=_incumbents(values["incumbents"]),
        gap_best=_float(values["gap_best"]), gap_bound=_float(values["gap_bound"]), error=values["error"],
    )


def reread(row: BenchRow) -> BenchRow:
    """The row as the CSV holds it."""
    return parse(as_csv(row))


def read_rows(csv_path: Path) -> list[BenchRow]:
    """The complete rows of a runs CSV, in file order (a half-written last line is left out)."""
    try:
        text = csv_path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise CemrsError(f"{csv_path}: cannot read: {exc}") from None
    text = text[: text.rfind("\n") + 1]  # every row we write ends with a newline
    reader = csv.DictReader(io.StringIO(text))
    missing = [c for c in COLUMNS if c not in (reader.fieldnames or ())]
    if missing:
        raise CemrsError(f"{csv_path}: not a runs CSV of cemrs bench: no column '{missing[0]}'")
    out = []
    for values in reader:
        if None in values.values() or None in values:
            raise CemrsError(f"{csv_path}: line {reader.line_num}: expected {len(reader.fieldnames or ())} columns")
        try:
            out.append(parse(values))
        except ValueError as exc:
            raise CemrsError(f"{csv_path}: line {reader.line_num}: {exc}") from None
    return out


def sort_key(row: BenchRow) -> tuple[str, int, int, str, str, int]:
    robots, _, tasks = row.size.partition("x")
    return (row.family, int(robots or 0), int(tasks or 0), row.problem, row.planner, row.seed)


def write_rows(csv_path: Path, rows: Iterable[BenchRow]) -> None:
    """The whole CSV, sorted by family, size, problem and planner, through a temporary file."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for row in sorted(rows, key=sort_key):
        writer.writerow(as_csv(row))
    tmp = csv_path.with_name(csv_path.name + ".tmp")
    try:
        csv_path.parent.mkdir(parents=True, exist_ok=True)
        tmp.write_text(buffer.getvalue(), encoding="utf-8")
        tmp.replace(csv_path)
    except OSError as exc:
        raise CemrsError(f"{csv_path}: cannot write: {exc.strerror or exc}") from None


@contextlib.contextmanager
def appender(csv_path: Path | None) -> Iterator[Callable[[BenchRow], None]]:
    """Appends one row at a time, flushed."""
    if csv_path is None:
        yield lambda row: None
        return
    with csv_path.open("a", encoding="utf-8", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")

        def append(row: BenchRow) -> None:
            writer.writerow(as_csv(row))
            f.flush()

        yield append
