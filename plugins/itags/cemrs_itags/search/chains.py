"""The improvement phase's chains side by side: ``Chains``, each chain but the first a
``Forked`` job, run in a forked child while this process goes on.

The improvement phase runs several chains of its local search from different starts; each
is deterministic (its budget is work), so running them in parallel changes only the wall
time, never the plan. Where ``os.fork`` is missing (Windows) or the child fails, ``result``
runs the job here: the same result, later. Children are plain forks, not ``multiprocessing``
processes, so a plan made inside a daemonic process (a Dask worker) can still use them.
"""

from __future__ import annotations

import os
import pickle
import signal
import warnings
from collections.abc import Callable
from functools import partial
from typing import TYPE_CHECKING, Any, Generic, TypeVar

from cemrs_itags.search.fill import Coalitions
from cemrs_itags.search.improve import FREE, Improvement, Improver

if TYPE_CHECKING:
    from cemrs_itags.options import ItagsOptions
    from cemrs_itags.search.best_first import AllocationSearch
    from cemrs_itags.tables import Tables

T = TypeVar("T")


class Forked(Generic[T]):
    """``job`` started in a forked child at once; ``result`` waits for it."""

    def __init__(self, job: Callable[[], T]) -> None:
        self.job = job
        self._child: tuple[int, int] | None = None  # (pid, read end of its pipe)
        if hasattr(os, "fork"):
            self._child = _fork(job)

    def result(self) -> T:
        """The job's result: the child's, or the job run here when the child has none."""
        got = self._collect()
        return self.job() if got is None else got[0]

    def cancel(self) -> None:
        """Stop the child (a result no longer wanted, or an error on this side)."""
        if self._child is None:
            return
        pid, read = self._child
        self._child = None
        try:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
        except OSError:
            pass
        os.close(read)

    def _collect(self) -> tuple[Any] | None:
        if self._child is None:
            return None
        pid, read = self._child
        self._child = None
        try:
            with os.fdopen(read, "rb") as pipe:
                data = pipe.read()  # before waiting: a result larger than the pipe's buffer blocks the child
        finally:
            _, status = os.waitpid(pid, 0)
        if os.waitstatus_to_exitcode(status) != 0 or not data:
            return None
        try:
            return (pickle.loads(data),)
        except Exception:  # noqa: BLE001 - a broken result is no result: the job runs here
            return None


def _fork(job: Callable[[], object]) -> tuple[int, int] | None:
    try:
        read, write = os.pipe()
    except OSError:
        return None
    try:
        with warnings.catch_warnings():
            # Python 3.12+ warns of fork() in a threaded process (a Dask worker, the console):
            # locks other threads hold stay locked in the child. This child only computes
            # with its own objects and leaves by os._exit, without logging or I/O but its pipe.
            warnings.simplefilter("ignore", DeprecationWarning)
            pid = os.fork()
    except OSError:
        os.close(read)
        os.close(write)
        return None
    if pid == 0:  # the child: the job, its pickled result to the pipe, and out without cleanup
        code = 1
        try:
            os.close(read)
            data = pickle.dumps(job(), protocol=pickle.HIGHEST_PROTOCOL)
            with os.fdopen(write, "wb") as out:
                out.write(data)
            code = 0
        except BaseException:  # noqa: BLE001, S110 - the parent runs the job itself
            pass
        finally:
            os._exit(code)  # no atexit handlers, no flushing of buffers the parent owns
    os.close(write)
    return pid, read


class Chains:
    """The improvement phase's ``improve_chains`` chains (``improve.Improver``), chain i seeded
    ``seed + i``: the even ones from the searched allocation, the odd ones from the default
    plan, forked as soon as it exists (before the search, which they overlap). A problem
    CP-SAT takes whole (at most ``FREE`` tasks) needs one chain."""

    def __init__(self, tables: Tables, search: AllocationSearch, options: ItagsOptions, seed: int) -> None:
        self.t, self.filler, self.opts, self.seed = tables, search.filler, options, seed
        wanted = options.improve_seconds > 0 and tables.n_tasks > FREE
        self.n = options.improve_chains if wanted else 1
        default = self.filler.default
        self._forks: dict[int, Forked[Improvement]] = {
            i: Forked(partial(self._run, i, default)) for i in range(1, self.n, 2) if all(default)}

    def run(self, searched: Coalitions) -> list[Improvement]:
        """Every chain's improvement, in chain order (the first here)."""
        try:
            for i in range(1, self.n):
                if i not in self._forks:
                    self._forks[i] = Forked(partial(self._run, i, searched))
            first = self._run(0, searched)
            return [first, *(self._forks.pop(i).result() for i in range(1, self.n))]
        finally:
            self.cancel()

    def cancel(self) -> None:
        """Stop the chains still running (none wanted: the search ran out of time)."""
        for fork in self._forks.values():
            fork.cancel()
        self._forks.clear()

    def _run(self, i: int, start: Coalitions) -> Improvement:
        return Improver(self.t, self.filler, self.opts, self.seed + i).run(start, self.opts.improve_seconds)
