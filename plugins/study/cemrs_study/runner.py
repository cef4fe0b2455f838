"""Running the study: one run per ``RunSpec``, many on Dask, rows kept in a CSV.

A run is one simulated operator checking one scenario with one explainer's help
(``run_operator``). ``run_many`` runs them on ``dask.distributed`` (a ``LocalCluster`` of
processes on this machine, or the scheduler given), or serially in this process, and
appends each row to the CSV as it finishes. An interrupted study resumes: specs whose
row is in the CSV are not run again (failed ones are), and the final CSV is rewritten
sorted by spec, so the same specs give the same bytes whatever the finishing order or
the number of workers.

The CSV has the columns ``COLUMNS`` of ``cemrs_core.app.scoring`` plus ``planner`` and
``budget``, which a ``RunRow`` does not hold but a spec needs to be told apart on resume.
A CSV written before a column of ``LATER_COLUMNS`` existed is read with that column empty.
"""

from __future__ import annotations

import contextlib
import csv
import functools
import io
import logging
import os
import typing
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

from cemrs_core.app import COLUMNS, LATER_COLUMNS, Plugins, RunRow, Truth, load_with_truth, parse_ref, run_operator
from cemrs_core.plugin import DEFAULTS, CemrsError
from cemrs_study.corrupt import STUDY_ERRORS, corrupted, study_base
from cemrs_study.progress import RunProgress

BUDGET = 20  # foils an operator may ask in one run, unless told
EXTRA_COLUMNS = ("planner", "budget")
CSV_COLUMNS = (*COLUMNS, *EXTRA_COLUMNS)

# (scenario, kind, explainer, operator, seed, threshold, planner, budget): what tells runs apart
# in a CSV. The errors are not in it: a kind stands for its errors (study type i, a file's stem).
Key = tuple[str, str, str, str, int, float, str, int]


@dataclass(frozen=True, order=True)
class RunSpec:
    """One run: an operator checks a scenario with an explainer's help."""

    scenario: str  # base scenario ref ("sar-2" or a path)
    errors: tuple[int, int, int] | None  # (robot, task, speed) to inject with seed; None: the file's own truth block
    kind: str  # the study scenario type label ("1".."6", or the file's stem)
    explainer: str
    operator: str
    seed: int
    threshold: float = DEFAULTS.threshold
    planner: str = DEFAULTS.planner
    budget: int = BUDGET  # foils per run

    @property
    def key(self) -> Key:
        return (self.scenario, self.kind, self.explainer, self.operator, self.seed, _z(self.threshold),
                self.planner, self.budget)


def _z(threshold: float) -> float:
    """Z as the CSV holds it (4 decimals), so a spec finds its row again on resume."""
    return float(f"{threshold:.4f}")


def study_specs(explainers: Iterable[str], operators: Iterable[str], seeds: int,
                thresholds: Iterable[float] = (DEFAULTS.threshold,), budget: int = BUDGET,
                planner: str = DEFAULTS.planner) -> list[RunSpec]:
    """The paper's six study scenario types (type i: sar-i with the i-th error tuple), for
    every explainer, operator, Z and seed 0 .. seeds-1; sorted."""
    explainers, operators, thresholds = list(explainers), list(operators), list(thresholds)
    return sorted(
        RunSpec(study_base(i), errors, str(i), e, o, s, z, planner, budget)
        for i, errors in enumerate(STUDY_ERRORS, 1)
        for e in explainers for o in operators for z in thresholds for s in range(seeds)
    )


# --- one run ------------------------------------------------------------------------
# Kept per process: a Dask worker loads the plugins once and keeps each pipeline's planner,
# with its motion-plan cache, warm from one run to the next. Planning depends only on its
# input and seed, so a warm cache changes how fast a run is, never its result.
@functools.cache
def _plugins() -> Plugins:
    return Plugins.load()


@functools.cache
def _pipeline(planner: str, explainer: str, threshold: float) -> Any:
    name, options = parse_ref(explainer, "explainer")  # "cemrs:style=paper": an explainer with options
    return _plugins().pipeline(planner, name, explainer_options=options, threshold=threshold)


def operator_of(ref: str, seed: int) -> Any:
    """A fresh operator for one run from its label (``expectant:diagnose=false``)."""
    name, options = parse_ref(ref, "operator")
    return _plugins().operator(name, options, seed=seed)


def clear_caches() -> None:
    """Forget this process's plugins and pipelines (after installing or registering a plugin)."""
    _pipeline.cache_clear()
    _plugins.cache_clear()


def scenario_of(spec: RunSpec) -> tuple[Any, Truth]:
    """The corrupted domain and its truth: injected with the spec's seed, or the file's own."""
    if spec.errors is not None:
        return corrupted(spec.scenario, spec.errors, spec.seed)
    domain, truth = load_with_truth(spec.scenario)
    return domain, truth if truth is not None else Truth(())


