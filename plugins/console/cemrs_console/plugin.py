"""Registers ``cemrs serve`` (entry point ``console = "cemrs_console.plugin"``)."""

from __future__ import annotations

from cemrs_core.plugin import SubcommandSpec, hookimpl

__all__ = ["cemrs_subcommands"]


@hookimpl
def cemrs_subcommands() -> list[SubcommandSpec]:
    return [SubcommandSpec(name="serve", description="the operator console in a browser",
                           command="cemrs_console.command:serve_cmd")]
