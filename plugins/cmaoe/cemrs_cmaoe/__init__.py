"""CMAoE, the baseline explainer (Zehtabi et al., ICAPS 2024) on cemrs' planners.

"Why does S not satisfy property P?": the closest feasible solution S' that satisfies P
(fewest changed allocation entries, then the shortest makespan), explained only by a
table of the objective. See ``docs/explainer-cmaoe.md``.
"""

from cemrs_cmaoe.explainer import CmaoeExplainer
from cemrs_cmaoe.options import CmaoeOptions
from cemrs_cmaoe.property import Property, property_of
from cemrs_cmaoe.search import SearchResult, closest_solution
from cemrs_cmaoe.table import ObjectiveTable, objective_table

__all__ = [
    "CmaoeExplainer", "CmaoeOptions", "ObjectiveTable", "Property", "SearchResult",
    "closest_solution", "objective_table", "property_of",
]
