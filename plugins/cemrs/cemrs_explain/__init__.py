"""CE-MRS: contrastive explanations of a multi-robot solution against a user's foil.

The explainer (``cemrs``) is built from three separately registered parts so any one can
be swapped: a comparator (``cemrs``, lists the factors F), a critical-factor filter
(``threshold``, marks F_C with Z) and a renderer (a template pack, ``en`` by default).
"""

from cemrs_explain.comparator import CemrsComparator
from cemrs_explain.explainer import CemrsExplainer
from cemrs_explain.threshold import ThresholdFilter

__all__ = ["CemrsComparator", "CemrsExplainer", "ThresholdFilter"]
