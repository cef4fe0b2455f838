"""Errors a user can act on. The CLI turns each into one line and exit status 2."""

from __future__ import annotations


class CemrsError(Exception):
    """Base of every error cemrs reports to the user as a single line."""


class ScenarioError(CemrsError):
    """A scenario file is malformed or breaks a rule of the format."""


class FoilError(CemrsError):
    """A foil cannot be read or names something that does not exist."""


class PluginError(CemrsError):
    """A plugin failed to load, clashed with another, or raised while working."""


class UnknownPluginError(PluginError):
    """A name was asked for that no installed plugin provides."""

    def __init__(self, kind: str, name: str, installed: list[str]) -> None:
        self.kind, self.name, self.installed = kind, name, installed
        choices = ", ".join(installed) if installed else "none"
        super().__init__(f"unknown {kind} '{name}'; installed: {choices}")


class OptionError(CemrsError):
    """A plugin option (``--planner-opt key=value``) is unknown or has a bad value."""
