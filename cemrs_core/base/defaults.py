"""The defaults a user meets wherever cemrs runs: the CLI's options (and their help texts), the
console, the study and the plugin manager read them from here; providers read them through
``cemrs_core.plugin.DEFAULTS``."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Defaults:
    planner: str = "itags"
    explainer: str = "cemrs"
    comparator: str = "cemrs"
    filter: str = "threshold"
    templates: str = "en"
    threshold: float = 0.1  # Z, the paper's choice by its ablation
    seed: int = 0
    answer_time_limit: float = 60.0  # s, an explainer's whole answer (option time_limit)
    max_time_limit: float = 86_400.0  # s, a day: the most any plugin's time_limit option takes


DEFAULTS = Defaults()
