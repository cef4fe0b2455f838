"""cemrs_core.plugin: everything a cemrs plugin imports, from one front door.

A plugin is a module with functions marked ``@hookimpl``, declared as an entry point in
group ``cemrs`` of its distribution::

    # pyproject.toml
    [project.entry-points.cemrs]
    greedy = "cemrs_greedy.plugin"

    # cemrs_greedy/plugin.py
    from cemrs_core.plugin import PlannerSpec, hookimpl

    @hookimpl
    def cemrs_planners():
        return [PlannerSpec(name="greedy", description="one robot per task",
                            factory=lambda options, seed: GreedyPlanner())]

Each hook returns descriptors (``PlannerSpec``, ``ExplainerSpec``, ...) whose objects keep
a protocol (``Planner``, ``Explainer``, ...). The models (``Domain``, ``Allocation``,
``Solution``, causes, ``Factor``, ``Explanation``), the domain rules, the path and
timing helpers for planner authors, the errors a plugin raises and the plugin manager
``Plugins`` (for a plugin that drives other plugins, as the study runner does) are all
here, so a plugin never imports another module of ``cemrs_core`` (an import-linter contract
checks that for the built-in plugins). See the plugin guide, ``docs/plugins.md``.

The names resolve on first use (PEP 562), so that a plugin's hook module importing
``hookimpl`` and a descriptor costs no model, solver or template engine: listing
commands stays fast however many plugins are installed.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from cemrs_core.lazy import deferred_module, lazy_getattr
from cemrs_core.plugin.hookspecs import hookimpl

if TYPE_CHECKING:
    from cemrs_core.causes import (
        Cause,
        EmptyCoalition,
        NoMotionPlan,
        PrecedenceViolation,
        SearchLimit,
        TraitDeficit,
        describe_cause,
        merge_causes,
    )
    from cemrs_core.cli.output import explain_json, plan_json
    from cemrs_core.cli.settings import global_options
    from cemrs_core.contract import check_solution
    from cemrs_core.deadline import Deadline, OutOfTime, PathsTimeout, paths_deadline, time_left
    from cemrs_core.diagnose import diagnose
    from cemrs_core.diagnosis import Candidate, Diagnosis, diagnosis_json
    from cemrs_core.domain import NAME_RE, Domain, Map, Robot, RobotType, Task
    from cemrs_core.entries import (
        Entry,
        all_entries,
        binary_traits,
        differences,
        parse_entry,
        task_entries,
        type_entries,
        value_of,
        with_value,
    )
    from cemrs_core.errors import CemrsError, FoilError, OptionError, PluginError, ScenarioError
    from cemrs_core.explanation import (
        BUILTIN_FACTOR_KINDS,
        Claim,
        Explanation,
        Factor,
        FactorKind,
        Revealed,
        Segment,
        describe_cause_in,
        relative_change,
        reveal,
        revealed_by_causes,
    )
    from cemrs_core.foil import (
        FoilApplication,
        FoilQuestion,
        Instead,
        Order,
        Why,
        WhyNot,
        apply_foils,
        parse_foil,
        short_form,
    )
    from cemrs_core.gridmap import OccupancyGrid, load_grid
    from cemrs_core.harness import RunResult, changes_plan, run_operator
    from cemrs_core.limits import MAX_COORD
    from cemrs_core.loader import (
        builtin_names,
        load_scenario,
        load_with_truth,
        parse_scenario,
        save_scenario,
        scenario_yaml,
    )
    from cemrs_core.metrics import COLUMNS, RepairMade, RunRow, Score, score
    from cemrs_core.observe import Answer, Consult, Repair, Sight
    from cemrs_core.paths import PathPlan, ShortestPaths
    from cemrs_core.plugin.boundary import CheckedPlanner, guard
    from cemrs_core.plugin.descriptors import (
        ComparatorSpec,
        ExplainerSpec,
        FilterSpec,
        OperatorSpec,
        PlannerSpec,
        ReaderResult,
        ScenarioReaderSpec,
        SubcommandSpec,
        TemplatePackSpec,
    )
    from cemrs_core.plugin.manager import Plugins, parse_ref
    from cemrs_core.plugin.nooptions import NoOptions
    from cemrs_core.plugin.protocols import (
        Comparator,
        ExplainContext,
        Explainer,
        Filter,
        Operator,
        Planner,
        Question,
        Renderer,
    )
    from cemrs_core.render import render_segments
    from cemrs_core.rules import (
        EPS,
        coverage_causes,
        covers,
        deficits,
        find_cycle,
        precedence_causes,
        provided,
        shortfall,
    )
    from cemrs_core.safeio import OutputError, check_target, load_json, read_text, write_atomic
    from cemrs_core.solution import Allocation, Leg, PlanShape, RobotPlan, Solution, TaskPlan, plan_shape, task_order
    from cemrs_core.sources import is_format_1, open_scenario
    from cemrs_core.timing import schedule_allocation
    from cemrs_core.truth import Truth, parse_truth

# name -> the module that defines it
_WHERE: dict[str, str] = {
    "Cause": "cemrs_core.causes",
    "EmptyCoalition": "cemrs_core.causes",
    "NoMotionPlan": "cemrs_core.causes",
    "PrecedenceViolation": "cemrs_core.causes",
    "SearchLimit": "cemrs_core.causes",
    "TraitDeficit": "cemrs_core.causes",
    "describe_cause": "cemrs_core.causes",
    "merge_causes": "cemrs_core.causes",
    "explain_json": "cemrs_core.cli.output",
    "plan_json": "cemrs_core.cli.output",
    "global_options": "cemrs_core.cli.settings",
    "check_solution": "cemrs_core.contract",
    "PathsTimeout": "cemrs_core.deadline",
    "paths_deadline": "cemrs_core.deadline",
    "Deadline": "cemrs_core.deadline",
    "OutOfTime": "cemrs_core.deadline",
    "time_left": "cemrs_core.deadline",
    "diagnose": "cemrs_core.diagnose",
    "Candidate": "cemrs_core.diagnosis",
    "Diagnosis": "cemrs_core.diagnosis",
    "diagnosis_json": "cemrs_core.diagnosis",
    "Domain": "cemrs_core.domain",
    "Map": "cemrs_core.domain",
    "NAME_RE": "cemrs_core.domain",
    "Robot": "cemrs_core.domain",
    "RobotType": "cemrs_core.domain",
    "Task": "cemrs_core.domain",
    "Entry": "cemrs_core.entries",
    "all_entries": "cemrs_core.entries",
    "binary_traits": "cemrs_core.entries",
    "differences": "cemrs_core.entries",
    "parse_entry": "cemrs_core.entries",
    "task_entries": "cemrs_core.entries",
    "type_entries": "cemrs_core.entries",
    "value_of": "cemrs_core.entries",
    "with_value": "cemrs_core.entries",
    "CemrsError": "cemrs_core.errors",
    "FoilError": "cemrs_core.errors",
    "OptionError": "cemrs_core.errors",
    "PluginError": "cemrs_core.errors",
    "ScenarioError": "cemrs_core.errors",
    "BUILTIN_FACTOR_KINDS": "cemrs_core.explanation",
    "Claim": "cemrs_core.explanation",
    "Explanation": "cemrs_core.explanation",
    "Factor": "cemrs_core.explanation",
    "FactorKind": "cemrs_core.explanation",
    "Revealed": "cemrs_core.explanation",
    "describe_cause_in": "cemrs_core.explanation",
    "relative_change": "cemrs_core.explanation",
    "reveal": "cemrs_core.explanation",
    "Segment": "cemrs_core.explanation",
    "render_segments": "cemrs_core.render",
    "revealed_by_causes": "cemrs_core.explanation",
    "FoilApplication": "cemrs_core.foil",
    "FoilQuestion": "cemrs_core.foil",
    "Instead": "cemrs_core.foil",
    "Order": "cemrs_core.foil",
    "Why": "cemrs_core.foil",
    "WhyNot": "cemrs_core.foil",
    "apply_foils": "cemrs_core.foil",
    "parse_foil": "cemrs_core.foil",
    "short_form": "cemrs_core.foil",
    "OccupancyGrid": "cemrs_core.gridmap",
    "load_grid": "cemrs_core.gridmap",
    "RunResult": "cemrs_core.harness",
    "changes_plan": "cemrs_core.harness",
    "run_operator": "cemrs_core.harness",
    "MAX_COORD": "cemrs_core.limits",
    "builtin_names": "cemrs_core.loader",
    "load_scenario": "cemrs_core.loader",
    "load_with_truth": "cemrs_core.loader",
    "parse_scenario": "cemrs_core.loader",
    "save_scenario": "cemrs_core.loader",
    "scenario_yaml": "cemrs_core.loader",
    "COLUMNS": "cemrs_core.metrics",
    "RepairMade": "cemrs_core.metrics",
    "RunRow": "cemrs_core.metrics",
    "Score": "cemrs_core.metrics",
    "score": "cemrs_core.metrics",
    "Answer": "cemrs_core.observe",
    "Consult": "cemrs_core.observe",
    "Repair": "cemrs_core.observe",
    "Sight": "cemrs_core.observe",
    "PathPlan": "cemrs_core.paths",
    "ShortestPaths": "cemrs_core.paths",
    "CheckedPlanner": "cemrs_core.plugin.boundary",
    "guard": "cemrs_core.plugin.boundary",
    "ComparatorSpec": "cemrs_core.plugin.descriptors",
    "ExplainerSpec": "cemrs_core.plugin.descriptors",
    "FilterSpec": "cemrs_core.plugin.descriptors",
    "NoOptions": "cemrs_core.plugin.nooptions",
    "OperatorSpec": "cemrs_core.plugin.descriptors",
    "PlannerSpec": "cemrs_core.plugin.descriptors",
    "ReaderResult": "cemrs_core.plugin.descriptors",
    "ScenarioReaderSpec": "cemrs_core.plugin.descriptors",
    "SubcommandSpec": "cemrs_core.plugin.descriptors",
    "TemplatePackSpec": "cemrs_core.plugin.descriptors",
    "Plugins": "cemrs_core.plugin.manager",
    "parse_ref": "cemrs_core.plugin.manager",
    "Comparator": "cemrs_core.plugin.protocols",
    "ExplainContext": "cemrs_core.plugin.protocols",
    "Explainer": "cemrs_core.plugin.protocols",
    "Filter": "cemrs_core.plugin.protocols",
    "Operator": "cemrs_core.plugin.protocols",
    "Planner": "cemrs_core.plugin.protocols",
    "Question": "cemrs_core.plugin.protocols",
    "Renderer": "cemrs_core.plugin.protocols",
    "EPS": "cemrs_core.rules",
    "coverage_causes": "cemrs_core.rules",
    "covers": "cemrs_core.rules",
    "deficits": "cemrs_core.rules",
    "find_cycle": "cemrs_core.rules",
    "precedence_causes": "cemrs_core.rules",
    "provided": "cemrs_core.rules",
    "shortfall": "cemrs_core.rules",
    "OutputError": "cemrs_core.safeio",
    "check_target": "cemrs_core.safeio",
    "load_json": "cemrs_core.safeio",
    "read_text": "cemrs_core.safeio",
    "write_atomic": "cemrs_core.safeio",
    "Allocation": "cemrs_core.solution",
    "Leg": "cemrs_core.solution",
    "PlanShape": "cemrs_core.solution",
    "RobotPlan": "cemrs_core.solution",
    "Solution": "cemrs_core.solution",
    "TaskPlan": "cemrs_core.solution",
    "plan_shape": "cemrs_core.solution",
    "task_order": "cemrs_core.solution",
    "is_format_1": "cemrs_core.sources",
    "open_scenario": "cemrs_core.sources",
    "schedule_allocation": "cemrs_core.timing",
    "Truth": "cemrs_core.truth",
    "parse_truth": "cemrs_core.truth",
}


__getattr__ = lazy_getattr(globals(), _WHERE)


def __dir__() -> list[str]:
    return sorted(__all__)


__all__ = [
    "Allocation", "Answer", "BUILTIN_FACTOR_KINDS", "COLUMNS", "Cause", "CemrsError", "Claim",
    "CheckedPlanner", "Comparator", "ComparatorSpec", "Domain", "EPS", "EmptyCoalition", "Entry",
    "ExplainContext", "Explainer", "ExplainerSpec", "Explanation", "Factor", "FactorKind", "Filter",
    "FilterSpec", "FoilApplication", "FoilError", "FoilQuestion", "Instead", "Leg", "Map",
    "NAME_RE", "NoMotionPlan", "NoOptions", "OccupancyGrid", "Operator", "OperatorSpec",
    "OptionError", "Order", "PathPlan", "Planner", "PlannerSpec", "PluginError", "Plugins",
    "PrecedenceViolation", "Question", "ReaderResult", "Renderer", "Repair", "RepairMade",
    "Revealed", "Robot", "RobotPlan", "RobotType", "RunResult", "RunRow", "ScenarioError",
    "ScenarioReaderSpec", "Score", "ShortestPaths", "Sight", "Solution", "SubcommandSpec", "Task",
    "TaskPlan", "TemplatePackSpec", "TraitDeficit", "Truth", "Why", "WhyNot", "all_entries",
    "apply_foils", "binary_traits", "builtin_names", "check_solution", "coverage_causes", "covers",
    "deficits", "describe_cause", "describe_cause_in", "differences", "explain_json", "find_cycle",
    "global_options", "guard",
    "deferred_module", "hookimpl", "lazy_getattr", "load_grid", "load_scenario", "load_with_truth", "merge_causes",
    "parse_entry",
    "parse_foil", "short_form", "parse_scenario", "parse_truth", "plan_json", "precedence_causes", "provided",
    "relative_change", "reveal", "revealed_by_causes", "run_operator", "save_scenario",
    "scenario_yaml", "schedule_allocation", "score", "shortfall", "task_entries", "task_order",
    "type_entries", "value_of", "with_value",
    "Candidate", "Diagnosis", "diagnose", "diagnosis_json",
    "Consult", "PlanShape", "changes_plan", "is_format_1", "open_scenario", "parse_ref", "plan_shape",
    "PathsTimeout", "paths_deadline", "time_left", "Deadline", "OutOfTime",
    "Segment", "render_segments",
    "MAX_COORD", "OutputError", "SearchLimit", "check_target", "load_json", "read_text", "write_atomic",
]
