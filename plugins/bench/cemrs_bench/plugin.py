"""Registers the bench's commands (entry point ``bench = "cemrs_bench.plugin"``): ``cemrs
generate`` (problems of a family) and ``cemrs bench`` (planners side by side on problems),
each imported when it runs."""

from __future__ import annotations

from cemrs_core.plugin import SubcommandSpec, hookimpl

__all__ = ["cemrs_subcommands"]

# The global options bench --help shows: it takes these and refuses the others
# (cemrs_bench.commands.TAKEN); kept here, so that listing the commands imports no command.
LISTED = ("seed", "no_timings", "debug")


@hookimpl
def cemrs_subcommands() -> list[SubcommandSpec]:
    return [
        SubcommandSpec(name="generate", description="write problems of a family: robots, tasks, seeds",
                       command="cemrs_bench.generate:generate_cmd", listed_options=("debug",)),
        SubcommandSpec(name="bench", description="planners side by side on problems: gaps, seconds, profiles",
                       command="cemrs_bench.commands:bench_cmd", listed_options=LISTED),
    ]
