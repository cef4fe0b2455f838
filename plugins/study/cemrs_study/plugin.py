"""Registers the study's commands (entry point ``study = "cemrs_study.plugin"``):
``cemrs corrupt`` (error injection), ``cemrs study`` (simulated operators on many runs) and
``cemrs ablate-z`` (the study at each threshold Z of a sweep), each imported when it runs."""

from __future__ import annotations

from cemrs_core.plugin import SubcommandSpec, hookimpl

__all__ = ["cemrs_subcommands"]

# The global options study --help shows: it refuses the others, or they do not apply to it
# (cemrs_study.cliutil.TAKEN); kept here, so that listing the commands imports no command.
LISTED = ("planner", "debug")


@hookimpl
def cemrs_subcommands() -> list[SubcommandSpec]:
    return [
        SubcommandSpec(name="corrupt", description="inject robot, task and speed errors into a scenario",
                       command="cemrs_study.corrupt:corrupt_cmd"),
        SubcommandSpec(name="study", description="simulated operators check scenarios with each explainer",
                       command="cemrs_study.commands:study_cmd", listed_options=LISTED),
        SubcommandSpec(name="ablate-z", description="the study at each threshold Z of a sweep, and its knee",
                       command="cemrs_study.ablate:ablate_z_cmd"),
    ]
