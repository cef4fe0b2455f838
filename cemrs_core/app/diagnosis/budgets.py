"""The diagnosis search's default work budgets, light to import: the CLI shows them in --help."""

from __future__ import annotations

DEFAULT_BUDGET = 600  # planner calls; a 4x7 foil diagnosis needs about 200
# distinct successes whose plan(D') is asked for: a plan costs many completes, and the ranking
# puts those the planner would choose first, so a few more than the three a text shows
CHECKS = 6
