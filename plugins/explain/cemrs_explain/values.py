"""What the ``cemrs_*`` templates receive, typed (docs/template-packs.md lists every field).

Each view is a small frozen dataclass, built by keyword, so the explainer's own code that
reads the values back (claims, revealed entries) names a field and mypy catches a misspelt
one. Jinja reads ``r.parts.travel.critical`` off these, and ``r["parts"]`` too (it falls
back from an item to an attribute), so a pack may read them either way. The builders are
in views.py, lead.py and nearest_view.py; the shapes of needs and teams are in teams.py and
those of a robot's time in timeline.py, beside their builders.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, Literal

from cemrs_core.plugin import Cause, Domain, Factor, Question, Solution
from cemrs_explain.teams import Gap, Needs, Shortfall, ShortTrait, Team
from cemrs_explain.timeline import Parts, StartView


# --- factors and the robots behind them (views.py) ----------------------------------
@dataclass(frozen=True, kw_only=True)
class TypeGroup:
    type: str
    vector: list[float]
    speed: float
    robots: list[str]


@dataclass(frozen=True, kw_only=True)
class TaskView:
    name: str
    kind: str
    requirement: list[float]
    duration: float


@dataclass(frozen=True, kw_only=True)
class Slowest:
    """The coalition member that sets the pace."""

    robot: str
    type: str
    speed: float


@dataclass(frozen=True, kw_only=True)
class TimedView:
    """A time factor: its values in S and S' (seconds) and its relative change."""

    subject: str | None
    system: float
    foil: float
    change: float
    infinite: bool
    critical: bool
    more: bool
    less: bool
    factor: Factor


@dataclass(frozen=True, kw_only=True)
class TaskTimeView(TimedView):
    task: TaskView
    slowest_system: Slowest | None
    slowest_foil: Slowest | None
    slowest_changed: bool


@dataclass(frozen=True, kw_only=True)
class RobotView(TimedView):
    robot: str
    type: str
    speed: float
    idle: bool
    busy: bool
    moved: bool
    tasks: list[TaskTimeView]
    critical_tasks: list[TaskTimeView]
    shown: bool
    parts: Parts
    listed: bool
    starts: list[StartView]


@dataclass(frozen=True, kw_only=True)
class CapabilityView:
    """One F_A entry: the task, its needs and the robots of S and S' by type."""

    needs: Needs
    system_team: Team
    foil_team: Team
    task: TaskView
    system: list[str]
    foil: list[str]
    added: list[str]
    removed: list[str]
    groups: list[TypeGroup]
    system_groups: list[TypeGroup]
    foil_groups: list[TypeGroup]
    factor: Factor


@dataclass(frozen=True, kw_only=True)
class TaskLine:
    """A task whose critical time or start prints differently."""

    task: str
    time: TaskTimeView | None
    start: StartView | None


@dataclass(frozen=True, kw_only=True)
class OtherView:
    """A factor of a kind a third-party comparator added."""

    kind: str
    label: str
    subject: str | None
    system: Any
    foil: Any
    unit: str
    change: float | None
    infinite: bool
    numeric: bool


# --- the causes of an infeasible A', grouped (views.py) -----------------------------
@dataclass(frozen=True, kw_only=True)
class TraitDeficitView:
    task: TaskView
    coalition: list[str]
    groups: list[TypeGroup]
    shortfalls: list[Shortfall]
    requirements: Needs
    team: Team
    short: list[ShortTrait]
    kind: Literal["trait_deficit"] = "trait_deficit"


@dataclass(frozen=True, kw_only=True)
class Requirement:
    trait: str
    required: float


@dataclass(frozen=True, kw_only=True)
class EmptyCoalitionView:
    task: TaskView
    needs: list[Requirement]
    requirements: Needs
    was: list[str]  # the robots S gives the task
    kind: Literal["empty_coalition"] = "empty_coalition"


@dataclass(frozen=True, kw_only=True)
class PrecedenceView:
    before: str
    after: str
    cycle: list[str] | None
    kind: Literal["precedence"] = "precedence"


