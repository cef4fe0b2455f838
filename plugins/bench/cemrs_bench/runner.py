"""Running a bench: one run per ``RunSpec`` (a planner on a problem), many on Dask, rows in a CSV.

``run_one`` plans in a forked child (``isolate``) of a process that has loaded the plugins
and warmed each planner up on a problem of its own (``WARM_UP``, so a run pays no import),
but planned none of the bench's: every run starts with cold caches. The planner is made
fresh for the run through the plugin manager (the pipeline, with the hint planner ``exact``
asks for), and its plan is checked by the core's ``check_solution``, the check the pipeline
runs on every plan, called here so that a plan that breaks it is a row marked ``invalid``
with what it breaks. ``run_many`` runs specs on a ``LocalCluster``, on the scheduler given,
or one after another here, appending each row to the CSV as it finishes; a bench resumes:
specs whose row is in the CSV are not run again (failed ones are).
"""

from __future__ import annotations

import contextlib
import functools
import logging
import os
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cemrs_bench.isolate import ChildFailed, in_child, stop_all
from cemrs_bench.problems import Problem
from cemrs_bench.progress import RunProgress
from cemrs_bench.rows import BenchRow, Key, appender, read_rows, reread, write_rows
from cemrs_core.app import Plugins, open_scenario, parse_ref
from cemrs_core.plugin import CemrsError, Domain, check_solution, describe_cause

TIMEOUT = 3600.0  # s a run may take before it is stopped and recorded as failed, unless told
WARM_UP_LIMIT = 60.0  # s the warm-up plan may take

# A problem of the bench's own, planned once per process and planner before any run, so that
# the runs' seconds hold no first import (OR-tools, a planner's modules); its map is no
# bench problem's, so no run finds a cached path of it.
WARM_UP: dict[str, Any] = {
    "name": "cemrs-bench-warm-up", "traits": ["lift"],
    "map": {"bounds": [0, 0, 137, 89], "obstacles": [{"rect": [60, 20, 11, 40]}]},
    "robot_types": {"cart": {"speed": 2, "traits": {"lift": 1}}},
    "robots": [{"name": "cart1", "type": "cart", "start": [10, 10]},
               {"name": "cart2", "type": "cart", "start": [10, 80]}],
    "tasks": [{"name": "A", "origin": [120, 40], "destination": [30, 50], "duration": 5, "requires": {"lift": 2}},
              {"name": "B", "origin": [100, 80], "duration": 3, "requires": {"lift": 1}}],
    "precedence": [["A", "B"]],
}


@dataclass(frozen=True, order=True)
class PlannerRef:
    """A planner as the bench runs it: ``label`` in the report, ``name`` with ``options``."""

    label: str
    name: str
    options: tuple[tuple[str, str], ...] = ()

    @property
    def ref(self) -> str:
        """``NAME[:K=V,...]``, options sorted: the same planner however its options were typed."""
        return self.name + (":" + ",".join(f"{k}={v}" for k, v in self.options) if self.options else "")


def parse_planner(text: str, plugins: Plugins) -> PlannerRef:
    """``[LABEL=]NAME[:K=V,...]``, its planner and options checked now (one error, not a failed
    row per problem)."""
    head, colon, tail = text.partition(":")
    label, eq, name = head.rpartition("=")
    if not eq:
        label, name = "", head
    name, options = parse_ref(name + colon + tail, "planner")
    if eq and not label.strip():
        raise CemrsError(f"--planner '{text}': an empty label; give LABEL=NAME[:K=V,...] or NAME[:K=V,...]")
    spec = plugins.planner_spec(name)
    plugins.planner(spec.name, options)  # unknown or bad options: an OptionError now
    made = PlannerRef("", spec.name, tuple(sorted(options.items())))
    return PlannerRef(label.strip() or made.ref, made.name, made.options)


@dataclass(frozen=True, order=True)
class RunSpec:
    problem: Problem
    planner: PlannerRef
    seed: int = 0
    timings: bool = True  # False (--no-timings): no seconds and no incumbent times in the row
    timeout: float = TIMEOUT

    @property
    def key(self) -> Key:
        return (self.problem.name, self.planner.ref, self.seed)


