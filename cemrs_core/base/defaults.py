"""The defaults a user meets wherever cemrs runs: the CLI's options, the console and the study
read them from here, and the plugin manager fills an unnamed plugin with them."""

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


DEFAULTS = Defaults()
