"""What the bench's local Dask workers are set up with (imported only when Dask runs)."""

from __future__ import annotations

import signal
import threading
from typing import Any

from distributed import WorkerPlugin


class IgnoreCtrlC(WorkerPlugin):
    """SIGINT ignored in each worker process: the terminal sends Ctrl-C to the whole process
    group, and only the bench's own process should stop (it closes the cluster)."""

    def setup(self, worker: Any) -> None:
        if threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGINT, signal.SIG_IGN)
