"""Hooks of the CE-MRS plugin: explainer ``cemrs``, comparator ``cemrs``, filter ``threshold``.

Nothing heavy is imported here (every ``cemrs`` command loads this module): the parts load
when they are made, the options model when options are validated or listed.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from cemrs_core.plugin import ComparatorSpec, ExplainerSpec, FilterSpec, hookimpl

if TYPE_CHECKING:
    from cemrs_explain.comparator import CemrsComparator
    from cemrs_explain.explainer import CemrsExplainer
    from cemrs_explain.options import CemrsOptions
    from cemrs_explain.threshold import ThresholdFilter

# The explainer renders only this entry template; how a pack splits it into parts (the
# English pack includes cemrs_capabilities, cemrs_schedule, ...) is the pack's own affair.
TEMPLATE = "cemrs_explanation"
TEMPLATES = (TEMPLATE,)


def _explainer(options: CemrsOptions) -> CemrsExplainer:
    """``options``: validated by the plugin manager against ``CemrsOptions``."""
    from cemrs_explain.explainer import CemrsExplainer

    return CemrsExplainer(options.style, options.nearest, options.time_limit)


def _comparator() -> CemrsComparator:
    from cemrs_explain.comparator import CemrsComparator

    return CemrsComparator()


def _filter() -> ThresholdFilter:
    from cemrs_explain.threshold import ThresholdFilter

    return ThresholdFilter()


@hookimpl
def cemrs_explainers() -> list[ExplainerSpec]:
    return [ExplainerSpec(
        name="cemrs",
        description="CE-MRS contrastive explanation (foil solution, feasibility, critical factors)",
        factory=_explainer,
        options="cemrs_explain.options:CemrsOptions",
        templates=TEMPLATES,
    )]


@hookimpl
def cemrs_comparators() -> list[ComparatorSpec]:
    return [ComparatorSpec(
        name="cemrs",
        description="F_A (changed coalitions) and F_sigma (makespan, task times, robot makespans)",
        factory=_comparator,
    )]


@hookimpl
def cemrs_filters() -> list[FilterSpec]:
    return [FilterSpec(
        name="threshold",
        description="critical factors: every allocation change and every |change| > Z",
        factory=_filter,
    )]
