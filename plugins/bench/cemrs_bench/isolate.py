"""One job in a forked child: ``in_child(job, timeout)``.

Each bench run plans in a child forked from a process that has planned none of the bench's
problems, so no run finds another's paths or motion plans in a cache, and the seconds of
every run are those of a cold planner. The child is a plain fork (not ``multiprocessing``),
so a Dask worker, a daemonic process, can make it; it leads a process group of its own, so
a timeout or Ctrl-C stops it with every process it forked (ITAGS forks its improvement
chains), and the terminal's Ctrl-C reaches only the bench, which stops the child. Where
``os.fork`` is missing (Windows) the job runs here, caches and all.
"""

from __future__ import annotations

import os
import pickle
import select
import signal
import time
import warnings
from collections.abc import Callable
from typing import TypeVar

T = TypeVar("T")
_RUNNING: set[int] = set()  # this process's children still planning (stop_all stops them)


class ChildFailed(Exception):
    """The child gave no result: the job raised (the message says what), the child died,
    or ``timeout`` passed (``timed_out``)."""

    def __init__(self, message: str, timed_out: bool = False) -> None:
        super().__init__(message)
        self.timed_out = timed_out


def in_child(job: Callable[[], T], timeout: float | None = None) -> T:
    """``job()`` run in a forked child, its result pickled back (so it must pickle)."""
    if not hasattr(os, "fork"):
        return job()
    read, write = os.pipe()
    with warnings.catch_warnings():
        # Python 3.12+ warns of fork() in a threaded process (a Dask worker): the child only
        # plans with its own objects and leaves by os._exit, writing nothing but its pipe
        warnings.simplefilter("ignore", DeprecationWarning)
        pid = os.fork()
    if pid == 0:
        _child(job, read, write)
    os.close(write)
    _RUNNING.add(pid)
    try:
        os.setpgid(pid, pid)  # also done in the child: whichever runs first
    except OSError:
        pass
    try:
        data = _read_all(read, None if timeout is None else time.monotonic() + timeout)
    except BaseException:
        _kill(pid)
        raise
    finally:
        os.close(read)
        _RUNNING.discard(pid)
    if data is None:
        _kill(pid)
        raise ChildFailed(f"no answer within {timeout:g} s (--timeout)", timed_out=True)
    _, status = os.waitpid(pid, 0)
    if not data:
        code = os.waitstatus_to_exitcode(status)
        raise ChildFailed(f"the run's process died ({'signal ' + str(-code) if code < 0 else 'exit ' + str(code)})")
    ok, value = pickle.loads(data)
    if not ok:
        raise ChildFailed(value)
    return value


def _child(job: Callable[[], object], read: int, write: int) -> None:
    code = 1
    try:
        os.close(read)
        try:
            os.setpgid(0, 0)
        except OSError:
            pass
        try:
            data = pickle.dumps((True, job()), protocol=pickle.HIGHEST_PROTOCOL)
        except Exception as exc:  # noqa: BLE001 - the parent raises it as text: not every exception unpickles
            data = pickle.dumps((False, f"{type(exc).__name__}: {exc}"))
        with os.fdopen(write, "wb") as out:
            out.write(data)
        code = 0
    except BaseException:  # noqa: BLE001, S110 - the parent reports a child without a result
        pass
    finally:
        os._exit(code)  # no atexit handlers, no flushing of buffers the parent owns


def _read_all(fd: int, deadline: float | None) -> bytes | None:
    """Everything the child writes until it closes the pipe; None when ``deadline`` passes."""
    chunks: list[bytes] = []
    while True:
        wait = None if deadline is None else max(0.0, deadline - time.monotonic())
        ready, _, _ = select.select([fd], [], [], wait)
        if not ready:
            return None
        chunk = os.read(fd, 1 << 16)
        if not chunk:
            return b"".join(chunks)
        chunks.append(chunk)


def stop_all() -> int:
    """Stop every child of this process still planning (a bench interrupted: a Dask worker is
    told to, so that its run ends now rather than when its planner does); each waiting
    ``in_child`` then raises ``ChildFailed``. The number stopped."""
    return sum(_signal(pid) for pid in list(_RUNNING))


def _signal(pid: int) -> bool:
    """SIGKILL to the child's process group (what it forked too), or to the child alone."""
    for kill in (os.killpg, os.kill):
        try:
            kill(pid, signal.SIGKILL)
            return True
        except OSError:
            continue
    return False


def _kill(pid: int) -> None:
    """The child and everything it forked, stopped and reaped."""
    _signal(pid)
    try:
        os.waitpid(pid, 0)
    except OSError:
        pass
