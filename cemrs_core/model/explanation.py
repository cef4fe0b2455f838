"""Factors F (where S and S' differ), critical factors F_C, and the explanation E_S."""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, StringConstraints, field_serializer

from cemrs_core.model.causes import Cause, CauseType, TraitDeficit, describe_cause
from cemrs_core.model.domain import Domain
from cemrs_core.model.entries import Entry, value_of
from cemrs_core.model.questions import Question
from cemrs_core.model.solution import Solution

# Factor kinds are open: a comparator may add its own (a lower-case name). These four are
# the ones the CE-MRS comparator gives and the ``en`` pack words specially.
BUILTIN_FACTOR_KINDS = ("allocation", "makespan", "task_time", "robot_makespan")
FactorKind = Annotated[str, StringConstraints(pattern=r"^[a-z][a-z0-9_]*$", max_length=64)]


def relative_change(system: float, foil: float) -> float:
    """(x' - x) / x; 0 -> positive is +inf, 0 -> 0 is 0 (the contract's rule)."""
    if system == 0:
        return 0.0 if foil == 0 else math.inf
    return (foil - system) / system


def exceeds(change: float | None, threshold: float) -> bool:
    """Z's meaning, written once: a change is critical when its size is beyond Z, strictly
    (an infinite one always is); no relative change at all (an allocation, a comparator's
    non-numeric difference) is a difference in itself."""
    return change is None or abs(change) > threshold


class Factor(BaseModel):
    """One way S' differs from S (``system`` and ``foil`` are the values compared).

    For ``allocation`` factors the values are the coalitions (robot names) and
    ``change`` is None. For the other built-in kinds they are seconds and ``change`` is the
    relative difference; an infinite change (a robot that becomes busy) serialises as null
    with ``infinite: true``, since JSON has no infinity. A comparator may add kinds of its
    own (``kind`` any lower-case name); ``label`` and ``unit`` then tell templates how to
    word it ("energy use", "kWh").
    """

    model_config = ConfigDict(extra="forbid")

    kind: FactorKind
    subject: str | None
    system: Any
    foil: Any
    change: float | None
    critical: bool = False
    label: str | None = None
    unit: str | None = None

    @property
    def infinite(self) -> bool:
        return self.change is not None and math.isinf(self.change)

    @field_serializer("change")
    def _json_change(self, v: float | None) -> float | None:
        return None if v is None or math.isinf(v) else v

    def to_json(self) -> dict[str, Any]:
        d = self.model_dump(mode="json", exclude_none=False)
        for key in ("label", "unit"):  # the built-in kinds' JSON stays as it was
            if d[key] is None:
                del d[key]
        if self.infinite:
            d["infinite"] = True
        return d


