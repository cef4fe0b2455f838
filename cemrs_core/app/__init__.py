"""cemrs_core.app: the applications' door, for what drives plugins: the CLI, the study, the
console, a notebook.

Here are the plugin manager (``Plugins``) and the pipeline it binds (planner, explainer and
their options), the diagnosis of a foil, the trial of a simulated operator and its scores,
opening a scenario through the reader plugins, the generated problem families (``cemrs
generate``), the JSON documents of ``cemrs plan`` and ``cemrs explain``, and the context every
command is handed. The models an application reads
(``Domain``, ``Solution``, ``Explanation``, ...) come from the providers' door,
``cemrs_core.plugin``; a provider never imports this one. See ``docs/plugins.md``.

The imports below are the door's one list of names, each imported on first use (PEP 562).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from cemrs_core.base.lazy import open_door

if TYPE_CHECKING:
    from cemrs_core.app.context import CommandContext, pass_command_context
    from cemrs_core.app.diagnosis.results import Candidate, Diagnosis, diagnosis_json
    from cemrs_core.app.diagnosis.search import diagnose
    from cemrs_core.app.manager import Plugins, parse_ref
    from cemrs_core.app.options import Settings
    from cemrs_core.app.output import explain_json, plan_json
    from cemrs_core.app.pipeline import Pipeline
    from cemrs_core.app.scoring import COLUMNS, LATER_COLUMNS, RepairMade, RunRow, Score, score
    from cemrs_core.app.sources import is_format_1, open_scenario
    from cemrs_core.app.trial import RunResult, changes_plan, run_operator
    from cemrs_core.base.safeio import output_folder
    from cemrs_core.model.truth import Truth, parse_truth
    from cemrs_core.plugin.boundary import CheckedPlanner, guard
    from cemrs_core.scenarios.catalog import builtin_names
    from cemrs_core.scenarios.families import (
        FAMILIES,
        ProblemFamily,
        chain_problem,
        dag_problem,
        district_problem,
        grid_problem,
        problem_family,
        rare_trait_problem,
        sar_problem,
        speed_mix_problem,
    )
    from cemrs_core.scenarios.loader import load_with_truth

open_door(globals())
