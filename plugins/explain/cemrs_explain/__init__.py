"""CE-MRS: contrastive explanations of a multi-robot solution against a user's foil.

The explainer (``cemrs``) is built from three separately registered parts so any one can
be swapped: a comparator (``cemrs``, lists the factors F), a critical-factor filter
(``threshold``, marks F_C with Z) and a renderer (a template pack, ``en`` by default).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from cemrs_core.plugin import lazy_getattr

if TYPE_CHECKING:
    from cemrs_explain.comparator import CemrsComparator
    from cemrs_explain.explainer import CemrsExplainer
    from cemrs_explain.threshold import ThresholdFilter

# Resolved on first use: every cemrs command loads the hook module, and with it this package.
_WHERE = {
    "CemrsComparator": "cemrs_explain.comparator",
    "CemrsExplainer": "cemrs_explain.explainer",
    "ThresholdFilter": "cemrs_explain.threshold",
}

__getattr__ = lazy_getattr(globals(), _WHERE)


__all__ = ["CemrsComparator", "CemrsExplainer", "ThresholdFilter"]
