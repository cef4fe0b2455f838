"""Small helpers the study's commands share: the global options a run takes, and user errors."""

from __future__ import annotations

from cemrs_core.app import CommandContext
from cemrs_core.plugin import CemrsError

# The global options a study's run takes: the planner, the explainer and Z (as the default of
# the command's own repeatable ones), the seed and --debug; --format and --no-timings do not
# apply to it (it writes files). Every other one (the comparator, filter, templates, plugin
# options, ...) a run could not honour, since each run uses the plugins' defaults.
TAKEN = ("planner", "explainer", "threshold", "seed", "debug", "format", "no_timings")


def refuse_unsupported(cc: CommandContext, command: str) -> None:
    """One line for the first global option given that a run could not honour."""
    for name in cc.given:
        if name not in TAKEN:
            raise CemrsError(f"{command}: {cc.flag(name)} is not supported; every run uses the plugins' defaults")


def check_workers(scheduler: str | None, workers: int | None, in_process: bool) -> None:
    """Where the runs run: on a scheduler's workers, a local cluster's, or in this process."""
    if scheduler is not None and (in_process or workers is not None):
        raise CemrsError("--scheduler runs on that scheduler's workers; give no --in-process or --workers with it")
    if in_process and workers is not None:
        raise CemrsError("--workers is for the local Dask cluster; give no --in-process with it")
