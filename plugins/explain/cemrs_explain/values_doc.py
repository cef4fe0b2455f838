"""What each field of the template values means, for the template-pack guide.

The guide's tables are generated from the views themselves (values.py, teams.py,
timeline.py) when the site is built: every field of every view reachable from
``TemplateValues`` is a row, and a field missing here fails the build, as does an entry
here that names no field. So the guide cannot leave a value out or keep one that is gone.
Units: times in seconds, distances in metres, speeds in m/s, changes as plain fractions.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from typing import Any

# A view without a docstring of its own is introduced by its entry here.
CAPTIONS: dict[str, str] = {
    "TemplateValues": "What every `cemrs_*` template receives, as its top-level names.",
    "Comparison": "What the answer and the nearest feasible plan share: the factors against S and their views.",
    "TypeGroup": "The robots of one type among those a factor involves.",
    "TaskView": "A task of D as the views show it.",
    "Requirement": "One requirement of a task that is not zero.",
    "TaskRobots": "The robots a plan adds to, or removes from, one task.",
    "TraitDeficitView": "A task its coalition cannot cover: every short trait of that task, grouped.",
    "EmptyCoalitionView": "A task with no robot.",
    "PrecedenceView": "An order the plan cannot keep.",
    "NoMotionView": "A robot with no path (read `c.from`, or `c.from_`: `from` is a Python keyword).",
    "TraitSum": "What a team's robots provide of one trait together, against what the task requires.",
    "RobotView": "One robot's makespan in S and the other plan, with its tasks and its time in parts.",
    "Lead": "What the first line or two of an answer say: the verdict, and the value of D behind the largest "
            "difference.",
    "TaskTimeView": "A task's time in S and the other plan, and the member that sets the coalition's pace.",
    "Parts": "A robot's time in S and the other plan, split into travel, work and waiting.",
    "ShortTrait": "A trait a coalition lacks, for the operator's wording.",
    "TravelPart": "A robot's travel time, with the distances behind it.",
    "PaceSlowest": "The slowest member of a team, with its speed's entry.",
}

FIELDS: dict[str, str] = {
    # --- TemplateValues
    "TemplateValues.case": "`feasible`, `infeasible` or `nothing_new` (the foil changes neither A nor the order: "
                           "S' is S)",
    "TemplateValues.questions": "the foil's questions in English text (for packs that do not translate)",
    "TemplateValues.foil": "the questions, each with `kind` (`why_not`, `why`, `instead`, `order`) and `robot`, "
                           "`task` / `task`, `replaced`, `by` / `first`, `second` (`first` asked to come before "
                           "`second`)",
    "TemplateValues.notes": "one English sentence per question that asked for what S already does",
    "TemplateValues.unchanged": "those questions themselves (same fields as `foil`)",
    "TemplateValues.orders": "the (first, second) orders the foil adds",
    "TemplateValues.threshold": "Z",
    "TemplateValues.traits": "trait names: the order of every vector",
    "TemplateValues.domain": "the domain D",
    "TemplateValues.system": "S, the system's solution",
    "TemplateValues.foil_solution": "S' (None when the foil is infeasible)",
    "TemplateValues.infeasibility": "every cause of an infeasible S', grouped by kind; a cause the explainer has "
                                    "no view for (`search_limit`: the planner stopped at its own limit, `what` and "
                                    "`limit`; a third party's kind) is its JSON fields, a mapping with `kind`",
    "TemplateValues.causes": "the same causes ungrouped, as in the JSON output (`search_limit` among them)",
    "TemplateValues.tasks": "every task time change (also found under the robots)",
    "TemplateValues.binary": "the traits that are 0 or 1 everywhere in D, worded as nouns (\"an arm\")",
    "TemplateValues.style": "`detailed` (the default, the operator's wording) or `paper` (Table III's); a pack "
                            "may word both alike",
    "TemplateValues.others": "critical factors of kinds a third-party comparator added",
    "TemplateValues.nearest": "None, or for an infeasible A' the nearest feasible plan and its comparison with S",
    # --- Comparison (TemplateValues and NearestValues)
    "Comparison.factors": "every factor the comparator found",
    "Comparison.critical": "the critical ones (F_C)",
    "Comparison.capabilities": "one per F_A task: its needs and the teams of S and of the other plan",
    "Comparison.makespan": "the makespan factor (None unless both plans are feasible)",
    "Comparison.robots": "one per robot, in domain order",
    "Comparison.lead": "the verdict and the largest difference (None without a makespan factor)",
    "Comparison.task_lines": "each task once, in the other plan's order, whose critical time or start (later by "
                             "more than Z) prints differently",
    "Comparison.better": "the other plan is shorter than S: the planner's solution is not optimal for this domain",
    "Comparison.equivalent": "feasible and no critical factor: S and the other plan are equivalent within Z",
    # --- NearestValues
    "NearestValues.questions_count": "how many questions the foil asks",
    "NearestValues.kept_all": "it keeps every question",
    "NearestValues.dropped_all": "it keeps none of them",
    "NearestValues.found": "a nearest feasible plan was found",
    "NearestValues.reason": "why there is none (None when found)",
    "NearestValues.exact": "false when the search budget or the time limit stopped the search",
    "NearestValues.stopped": "None, or `stopped at its time limit (time_limit=N s)`",
    "NearestValues.same_as_system": "it is S itself",
    "NearestValues.solution": "the nearest plan (None when not found)",
    "NearestValues.added": "the robots it adds to each task of A'",
    "NearestValues.removed": "the robots it takes off each task of A'",
    "NearestValues.distance": "how many entries of A' it changes",
    "NearestValues.dropped": "the questions it cannot keep, and why",
    "NearestValues.orders": "the asked orders it keeps",
    # --- DroppedView
    "DroppedView.question": "the question (same fields as `foil`)",
    "DroppedView.kind": "its kind: `why_not`, `why`, `instead` or `order`",
    "DroppedView.text": "the question in English text",
    "DroppedView.reason": "`precedence`, `coverage` or `motion`",
    "DroppedView.task": "the task it names (None for an order)",
    "DroppedView.robot": "the robot it names (None for an order)",
    "DroppedView.before": "an order's first task (None otherwise)",
    "DroppedView.after": "an order's second task (None otherwise)",
    "DroppedView.cycle": "the tasks of the cycle the asked orders close, or None",
    "DroppedView.kept_off": "the robots the question keeps off its task",
    "DroppedView.gap": "the needs of the task the other robots lack together",
    "TaskRobots.task": "the task",
    "TaskRobots.robots": "the robots",
    # --- Gap, needs and teams (teams.py)
    "Gap.trait": "the trait",
    "Gap.binary": "it is 0 or 1 everywhere in D",
    "Gap.required": "what the task requires of it",
    "Gap.entry": "the requirement's entry path",
    "Gap.others": "the robots not kept off the task",
    "Gap.other_types": "their types",
    "Needs.name": "the task",
    "Needs.needs": "its requirements that are not zero",
    "TraitItem.trait": "the trait",
    "TraitItem.amount": "the amount (a 0/1 trait: 1)",
    "TraitItem.binary": "it is 0 or 1 everywhere in D: word it as a noun",
    "TraitItem.entry": "its entry path, for `d(entry, text)`",
    "Team.task": "the task",
    "Team.robots": "the robots, in domain order",
    "Team.groups": "the robots by type",
    "Team.sums": "the non-binary traits the task needs, summed over the team (two robots or more)",
    "TeamGroup.type": "the robot type",
    "TeamGroup.robots": "its robots in the team",
    "TeamGroup.traits": "the type's traits that are not zero",
    "TeamGroup.speed": "the type's speed",
    "TeamGroup.speed_entry": "the speed's entry path",
    "TraitSum.trait": "the trait",
    "TraitSum.amount": "what the team provides",
    "TraitSum.required": "what the task requires",
    "Shortfall.trait": "the trait",
    "Shortfall.required": "what the task requires",
    "Shortfall.provided": "what the coalition provides",
    "ShortTrait.binary": "it is 0 or 1 everywhere in D",
    "ShortTrait.entry": "the requirement's entry path",
    # --- CapabilityView
    "CapabilityView.needs": "the task and every requirement of it that is not zero",
    "CapabilityView.system_team": "S's team for the task",
    "CapabilityView.foil_team": "the other plan's team for the task",
    "CapabilityView.task": "the task",
    "CapabilityView.system": "S's robots on the task",
    "CapabilityView.foil": "the other plan's robots on it",
    "CapabilityView.added": "robots the other plan adds",
    "CapabilityView.removed": "robots it takes off",
    "CapabilityView.groups": "the robot types involved in S or the other plan",
    "CapabilityView.system_groups": "those of S",
    "CapabilityView.foil_groups": "those of the other plan",
    "CapabilityView.factor": "the allocation factor",
    "TypeGroup.type": "the robot type",
    "TypeGroup.vector": "its trait vector (in `traits` order)",
    "TypeGroup.speed": "its speed",
    "TypeGroup.robots": "its robots among those involved",
    "TaskView.name": "the task",
    "TaskView.kind": "its kind (from the scenario)",
    "TaskView.requirement": "its requirement vector (in `traits` order)",
    "TaskView.duration": "its work time",
    # --- times
    "TimedView.subject": "the task or robot (None for the makespan)",
    "TimedView.system": "the time in S",
    "TimedView.foil": "the time in the other plan",
    "TimedView.change": "the relative change (0 when the comparator gave none)",
    "TimedView.infinite": "the change is infinite (a robot that had no work has some)",
    "TimedView.critical": "the filter marked it critical",
    "TimedView.more": "the change is positive",
    "TimedView.less": "the change is negative",
    "TimedView.factor": "the factor itself",
    "TaskTimeView.task": "the task",
    "TaskTimeView.slowest_system": "the member that sets the coalition's pace in S",
    "TaskTimeView.slowest_foil": "the one in the other plan",
    "TaskTimeView.slowest_changed": "its type differs, so the speeds explain the change",
    "Slowest.robot": "the robot",
    "Slowest.type": "its type",
    "Slowest.speed": "the type's speed",
    "RobotView.robot": "the robot",
    "RobotView.type": "its type",
    "RobotView.speed": "its type's speed",
    "RobotView.idle": "it had work in S and has none",
    "RobotView.busy": "it had none and has some",
    "RobotView.moved": "its finish prints differently",
    "RobotView.tasks": "the time changes of the tasks it works in the other plan, in route order",
    "RobotView.critical_tasks": "the critical ones",
    "RobotView.shown": "its change or one of its tasks is critical",
    "RobotView.parts": "its time split into travel, work and waiting",
    "RobotView.listed": "its finish changed beyond Z and prints differently, or one of its parts is shown",
    "RobotView.starts": "its tasks whose start moved later by more than Z, and what held each",
    "Parts.travel": "travel time, with the distances",
    "Parts.work": "time working on tasks",
    "Parts.waiting": "time waiting (for a teammate or a predecessor)",
    "Part.system": "the seconds in S",
    "Part.foil": "the seconds in the other plan",
    "Part.change": "the relative change",
    "Part.critical": "the change is beyond Z",
    "Part.more": "the change is positive",
    "Part.less": "the change is negative",
    "Part.shown": "critical and printing differently in minutes",
    "TravelPart.distance_system": "metres travelled in S",
    "TravelPart.distance_foil": "metres travelled in the other plan",
    "TravelPart.type": "the robot's type",
    "TravelPart.speed": "the type's speed",
    "StartView.task": "the task",
    "StartView.held_by": "what its start waited for in the other plan, or None",
    "HeldBy.kind": "`precedence` (it waits for `task` to finish), `busy` (for `robot`, coming from `task`) or "
                   "`travel` (for `robot`, coming from its start)",
    "HeldBy.task": "the predecessor, or the task the robot comes from (None for travel)",
    "HeldBy.robot": "the robot it waits for (None for precedence)",
    "TaskLine.task": "the task",
    "TaskLine.time": "its time change, or None",
    "TaskLine.start": "its later start, or None",
    # --- others
    "OtherView.kind": "the factor's kind",
    "OtherView.label": "the comparator's label, or the kind with spaces",
    "OtherView.subject": "the task or robot, or None",
    "OtherView.system": "the value in S",
    "OtherView.foil": "the value in the other plan",
    "OtherView.unit": "its unit (may be empty)",
    "OtherView.change": "the relative change (None when the difference is not numeric)",
    "OtherView.infinite": "the change is infinite",
    "OtherView.numeric": "both values are numbers",
    # --- causes (views.py)
    "TraitDeficitView.task": "the task",
    "TraitDeficitView.coalition": "its robots",
    "TraitDeficitView.groups": "the robots by type",
    "TraitDeficitView.shortfalls": "each trait it lacks",
    "TraitDeficitView.requirements": "every requirement of the task that is not zero",
    "TraitDeficitView.team": "the coalition as a team",
    "TraitDeficitView.short": "the short traits, each with `binary` and `entry`",
    "TraitDeficitView.kind": "`trait_deficit`",
    "Requirement.trait": "the trait",
    "Requirement.required": "what the task requires",
    "EmptyCoalitionView.task": "the task",
    "EmptyCoalitionView.needs": "its requirements that are not zero",
    "EmptyCoalitionView.requirements": "the same as a `Needs`, with entries",
    "EmptyCoalitionView.was": "the robots S gives the task",
    "EmptyCoalitionView.kind": "`empty_coalition`",
    "PrecedenceView.before": "the task that must finish first",
    "PrecedenceView.after": "the task that must start after it",
    "PrecedenceView.cycle": "the tasks, when the asked orders close a cycle; else None",
    "PrecedenceView.kind": "`precedence`",
    "NoMotionView.robot": "the robot",
    "NoMotionView.type": "its type",
    "NoMotionView.from_": "where the path would start (x, y)",
    "NoMotionView.to": "where it would end (x, y)",
    "NoMotionView.task": "the task it was going to, or None",
    "NoMotionView.kind": "`no_motion_plan`",
    # --- the lead (lead.py)
    "Lead.verdict": "`worse`, `same` or `better`",
    "Lead.equal": "both makespans print alike",
    "Lead.system": "S's makespan",
    "Lead.foil": "the other plan's",
    "Lead.difference": "the other's minus S's",
    "Lead.change": "the relative change",
    "Lead.longer": "the other plan takes longer",
    "Lead.threshold": "Z",
    "Lead.within": "the change is within Z",
    "Lead.driver": "the largest difference, None when none shows",
    "Lead.touched": "the questions name the driver's robot or task",
    "Lead.asked_tasks": "the tasks whose team a question names",
    "Lead.show_driver": "name the driver: the plan is no worse, or the questions do not touch it",
    "TravelDriver.robot": "the robot whose travel moves the most time",
    "TravelDriver.type": "its type",
    "TravelDriver.speed": "the type's speed",
    "TravelDriver.entry": "the speed's entry path",
    "TravelDriver.system": "its travel in S",
    "TravelDriver.foil": "in the other plan",
    "TravelDriver.effect": "the seconds it moves",
    "TravelDriver.kind": "`travel`",
    "PaceDriver.task": "the task whose pace moves the most time",
    "PaceDriver.system": "its time in S",
    "PaceDriver.foil": "in the other plan",
    "PaceDriver.effect": "the seconds it moves",
    "PaceDriver.slowest": "the slowest member in S, then in the other plan",
    "PaceDriver.kind": "`pace`",
    "PaceSlowest.entry": "the speed's entry path",
}


# --- the tables -----------------------------------------------------------------------
API = "reference/api.md"  # where the core's models are documented, relative to the guide


def views(root: type | None = None) -> list[type]:
    """Every view reachable from ``root`` (``TemplateValues``) through its fields' types and
    its bases, in the order a reader meets them."""
    if root is None:
        from cemrs_explain.values import TemplateValues

        root = TemplateValues
    out: list[type] = []
    queue = [root]
    while queue:
        view = queue.pop(0)
        if view in out:
            continue
        out.append(view)
        queue += [b for b in view.__mro__[1:] if dataclasses.is_dataclass(b)]
        hints = typing.get_type_hints(view)
        queue += [t for f in dataclasses.fields(view) for t in _inner(hints[f.name]) if _is_view(t)]
    return out


def problems(found: list[type], fields: dict[str, str] = FIELDS, captions: dict[str, str] = CAPTIONS) -> list[str]:
    """A field of a view that ``fields`` does not describe, or an entry naming no field."""
    keys = {f"{v.__name__}.{name}" for v in found for name in own_fields(v)}
    here = "cemrs_explain/values_doc.py"
    out = [f"{k}: a template value with no description in {here}" for k in sorted(keys - set(fields))]
    out += [f"{k}: described in {here}, but no view has it" for k in sorted(set(fields) - keys)]
    out += [f"{v.__name__}: a view with neither a docstring nor a caption" for v in found
            if not (v.__name__ in captions or (v.__doc__ and not v.__doc__.startswith(f"{v.__name__}(")))]
    return out


def values_markdown(root: type | None = None) -> str:
    """The tables of the guide: one per view, each field with its type and meaning.
    Raises ValueError naming each field without a description (the build fails)."""
    found = views(root)
    wrong = problems(found)
    if wrong:
        raise ValueError("the template values' tables are incomplete:\n  " + "\n  ".join(wrong))
    blocks = []
    for view in found:
        caption = CAPTIONS.get(view.__name__) or " ".join((view.__doc__ or "").split())
        hints = typing.get_type_hints(view)
        rows = [f"| `{name}` | {_type(hints[name])} | {FIELDS[f'{view.__name__}.{name}']} |"
                for name in own_fields(view)]
        for base in (b for b in view.__mro__[1:] if dataclasses.is_dataclass(b)):
            inherited = ", ".join(f"`{n}`" for n in own_fields(base))
            rows.append(f"| {inherited} | | as in {_link(base)} |")
        blocks.append("\n".join([f"**`{view.__name__}`**: {caption}", f"{{: #{anchor(view)} }}", "",
                                 "| field | type | what |", "|---|---|---|", *rows]))
    return "\n\n".join(blocks) + "\n"


def own_fields(view: type) -> list[str]:
    """The fields ``view`` declares itself (its bases' are theirs), in order."""
    declared = view.__dict__.get("__annotations__", {})
    return [f.name for f in dataclasses.fields(view) if f.name in declared]


def anchor(view: type) -> str:
    return f"values-{view.__name__.lower()}"


def _is_view(hint: Any) -> bool:
    return isinstance(hint, type) and dataclasses.is_dataclass(hint)


def _inner(hint: Any) -> list[Any]:
    return [hint, *(t for a in typing.get_args(hint) for t in _inner(a))]


def _link(view: type) -> str:
    return f"[`{view.__name__}`](#{anchor(view)})"


def _type(hint: Any) -> str:
    """A field's type as a template author reads it: text, number, list of ..., a link."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if hint is type(None):
        return "None"
    if origin is typing.Literal:
        return "text"
    if origin in (types.UnionType, typing.Union):
        return " or ".join(dict.fromkeys(_type(a) for a in args))
    if origin is list:
        return f"list of {_type(args[0])}"
    if origin is tuple:
        return "(" + ", ".join(_type(a) for a in args) + ")"
    if origin is dict:
        return "mapping"
    if hint is typing.Any:
        return "any"
    names = {str: "text", float: "number", int: "integer", bool: "true or false"}
    if hint in names:
        return names[hint]
    if _is_view(hint):
        return _link(hint)
    module, name = getattr(hint, "__module__", ""), getattr(hint, "__qualname__", str(hint))
    return f"[`{name}`]({API}#{module}.{name})" if module.startswith("cemrs_core.") else f"`{name}`"
