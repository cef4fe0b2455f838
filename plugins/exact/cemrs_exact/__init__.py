"""The exact planner for cemrs: one CP-SAT model of allocation, order and timing.

``cemrs_exact.plugin`` registers it as planner ``exact``; ``cemrs_exact.planner.ExactPlanner``
can also be used directly (given ``planners`` to make its hint planner). It starts from the
plan of planner ``itags`` (made by the plugin manager that makes exact, never imported),
improves it for as long as it is allowed, and says how far from the optimum the answer can
at most be. OR-tools loads only when a plan is made.
"""
