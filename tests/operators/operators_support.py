"""Helpers of the operator tests: sar-1 with errors injected by hand, and the installed plugins.

(Not a conftest.py: tests elsewhere import ``conftest`` by name, so this folder must not
shadow it.)"""

from __future__ import annotations

from functools import cache
from typing import Any

from cemrs_core.app import Truth
from cemrs_core.app.manager import Plugins
from cemrs_core.app.pipeline import Pipeline
from cemrs_core.plugin import Domain, Entry, load_scenario, value_of, with_value

# The dump truck "has no forklift": S then sends a fire truck along to D3 (large debris).
NO_FORKLIFT = Entry("trait", "dumptruck", "forklift")
# The dump truck "carries 6000": nothing else carries 4200 for D3, so S stays as it was.
MORE_CAPACITY = Entry("trait", "dumptruck", "capacity")
# Three errors of the three kinds, each of which changes S.
THREE = ((NO_FORKLIFT, 0.0), (Entry("speed", "ambulance"), 4.0), (Entry("requirement", "H1", "stretcher"), 0.0))


@cache
def plugins() -> Plugins:
    return Plugins.load(strict=True)


@cache
def pipeline(explainer: str) -> Pipeline:
    return plugins().pipeline("itags", explainer)


def sar1() -> Domain:
    return load_scenario("sar-1")


def corrupt(*changes: tuple[Entry, float]) -> tuple[Domain, Truth]:
    """sar-1 with each entry set to a wrong value, and the Truth that undoes it."""
    true = sar1()
    out = true
    for entry, wrong in changes:
        out = with_value(out, entry, wrong)
    return out, Truth(tuple((entry, value_of(true, entry)) for entry, _ in changes))


def foils_per_plan(log: list[dict[str, Any]]) -> list[list[list[dict[str, Any]]]]:
    """The foils of a run grouped by the S they were asked about (S changes after a repair)."""
    groups: list[list[list[dict[str, Any]]]] = [[]]
    for step in log:
        if step["step"] == "foil":
            groups[-1].append(step["questions"])
        elif step["step"] == "repair" and "after" in step and groups[-1]:
            groups.append([])
    return groups
