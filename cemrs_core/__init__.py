"""cemrs core: the models, protocols and hooks that cemrs plugins build on.

Write a plugin by marking functions with ``hookimpl`` and declaring the module as an
entry point in group ``cemrs``; see ``docs/plugins.md``.
"""

from __future__ import annotations

import pluggy

hookimpl = pluggy.HookimplMarker("cemrs")

from cemrs_core.descriptors import (  # noqa: E402 - hookimpl first: plugins import it early
    ComparatorSpec,
    ExplainerSpec,
    FilterSpec,
    NoOptions,
    PlannerSpec,
    ScenarioReaderSpec,
    TemplatePackSpec,
)
from cemrs_core.domain import Domain  # noqa: E402
from cemrs_core.errors import CemrsError, FoilError, PluginError, ScenarioError  # noqa: E402
from cemrs_core.explanation import Explanation, Factor, relative_change  # noqa: E402
from cemrs_core.foil import Instead, Order, Why, WhyNot, apply_foils, parse_foil  # noqa: E402
from cemrs_core.protocols import (  # noqa: E402
    Comparator,
    ExplainContext,
    Explainer,
    Filter,
    Planner,
    Renderer,
)
from cemrs_core.solution import (  # noqa: E402
    Allocation,
    EmptyCoalition,
    Leg,
    NoMotionPlan,
    PrecedenceViolation,
    RobotPlan,
    Solution,
    TaskPlan,
    TraitDeficit,
)

__version__ = "0.1.0"

__all__ = [
    "Allocation", "CemrsError", "Comparator", "ComparatorSpec", "Domain", "EmptyCoalition",
    "ExplainContext", "Explainer", "ExplainerSpec", "Explanation", "Factor", "Filter",
    "FilterSpec", "FoilError", "Instead", "Leg", "NoMotionPlan", "NoOptions", "Order",
    "Planner", "PlannerSpec", "PluginError", "PrecedenceViolation", "Renderer", "RobotPlan",
    "ScenarioError", "ScenarioReaderSpec", "Solution", "TaskPlan", "TemplatePackSpec",
    "TraitDeficit", "Why", "WhyNot", "apply_foils", "hookimpl", "parse_foil",
    "relative_change",
]
