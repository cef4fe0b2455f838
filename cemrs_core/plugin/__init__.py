"""cemrs_core.plugin: the providers' door, everything a planner, explainer, comparator, filter,
template pack, scenario reader or operator imports.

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

Each hook returns descriptors (``PlannerSpec``, ``ExplainerSpec``, ...) whose objects keep a
protocol (``Planner``, ``Explainer``, ...). The models, the domain rules, the questions of a
foil, the planner kit (paths, schedules, deadlines, grid maps), reading and writing scenario
files, the errors a plugin raises and the defaults are here too, so a provider imports no
other module of ``cemrs_core``. What drives plugins (the plugin manager, the pipeline, the
diagnosis, the JSON documents) is the applications' door, ``cemrs_core.app``. See
``docs/plugins.md``.

The imports below are the door's one list of names: type checkers read them, and at run time
each name is imported on first use (PEP 562), so a hook module importing ``hookimpl`` and a
descriptor costs no model, solver or template engine.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from cemrs_core.base.lazy import open_door
from cemrs_core.plugin.hookspecs import hookimpl

if TYPE_CHECKING:
    from cemrs_core.base.defaults import DEFAULTS, Defaults
    from cemrs_core.base.errors import CemrsError, FoilError, OptionError, PluginError, ScenarioError
    from cemrs_core.base.lazy import deferred_module, lazy_getattr
    from cemrs_core.base.limits import MAX_COORD
    from cemrs_core.base.safeio import check_target, load_json, read_text, write_atomic
    from cemrs_core.kit.cpsat import Arcs, Membership, add_coverage, coalitions_of, cp_model, routes_of
    from cemrs_core.kit.deadline import Deadline, OutOfTime, PathsTimeout, paths_deadline, time_left
    from cemrs_core.kit.paths import PathPlan, ShortestPaths
    from cemrs_core.kit.polyline import shortcut
    from cemrs_core.kit.schedule import schedule_allocation
    from cemrs_core.model.causes import (
        Cause,
        EmptyCoalition,
        NoMotionPlan,
        PrecedenceViolation,
        SearchLimit,
        TraitDeficit,
        describe_cause,
        merge_causes,
    )
    from cemrs_core.model.check import check_solution
    from cemrs_core.model.cycles import find_cycle
    from cemrs_core.model.domain import NAME_RE, Domain, Map, Robot, RobotType, Task
    from cemrs_core.model.entries import (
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
    from cemrs_core.model.explanation import (
        BUILTIN_FACTOR_KINDS,
        Claim,
        Explanation,
        Factor,
        FactorKind,
        Revealed,
        Segment,
        describe_cause_in,
        exceeds,
        relative_change,
        reveal,
    )
    from cemrs_core.model.observe import Answer, Consult, Repair, Sight
    from cemrs_core.model.questions import (
        FoilApplication,
        Instead,
        Order,
        Question,
        Why,
        WhyNot,
        apply_foil,
        parse_question,
        short_form,
    )
    from cemrs_core.model.rules import (
        EPS,
        compositions,
        coverage_causes,
        covers,
        deficits,
        precedence_causes,
        provided,
        shortfall,
    )
    from cemrs_core.model.solution import (
        Allocation,
        Leg,
        PlanShape,
        PlanStats,
        RobotPlan,
        Solution,
        TaskPlan,
        plan_shape,
        task_order,
    )
    from cemrs_core.plugin.descriptors import (
        ComparatorSpec,
        ExplainerSpec,
        FilterSpec,
        OperatorSpec,
        PlannerMaker,
        PlannerSpec,
        ReaderResult,
        ScenarioReaderSpec,
        SubcommandSpec,
        TemplatePackSpec,
    )
    from cemrs_core.plugin.nooptions import NoOptions
    from cemrs_core.plugin.protocols import (
        Comparator,
        ExplainContext,
        Explainer,
        Filter,
        Operator,
        Planner,
        Renderer,
    )
    from cemrs_core.plugin.templates import render_segments
    from cemrs_core.scenarios.loader import load_scenario, parse_scenario, save_scenario, scenario_yaml
    from cemrs_core.space.grid import OccupancyGrid, load_grid

open_door(globals())
