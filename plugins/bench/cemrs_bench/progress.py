"""The bench's progress bar: runs done of all, failures, time left; on stderr (stdout stays clean)."""

from __future__ import annotations

from types import TracebackType

from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TaskID,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)


class RunProgress:
    """``with RunProgress(total, done) as bar: ... bar.advance(failed=...)``; off when not ``enabled``."""

    def __init__(self, total: int, done: int = 0, *, enabled: bool = True) -> None:
        self.failed = 0
        self._progress = Progress(
            TextColumn("bench"), BarColumn(), MofNCompleteColumn(), TextColumn("runs"),
            TextColumn("{task.fields[failed]} failed"), TimeElapsedColumn(), TextColumn("left"),
            TimeRemainingColumn(), console=Console(stderr=True), disable=not enabled,
        )
        self._task: TaskID = self._progress.add_task("bench", total=total, completed=done, failed=0)

    def advance(self, *, failed: bool = False) -> None:
        self.failed += int(failed)
        self._progress.update(self._task, advance=1, failed=self.failed)

    def __enter__(self) -> RunProgress:
        self._progress.start()
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None) -> None:
        self._progress.stop()