@dataclass(frozen=True, kw_only=True)
class NoMotionView:
    robot: str
    type: str
    from_: list[float]
    to: list[float]
    task: str | None
    kind: Literal["no_motion_plan"] = "no_motion_plan"

    def __getitem__(self, name: str) -> Any:
        # ``from`` is a Python keyword: jinja reads ``c.from`` as this item, having found no attribute
        if name == "from":
            return self.from_
        raise KeyError(name)


# A planner's own kind of cause (search_limit, ...) stays its JSON fields, as a dict.
InfeasibilityView = TraitDeficitView | EmptyCoalitionView | PrecedenceView | NoMotionView | dict[str, Any]


# --- the lead (lead.py) -------------------------------------------------------------
@dataclass(frozen=True, kw_only=True)
class TravelDriver:
    """A robot's travel, at its type's speed ``entry``, moves the most time."""

    robot: str
    type: str
    speed: float
    entry: str
    system: float
    foil: float
    effect: float
    kind: Literal["travel"] = "travel"


@dataclass(frozen=True, kw_only=True)
class PaceSlowest(Slowest):
    entry: str  # the speed's path


@dataclass(frozen=True, kw_only=True)
class PaceDriver:
    """A task's pace, set by a slowest member of another type, moves the most time."""

    task: str
    system: float
    foil: float
    effect: float
    slowest: list[PaceSlowest]  # in S, in the other plan
    kind: Literal["pace"] = "pace"


Driver = TravelDriver | PaceDriver


@dataclass(frozen=True, kw_only=True)
class Lead:
    verdict: Literal["worse", "same", "better"]
    equal: bool
    system: float
    foil: float
    difference: float
    change: float
    longer: bool
    threshold: float
    within: bool
    driver: Driver | None
    touched: bool
    asked_tasks: list[str]
    show_driver: bool


# --- a comparison with S: S' (the answer) or the nearest feasible plan ---------------
@dataclass(frozen=True, kw_only=True)
class Comparison:
    """What the answer and the nearest plan share: the factors against S and their views."""

    factors: list[Factor]
    critical: list[Factor]
    capabilities: list[CapabilityView]
    makespan: TimedView | None
    robots: list[RobotView]
    lead: Lead | None
    task_lines: list[TaskLine]
    better: bool
    equivalent: bool


@dataclass(frozen=True, kw_only=True)
class TaskRobots:
    task: str
    robots: list[str]


@dataclass(frozen=True, kw_only=True)
class DroppedView:
    """A question the nearest plan cannot keep, and why."""

    question: Question
    kind: str
    text: str
    reason: str
    task: str | None
    robot: str | None
    before: str | None
    after: str | None
    cycle: list[str] | None
    kept_off: list[str]
    gap: list[Gap]


@dataclass(frozen=True, kw_only=True)
class NearestValues(Comparison):
    """``nearest``: the nearest feasible plan to an infeasible A', and its comparison with S."""

    questions_count: int
    kept_all: bool
    dropped_all: bool
    found: bool
    reason: str | None
    exact: bool
    stopped: str | None  # "stopped at its time limit (N s)", or None
    same_as_system: bool
    solution: Solution | None
    added: list[TaskRobots]  # the robots it adds to each task
    removed: list[TaskRobots]
    distance: int
    dropped: list[DroppedView]
    orders: list[tuple[str, str]]


@dataclass(frozen=True, kw_only=True)
class TemplateValues(Comparison):
    """What every ``cemrs_*`` template receives."""

    case: Literal["feasible", "infeasible", "nothing_new"]
    questions: list[str]
    foil: list[Question]
    notes: list[str]
    unchanged: list[Question]
    orders: list[tuple[str, str]]
    threshold: float
    traits: list[str]
    domain: Domain
    system: Solution
    foil_solution: Solution | None
    infeasibility: list[InfeasibilityView]
    causes: list[Cause]
    tasks: list[TaskTimeView]
    binary: list[str]
    style: str
    others: list[OtherView]
    nearest: NearestValues | None = None  # for an infeasible A' (nearest_view.nearest_values)

    def template_kwargs(self) -> dict[str, Any]:
        """The values as the templates' names (shallow: the views stay views)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}
