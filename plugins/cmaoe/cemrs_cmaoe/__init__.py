"""CMAoE, the baseline explainer (Zehtabi et al., ICAPS 2024) on cemrs' planners.

"Why does S not satisfy property P?": the closest feasible solution S' that satisfies P
(fewest changed allocation entries, then the shortest makespan), explained only by a
table of the objective. See ``docs/explainer-cmaoe.md``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from cemrs_core.plugin import lazy_getattr

if TYPE_CHECKING:
    from cemrs_cmaoe.explainer import CmaoeExplainer
    from cemrs_cmaoe.options import CmaoeOptions
    from cemrs_cmaoe.property import Property, property_of
    from cemrs_cmaoe.search import SearchResult, closest_solution
    from cemrs_cmaoe.table import ObjectiveTable, objective_table

# Resolved on first use: every cemrs command loads the hook module, and with it this package.
_WHERE = {
    "CmaoeExplainer": "cemrs_cmaoe.explainer",
    "CmaoeOptions": "cemrs_cmaoe.options",
    "ObjectiveTable": "cemrs_cmaoe.table",
    "Property": "cemrs_cmaoe.property",
    "SearchResult": "cemrs_cmaoe.search",
    "closest_solution": "cemrs_cmaoe.search",
    "objective_table": "cemrs_cmaoe.table",
    "property_of": "cemrs_cmaoe.property",
}

__getattr__ = lazy_getattr(globals(), _WHERE)


__all__ = [
    "CmaoeExplainer", "CmaoeOptions", "ObjectiveTable", "Property", "SearchResult",
    "closest_solution", "objective_table", "property_of",
]
