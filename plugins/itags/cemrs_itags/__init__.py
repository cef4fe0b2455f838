"""ITAGS: incremental task allocation graph search (Neville et al., IROS 2021) for cemrs.

The planner searches allocations greedily with the TETAQ heuristic, schedules them with
OR-tools CP-SAT and plans motion with OMPL. ``cemrs_itags.plugin`` registers it as
planner ``itags``; ``ItagsPlanner`` can also be used directly.
"""

from __future__ import annotations

from cemrs_itags.options import ItagsOptions
from cemrs_itags.planner import ItagsPlanner

__all__ = ["ItagsOptions", "ItagsPlanner"]
