"""OR-tools' CP-SAT module, imported without pandas.

``cp_model`` imports pandas (0.3 s, a quarter of a small plan's wall time) for its pandas
helpers alone, which cemrs never calls; they still work, importing pandas on first use.
"""

from cemrs_core.plugin import deferred_module

with deferred_module("pandas", "Index", "Series"):
    from ortools.sat.python import cp_model

__all__ = ["cp_model"]
