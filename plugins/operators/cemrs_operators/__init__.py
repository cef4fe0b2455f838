"""Simulated operators for cemrs' study: people who check a problem description D.

An operator knows the true domain D* and sees only a ``Sight`` (the names and structure
of D, and the system solution S) and each ``Answer`` of the explainer; it never reads
D's values. ``expectant`` asks until S is the plan D* gives and repairs every wrong
value it is shown; ``human`` does the same with a person's misses and slips. See
``docs/operators.md``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from cemrs_core.plugin import lazy_getattr

if TYPE_CHECKING:
    from cemrs_operators.expectant import Expectant, same_value
    from cemrs_operators.human import Human
    from cemrs_operators.options import ExpectantOptions, HumanOptions

# Resolved on first use: every cemrs command loads the hook module, and with it this package.
_WHERE = {
    "Expectant": "cemrs_operators.expectant",
    "ExpectantOptions": "cemrs_operators.options",
    "Human": "cemrs_operators.human",
    "HumanOptions": "cemrs_operators.options",
    "same_value": "cemrs_operators.expectant",
}

__getattr__ = lazy_getattr(globals(), _WHERE)


__all__ = ["Expectant", "ExpectantOptions", "Human", "HumanOptions", "same_value"]
