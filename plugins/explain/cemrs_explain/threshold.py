"""Critical-factor filtering: F_C = F_A plus every F_sigma entry with |change| > Z."""

from __future__ import annotations

import math
from collections.abc import Sequence

from cemrs_core.plugin import Factor, exceeds


class ThresholdFilter:
    """Marks every allocation factor critical, and every schedule factor whose relative
    change exceeds the threshold Z strictly (an infinite change always does). Factors of
    other kinds follow the same rule: with a relative change, beyond Z; without one, always."""

    def select(self, factors: Sequence[Factor], threshold: float) -> list[Factor]:
        if not threshold >= 0 or math.isinf(threshold):
            raise ValueError(f"threshold Z must be a finite number >= 0, got {threshold}")
        return [f.model_copy(update={"critical": exceeds(f.change, threshold)}) for f in factors]