class Revealed(BaseModel):
    """One entry of D whose value an explanation's text shows (``robot_types.ambulance.speed``).

    Explainers list what their text reveals, so an operator (or a study) knows exactly
    which parts of D an answer exposed; a test renders many answers and checks that every
    revealed value is in the text and every value of D in the text is declared.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    entry: str
    value: float


def reveal(domain: Domain, entries: Iterable[Entry], into: list[Revealed] | None = None) -> list[Revealed]:
    """Append each entry with its value in ``domain`` to ``into``, once, in order."""
    out = [] if into is None else into
    seen = {r.entry for r in out}
    for e in entries:
        if e.path not in seen:
            seen.add(e.path)
            out.append(Revealed(entry=e.path, value=value_of(domain, e)))
    return out


def _deficit_types(domain: Domain, cause: TraitDeficit) -> list[str]:
    """The robot types of a deficit's coalition, in the domain's type order, once each."""
    members = {domain.robot(r).type for r in cause.coalition if r in domain.robot_index}
    return [t for t in domain.robot_types if t in members]


def revealed_by_causes(domain: Domain, causes: Iterable[CauseType]) -> list[Revealed]:
    """What ``describe_cause_in`` lines show of D: each short requirement, and what each
    type of the coalition provides of the trait."""
    out: list[Revealed] = []
    for c in causes:
        if isinstance(c, TraitDeficit):
            reveal(domain, [Entry("requirement", c.task, c.trait)], out)
            reveal(domain, [Entry("trait", t, c.trait) for t in _deficit_types(domain, c)], out)
    return out


def describe_cause_in(domain: Domain, cause: CauseType) -> str:
    """``describe_cause``, and for a short trait what each type of the coalition has of it:
    the values of D an operator checks to tell a wrong requirement from a wrong trait."""
    text = describe_cause(cause)
    if isinstance(cause, TraitDeficit):
        types = _deficit_types(domain, cause)
        if types:
            each = ", ".join(f"{t} {value_of(domain, Entry('trait', t, cause.trait)):g}" for t in types)
            text += f" ({cause.trait} of each type: {each})"
    return text


# What a claim can state; cemrs_core.app.verify re-derives each one (docs/reference/json.md#claims).
ClaimQuantity = Literal[
    # seconds in one solution (``of``): the makespan, a task's time or start, a robot's
    # makespan, and where a robot's time goes (travel, work, waiting)
    "makespan", "task_time", "start", "robot_makespan", "travel", "work", "waiting",
    "distance",  # metres a robot travels in ``of``
    # relative changes (x' - x) / x from S to ``of``
    "makespan_change", "task_time_change", "robot_makespan_change",
    # seconds, ``of`` minus S: the makespan, or the sum over tasks joined by "+"
    "makespan_difference", "task_time_difference",
    "entry",  # a value of D, ``subject`` its path (robot_types.ambulance.speed, ...)
    "coordinate",  # a point of D: robots.R.start.x, tasks.T.origin.y, tasks.T.destination.x
    "provided",  # what a task's coalition in ``of`` provides of a trait: subject TASK.TRAIT
    "allocation_changes",  # entries where the allocation of ``of`` differs from A' as asked
    "threshold",  # Z
    "factor", "factor_change",  # a comparator's own factor (subject KIND/SUBJECT), as listed
    "cause",  # a number of a planner's own kind of cause (subject KIND.FIELD), as listed
]


class Claim(BaseModel):
    """One number an explanation states, declared so ``cemrs_core.app.verify`` can re-derive it.

    ``value`` is the number as the explainer computed it, before a template formats it
    (seconds, metres, fractions, the domain's units). ``of`` names the solution it is
    about: ``system`` (S), ``foil`` (S', or A' for ``provided``), or another name whose
    solution the explanation carries as ``details[of]["solution"]`` (CE-MRS: ``nearest``;
    ``Explanation.carried``).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    quantity: ClaimQuantity
    subject: str | None = None
    of: str | None = None
    value: Annotated[float, Field(allow_inf_nan=False)]  # an infinite change is stated in words


class Segment(BaseModel):
    """A piece of an answer's text; ``entry`` the path of the value of D it shows, if any.

    The segments of a text, joined, are the text; a console makes each entry segment a
    chip that opens that entry's editor (cemrs_core.plugin.templates: ``d()``).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    text: str
    entry: str | None = None

    def to_json(self) -> dict[str, str]:
        return {"text": self.text} if self.entry is None else {"text": self.text, "entry": self.entry}


class Carried(BaseModel):
    """``details[of]`` for a claim's ``of`` besides S and S' (CE-MRS: ``nearest``), as
    ``cemrs_core.app.verify`` reads it: the ``solution`` carried there (None when there is
    none). The explainer's other keys pass through untyped; the JSON is the explainer's dict."""

    model_config = ConfigDict(extra="allow", frozen=True)

    solution: Solution | None = None


class Explanation(BaseModel):
    """What an explainer answers to a foil: S', its feasibility, the factors and the text."""

    model_config = ConfigDict(extra="forbid", populate_by_name=True)

    explainer: str
    foil: list[Question]
    system: Solution
    foil_solution: Solution | None
    feasible: bool
    causes: list[Cause] = Field(default_factory=list, alias="infeasibility")
    factors: list[Factor] = Field(default_factory=list)
    text: str
    segments: list[Segment] = Field(default_factory=list)  # the text, values of D marked
    revealed: list[Revealed] = Field(default_factory=list)  # entries of D the text shows
    claims: list[Claim] = Field(default_factory=list)  # the numbers the text states
    notes: list[str] = Field(default_factory=list)  # e.g. questions that asked nothing new
    details: dict[str, Any] = Field(default_factory=dict)  # explainer-specific extras
    stats: dict[str, Any] = Field(default_factory=dict)

    @property
    def critical(self) -> list[Factor]:
        return [f for f in self.factors if f.critical]

    def carried(self, of: str) -> Carried | None:
        """``details[of]`` read as a ``Carried`` (None when it is not a mapping)."""
        extra = self.details.get(of)
        return Carried.model_validate(extra) if isinstance(extra, dict) else None