def run_one(spec: RunSpec) -> RunRow:
    """Play one run. A failure of the run itself (a scenario that does not load, an unknown
    plugin, a plugin that raises) is not raised: the row's ``error`` says what failed."""
    counts = spec.errors or (0, 0, 0)
    try:
        domain, truth = scenario_of(spec)
        groups = [e.group for e in truth.injected()]
        counts = (groups.count("robot"), groups.count("task"), groups.count("speed"))
        pipeline = _pipeline(spec.planner, spec.explainer, spec.threshold)
        operator = operator_of(spec.operator, spec.seed)
        result = run_operator(pipeline, operator, domain, truth, budget=spec.budget)
    except Exception as exc:  # recorded in the row; the other runs go on
        return failed_row(spec, exc, counts)
    return RunRow.of(result.score, scenario=spec.scenario, kind=spec.kind, explainer=spec.explainer,
                     operator=spec.operator, seed=spec.seed, threshold=spec.threshold, foils=result.foils,
                     words=result.words, critical=result.critical, fixed_after=result.fixed_after)


def failed_row(spec: RunSpec, exc: BaseException, counts: tuple[int, int, int] | None = None) -> RunRow:
    """The row of a run that failed: its spec, the error counts if known, and the error."""
    robot, task, speed = counts or spec.errors or (0, 0, 0)
    text = str(exc) if isinstance(exc, CemrsError) else f"{type(exc).__name__}: {exc}"
    return RunRow(spec.scenario, spec.kind, spec.explainer, spec.operator, spec.seed, spec.threshold,
                  robot, task, speed, None, None, None, 0, 0, 0, 0, None, None, None, 0,
                  error=" ".join(text.split()) or type(exc).__name__)


# --- many runs ----------------------------------------------------------------------
def run_many(specs: Sequence[RunSpec], *, csv_path: Path | None = None, scheduler: str | None = None,
             workers: int | None = None, in_process: bool = False, progress: bool = True) -> list[RunRow]:
    """Every spec's row, sorted by spec; with ``csv_path``, kept there as they finish.

    On a ``LocalCluster`` of ``workers`` processes (default: the CPU count), on the Dask
    scheduler at ``scheduler`` (``tcp://host:port``; its workers need cemrs-study installed),
    or serially here with ``in_process``. Rows already in the CSV are kept (and so are rows
    of specs not asked for now); specs with the same ``key`` are one run. The rows returned
    are as the CSV holds them (floats to 4 decimals), whether run now or read back."""
    wanted = {s.key: s for s in specs}
    rows: dict[Key, tuple[RunRow, str, int]] = {}
    if csv_path is not None and csv_path.exists():
        rows = {k: v for k, v in _read_keyed(csv_path).items() if not (v[0].error and k in wanted)}
    todo = [spec for key, spec in sorted(wanted.items()) if key not in rows]
    # workers first: a scheduler that cannot be reached is an error before any file or progress bar
    with _execute(todo, scheduler, workers, in_process) as done:
        if csv_path is not None:
            _rewrite(csv_path, rows)  # also drops a half-written last line before appending
        with _appender(csv_path) as append, RunProgress(len(wanted), len(wanted) - len(todo), enabled=progress) as bar:
            for spec, row in done:
                row = _reread(row)  # as the CSV holds it, so a resumed study reports the same numbers
                rows[spec.key] = (row, spec.planner, spec.budget)
                append(row, spec.planner, spec.budget)
                bar.advance(failed=bool(row.error))
    if csv_path is not None:
        _rewrite(csv_path, rows)
    return [rows[key][0] for key in sorted(wanted)]


@contextlib.contextmanager
def _execute(todo: Sequence[RunSpec], scheduler: str | None, workers: int | None,
             in_process: bool) -> Iterator[Iterator[tuple[RunSpec, RunRow]]]:
    """The finished runs, one by one, in the order they finish."""
    if in_process or not todo:
        yield ((spec, run_one(spec)) for spec in todo)
        return
    client, close = _connect(scheduler, workers, len(todo))
    try:
        yield _finished(client, todo)
    finally:
        close()


def _finished(client: Any, todo: Sequence[RunSpec]) -> Iterator[tuple[RunSpec, RunRow]]:
    from dask.distributed import as_completed

    futures = client.map(run_one, list(todo), pure=False)
    specs = {f.key: s for f, s in zip(futures, todo, strict=True)}
    for future in as_completed(futures):
        spec = specs[future.key]
        try:
            row = future.result()
        except Exception as exc:  # the run never finished: a worker died, or cannot import the study
            row = failed_row(spec, exc)
        yield spec, row


