"""Hooks of the CMAoE plugin: explainer ``cmaoe`` (light: the explainer loads when made)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from cemrs_core.plugin import ExplainerSpec, hookimpl

if TYPE_CHECKING:
    from cemrs_cmaoe.explainer import CmaoeExplainer
    from cemrs_cmaoe.options import CmaoeOptions

TEMPLATE = "cmaoe_explanation"  # the entry template; how a pack splits it into parts is its own affair
TEMPLATES = (TEMPLATE,)


def _explainer(options: CmaoeOptions) -> CmaoeExplainer:
    """``options``: validated by the plugin manager against ``CmaoeOptions`` (all of them
    reach the explainer: its search bounds, style and time limit)."""
    from cemrs_cmaoe.explainer import CmaoeExplainer

    return CmaoeExplainer(options)


@hookimpl
def cemrs_explainers() -> list[ExplainerSpec]:
    return [ExplainerSpec(
        name="cmaoe",
        description=("CMAoE baseline (Zehtabi et al., ICAPS 2024): the closest feasible solution "
                     "satisfying the foil, explained by an objective table"),
        factory=_explainer,
        options="cemrs_cmaoe.options:CmaoeOptions",
        templates=TEMPLATES,
    )]
