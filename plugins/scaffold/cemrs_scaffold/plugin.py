"""Hook of the scaffold plugin: the command ``cemrs new-plugin``."""

from __future__ import annotations

from cemrs_core.plugin import SubcommandSpec, hookimpl

__all__ = ["cemrs_subcommands"]


@hookimpl
def cemrs_subcommands() -> list[SubcommandSpec]:
    return [SubcommandSpec(name="new-plugin", description="write a skeleton planner, explainer or template pack",
                           command="cemrs_scaffold.command:new_plugin_cmd")]