def _connect(scheduler: str | None, workers: int | None, runs: int) -> tuple[Any, Callable[[], None]]:
    from dask.distributed import Client, LocalCluster  # Dask starts only when a study runs on it

    from cemrs_study.workers import IgnoreCtrlC

    if scheduler is not None:
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError, ValueError) as exc:
            raise CemrsError(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None
        return client, client.close
    n = max(1, min(workers or os.cpu_count() or 1, runs))
    # The scheduler and the nannies log in this process at INFO (Dask's default config)
    # through the CLI's root handler; silence_logs alone does not reach them.
    for name in ("distributed", "dask"):
        logging.getLogger(name).setLevel(logging.ERROR)
    # processes, one thread each: a planner and its caches are not shared between threads;
    # no dashboard, so no port to clash with another study on this machine; Dask's own warnings
    # (a worker slow to exit once the runs are in) are not the user's business: a run's failure is in its row
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                           silence_logs=logging.ERROR)
    client = Client(cluster)
    # The terminal sends Ctrl-C to every process of the group: this one stops the study and
    # closes the cluster, and the workers ignore it rather than die mid-run printing their
    # tracebacks (a spawned interpreter installs its own handler, whatever it inherited).
    client.register_plugin(IgnoreCtrlC(), name="cemrs-ignore-ctrl-c")

    def close() -> None:
        client.close()
        cluster.close()

    return client, close


# --- the CSV ------------------------------------------------------------------------
def _as_csv(row: RunRow, planner: str, budget: int) -> dict[str, str]:
    return {**row.as_csv(), "planner": planner, "budget": str(budget)}


def _converter(tp: Any) -> Callable[[str], Any]:
    args = typing.get_args(tp)
    base = next(a for a in args if a is not type(None)) if args else tp
    if type(None) in args:
        return lambda text: None if text == "" else base(text)
    return typing.cast(Callable[[str], Any], base)


_HINTS = typing.get_type_hints(RunRow)
_CONVERT = {f.name: _converter(_HINTS[f.name]) for f in fields(RunRow)}


def _parse(values: dict[str, str]) -> RunRow:
    return RunRow(**{name: convert(values.get(name, "")) for name, convert in _CONVERT.items()})


def _reread(row: RunRow) -> RunRow:
    return _parse(row.as_csv())


def _records(csv_path: Path, needed: Sequence[str]) -> Iterator[tuple[int, dict[str, str]]]:
    """(line, values) of every complete row; a half-written last line is left out."""
    try:
        text = csv_path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise CemrsError(f"{csv_path}: cannot read: {exc}") from None
    text = text[: text.rfind("\n") + 1]  # every row we write ends with a newline
    reader = csv.DictReader(io.StringIO(text))
    missing = [c for c in needed if c not in (reader.fieldnames or ()) and c not in LATER_COLUMNS]
    if missing:
        raise CemrsError(f"{csv_path}: not a runs CSV of cemrs study: no column '{missing[0]}'")
    for values in reader:
        if None in values.values() or None in values:
            raise CemrsError(f"{csv_path}: line {reader.line_num}: expected {len(reader.fieldnames or ())} columns")
        yield reader.line_num, values


def read_rows(csv_path: Path) -> list[RunRow]:
    """The rows of a runs CSV in file order (columns beyond ``COLUMNS`` are ignored)."""
    out = []
    for line, values in _records(csv_path, COLUMNS):
        try:
            out.append(_parse(values))
        except ValueError as exc:
            raise CemrsError(f"{csv_path}: line {line}: {exc}") from None
    return out


def _read_keyed(csv_path: Path) -> dict[Key, tuple[RunRow, str, int]]:
    out: dict[Key, tuple[RunRow, str, int]] = {}
    for line, values in _records(csv_path, CSV_COLUMNS):
        try:
            row, planner, budget = _parse(values), values["planner"], int(values["budget"])
        except ValueError as exc:
            raise CemrsError(f"{csv_path}: line {line}: {exc}") from None
        key = (row.scenario, row.kind, row.explainer, row.operator, row.seed, _z(row.threshold), planner, budget)
        out[key] = (row, planner, budget)
    return out


def _rewrite(csv_path: Path, rows: dict[Key, tuple[RunRow, str, int]]) -> None:
    """The whole CSV, sorted by spec, through a temporary file and a rename."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=CSV_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for key in sorted(rows):
        writer.writerow(_as_csv(*rows[key]))
    tmp = csv_path.with_name(csv_path.name + ".tmp")
    try:
        csv_path.parent.mkdir(parents=True, exist_ok=True)
        tmp.write_text(buffer.getvalue(), encoding="utf-8")
        tmp.replace(csv_path)
    except OSError as exc:
        raise CemrsError(f"{csv_path}: cannot write: {exc.strerror or exc}") from None


@contextlib.contextmanager
def _appender(csv_path: Path | None) -> Iterator[Callable[[RunRow, str, int], None]]:
    """Appends one row at a time, flushed, so an interrupted study loses no finished run."""
    if csv_path is None:
        yield lambda row, planner, budget: None
        return
    with csv_path.open("a", encoding="utf-8", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=CSV_COLUMNS, lineterminator="\n")

        def append(row: RunRow, planner: str, budget: int) -> None:
            writer.writerow(_as_csv(row, planner, budget))
            f.flush()

        yield append
