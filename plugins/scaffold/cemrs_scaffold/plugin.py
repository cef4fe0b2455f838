"""Hook of the scaffold plugin: the command ``cemrs new-plugin``."""

from __future__ import annotations

from cemrs_core.plugin import SubcommandSpec, hookimpl

__all__ = ["cemrs_subcommands"]

# The one global option new-plugin takes (it plans and explains nothing, and writes files
# rather than printing a format), so its --help shows it alone; the command refuses the others.
LISTED = ("debug",)


@hookimpl
def cemrs_subcommands() -> list[SubcommandSpec]:
    return [SubcommandSpec(name="new-plugin", description="write a skeleton plugin of any kind: planner, explainer, "
                           "template pack, operator, comparator or filter",
                           command="cemrs_scaffold.command:new_plugin_cmd", listed_options=LISTED)]