# --- one run ------------------------------------------------------------------------
@functools.cache
def _plugins() -> Plugins:
    return Plugins.load()


@functools.cache
def _warm(ref: PlannerRef, seed: int, limit: float) -> None:
    """Plan ``WARM_UP`` once in this process with this planner, waiting ``limit`` seconds at
    most (a planner that hangs on it would hang here, outside any run's timeout; its thread is
    left to it); a failure is the runs' to tell."""

    def plan() -> None:
        with contextlib.suppress(Exception):
            domain = Domain.model_validate(WARM_UP)
            pipeline = _plugins().pipeline(ref.name, None, planner_options=dict(ref.options), seed=seed, check=False)
            pipeline.plan(domain)

    thread = threading.Thread(target=plan, name="cemrs-bench-warm-up", daemon=True)
    thread.start()
    thread.join(limit)


def _row(spec: RunSpec, status: str, **values: Any) -> BenchRow:
    p = spec.problem
    return BenchRow(p.name, p.family, p.size, spec.planner.label, spec.planner.ref, spec.seed, status, **values)


def measure(spec: RunSpec) -> BenchRow:
    """Plan the problem with a fresh planner, time and check the plan (here, in this process)."""
    try:
        plugins = _plugins()
        domain = open_scenario(spec.problem.source, plugins)
        pipeline = plugins.pipeline(spec.planner.name, None, planner_options=dict(spec.planner.options),
                                    seed=spec.seed, check=False)
        began = time.perf_counter()
        solution = pipeline.plan(domain)  # still inside the planner's error boundary
        seconds = time.perf_counter() - began
        problems = check_solution(domain, solution)
    except Exception as exc:  # recorded in the row; the other runs go on
        return failed(spec, exc)
    stats: dict[str, Any] = dict(solution.stats)  # a planner's own keys too (exact's lower_bound, optimal)
    trace = stats.get("incumbent_seconds")
    values: dict[str, Any] = {
        "seconds": seconds if spec.timings else None,
        "time_limit_reached": bool(stats.get("time_limit_reached", False)),
        "lower_bound": _number(stats.get("lower_bound")),
        "optimal": stats["optimal"] if isinstance(stats.get("optimal"), bool) else None,
        "incumbents": _trace(trace) if spec.timings and trace is not None else None,
    }
    if problems:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        return _row(spec, "invalid", error=f"the check: {problems[0]}{more}", **values)
    if not solution.feasible or solution.makespan is None:
        why = "; ".join(describe_cause(c) for c in solution.causes) or "no cause named"
        return _row(spec, "infeasible", error=f"no plan: {why}", **values)
    return _row(spec, "solved", makespan=solution.makespan, **values)


def _number(x: object) -> float | None:
    return float(x) if isinstance(x, int | float) and not isinstance(x, bool) else None


def _trace(trace: object) -> tuple[tuple[float, float], ...] | None:
    try:
        return tuple((float(t), float(m)) for t, m in trace)  # type: ignore[attr-defined]
    except (TypeError, ValueError):
        return None  # not [[seconds, makespan], ...]: a planner's own key of that name


def failed(spec: RunSpec, exc: BaseException) -> BenchRow:
    text = str(exc) if isinstance(exc, CemrsError | ChildFailed) else f"{type(exc).__name__}: {exc}"
    return _row(spec, "failed", error=" ".join(text.split()) or type(exc).__name__)


def run_one(spec: RunSpec) -> BenchRow:
    """One run in a forked child of this (warmed, never planning) process."""
    _warm(spec.planner, spec.seed, min(spec.timeout, WARM_UP_LIMIT))
    try:
        return in_child(functools.partial(measure, spec), spec.timeout)
    except ChildFailed as exc:
        return failed(spec, exc)


# --- many runs ----------------------------------------------------------------------
def run_many(specs: Sequence[RunSpec], *, csv_path: Path | None = None, scheduler: str | None = None,
             workers: int | None = None, in_process: bool = False, progress: bool = True) -> list[BenchRow]:
    """Every spec's row, as the CSV holds it; with ``csv_path``, kept there as they finish.

    On a ``LocalCluster`` of ``workers`` processes (default: the CPU count), on the Dask
    scheduler at ``scheduler`` (its workers need cemrs-bench and the planners installed), or
    one after another from this process with ``in_process``. Rows in the CSV of specs not
    asked now are kept in it."""
    wanted = {s.key: s for s in specs}
    kept: dict[Key, BenchRow] = {}
    if csv_path is not None and csv_path.exists():
        kept = {r.key: r for r in read_rows(csv_path) if not (r.status == "failed" and r.key in wanted)}
    todo = [spec for key, spec in sorted(wanted.items()) if key not in kept]
    with _execute(todo, scheduler, workers, in_process) as done:
        if csv_path is not None:
            write_rows(csv_path, kept.values())  # also drops a half-written last line before appending
        with appender(csv_path) as append, RunProgress(len(wanted), len(wanted) - len(todo), enabled=progress) as bar:
            for spec, row in done:
                row = reread(row)
                kept[spec.key] = row
                append(row)
                bar.advance(failed=row.status == "failed")
    # a kept row takes the label and problem details given now (a label is not part of the key)
    out = []
    for key, spec in sorted(wanted.items()):
        values = {k: getattr(kept[key], k) for k in _MEASURED}
        if not spec.timings:  # a row run with timings, read back for a bench without them
            values.update(seconds=None, incumbents=None)
        out.append(_row(spec, kept[key].status, **values))
    return out


_MEASURED = ("makespan", "seconds", "time_limit_reached", "lower_bound", "optimal", "incumbents", "error")


@contextlib.contextmanager
def _execute(todo: Sequence[RunSpec], scheduler: str | None, workers: int | None,
             in_process: bool) -> Iterator[Iterator[tuple[RunSpec, BenchRow]]]:
    """The finished runs, one by one, in the order they finish."""
    if in_process or not todo:
        yield ((spec, run_one(spec)) for spec in todo)
        return
    client, close = _connect(scheduler, workers, len(todo))
    try:
        yield _finished(client, todo)
    except BaseException:  # Ctrl-C, or an error here: the workers' runs stop now, not when their planners end
        with contextlib.suppress(Exception):
            client.run(stop_all)
        raise
    finally:
        close()


def _finished(client: Any, todo: Sequence[RunSpec]) -> Iterator[tuple[RunSpec, BenchRow]]:
    from dask.distributed import as_completed

    futures = client.map(run_one, list(todo), pure=False)
    specs = {f.key: s for f, s in zip(futures, todo, strict=True)}
    for future in as_completed(futures):
        spec = specs[future.key]
        try:
            row = future.result()
        except Exception as exc:  # the run never finished: a worker died, or cannot import the bench
            row = failed(spec, exc)
        yield spec, row


def _connect(scheduler: str | None, workers: int | None, runs: int) -> tuple[Any, Callable[[], None]]:
    from dask.distributed import Client, LocalCluster  # Dask starts only when a bench runs on it

    from cemrs_bench.workers import IgnoreCtrlC

    if scheduler is not None:
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError, ValueError) as exc:
            raise CemrsError(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None
        return client, client.close
    n = max(1, min(workers or os.cpu_count() or 1, runs))
    for name in ("distributed", "dask"):  # Dask's INFO lines are not the user's business
        logging.getLogger(name).setLevel(logging.ERROR)
    # processes, one thread each (a run forks its own child from the worker); no dashboard,
    # so no port to clash with another bench or study on this machine
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                           silence_logs=logging.ERROR)
    client = Client(cluster)
    # Ctrl-C reaches the whole process group: this process stops the bench and closes the
    # cluster, and the workers ignore it rather than die mid-run printing tracebacks
    client.register_plugin(IgnoreCtrlC(), name="cemrs-ignore-ctrl-c")

    def close() -> None:
        client.close()
        cluster.close()

    return client, close
