"""The numbers a CE-MRS answer states, declared as claims for ``--verify``.

They are read off the same template values the pack words (never off the text), for
what the ``en`` pack prints, and every critical time (a pack or a ``--template-dir`` may
print any of them): the makespans and their change, each shown robot's makespan
and change, where its time went (detailed style), its critical tasks' changes and the
starts that moved; the values of D the text reveals; what an uncovered task's coalition
provides, the points of a missing motion plan and the numbers of a planner's own kind of
cause (a search limit); Z when the answer says "within Z"; and
the same for the nearest feasible plan (``of="nearest"``) with its number of changes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from cemrs_core.plugin import Claim, Domain, Revealed
from cemrs_explain.values import (
    Comparison,
    NoMotionView,
    RobotView,
    TemplateValues,
    TraitDeficitView,
    TravelDriver,
)

PARTS = ("travel", "work", "waiting")


class _Claims:
    """Claims in order, each once."""

    def __init__(self) -> None:
        self.items: list[Claim] = []
        self._seen: set[Claim] = set()

    def add(self, quantity: str, value: float, subject: str | None = None, of: str | None = None) -> None:
        if not math.isfinite(value):  # an infinite change is worded ("becomes busy"), not a number
            return
        c = Claim(quantity=quantity, subject=subject, of=of, value=float(value))
        if c not in self._seen:
            self._seen.add(c)
            self.items.append(c)


def claims_of(domain: Domain, values: TemplateValues, revealed: Sequence[Revealed]) -> list[Claim]:
    """Every number the values of one CE-MRS answer ask a pack to show."""
    out = _Claims()
    for r in revealed:
        out.add("entry", r.value, r.entry)
    if values.case == "nothing_new" and values.system.makespan is not None:
        out.add("makespan", values.system.makespan, of="system")
    for c in values.infeasibility:
        if isinstance(c, TraitDeficitView):
            task = c.task.name
            for s in c.shortfalls:
                out.add("entry", s.required, f"tasks.{task}.requires.{s.trait}")
                out.add("provided", s.provided, f"{task}.{s.trait}", of="foil")
            for t in c.team.sums if values.style != "paper" else []:
                out.add("provided", t.amount, f"{task}.{t.trait}", of="foil")
        elif isinstance(c, NoMotionView):
            for point in (c.from_, c.to):
                _point(domain, out, point)
        elif isinstance(c, dict):  # a planner's own kind of cause
            for key, v in c.items():
                if isinstance(v, int | float) and not isinstance(v, bool):
                    out.add("cause", v, f"{c['kind']}.{key}")
    if values.case == "feasible":
        _schedule(out, values, "foil", values.style)
        if values.style != "paper":
            _operator(out, values, "foil")
        for f in values.others:
            subject = f"{f.kind}/{f.subject or ''}"
            if f.numeric:
                out.add("factor", f.system, subject, of="system")
                out.add("factor", f.foil, subject, of="foil")
            if f.change is not None:
                out.add("factor_change", f.change, subject, of="foil")
    nearest = values.nearest
    if nearest is not None and nearest.found:
        out.add("allocation_changes", nearest.distance, of="nearest")
        if nearest.same_as_system and values.system.makespan is not None:
            out.add("makespan", values.system.makespan, of="system")
        _schedule(out, nearest, "nearest", values.style)
        if values.style != "paper" and not nearest.same_as_system:
            _operator(out, nearest, "nearest")
    if values.equivalent or (nearest is not None and nearest.equivalent):
        out.add("threshold", values.threshold)
    return out.items


def _operator(out: _Claims, view: Comparison, of: str) -> None:
    """What the operator's wording adds: the lead, the teams' sums, the task lines."""
    lead = view.lead
    if lead is not None:
        out.add("makespan", lead.system, of="system")
        out.add("makespan", lead.foil, of=of)
        out.add("makespan_difference", lead.difference, of=of)
        out.add("makespan_change", lead.change, of=of)
        if lead.verdict == "same" and not lead.equal and lead.within:
            out.add("threshold", lead.threshold)
        d = lead.driver
        if d is not None and lead.show_driver:
            if isinstance(d, TravelDriver):
                quantity, subject = "travel", d.robot
            else:  # a task's pace
                quantity, subject = "task_time", d.task
            out.add(quantity, d.system, subject, of="system")
            out.add(quantity, d.foil, subject, of=of)
    for c in view.capabilities:
        for team, which in ((c.system_team, "system"), (c.foil_team, of)):
            for s in team.sums:
                out.add("provided", s.amount, f"{team.task}.{s.trait}", of=which)
    for line in view.task_lines:
        if line.time is not None:
            t = line.time
            out.add("task_time", t.system, t.subject, of="system")
            out.add("task_time", t.foil, t.subject, of=of)
            out.add("task_time_change", t.change, t.subject, of=of)
        if line.start is not None:
            out.add("start", line.start.system, line.task, of="system")
            out.add("start", line.start.foil, line.task, of=of)
    for r in view.robots:
        if not r.listed:
            continue
        out.add("robot_makespan", r.system, r.robot, of="system")
        out.add("robot_makespan", r.foil, r.robot, of=of)
        _parts(out, r, of, shown=True)


def _parts(out: _Claims, r: RobotView, of: str, shown: bool) -> None:
    """A robot's travel, work and waiting (and its distance) where the text shows them: each
    ``shown`` part (the operator's time lines), else each critical one (the schedule)."""
    for name, part in zip(PARTS, r.parts.all(), strict=True):
        if (part.shown if shown else part.critical):
            out.add(name, part.system, r.robot, of="system")
            out.add(name, part.foil, r.robot, of=of)
    travel = r.parts.travel
    if (travel.shown if shown else travel.critical):
        out.add("distance", travel.distance_system, r.robot, of="system")
        out.add("distance", travel.distance_foil, r.robot, of=of)


def _schedule(out: _Claims, view: Comparison, of: str, style: str) -> None:
    """The makespans, the shown robots and their tasks of one comparison with S."""
    for f in view.critical:  # a pack may print any critical time, as a --template-dir might
        if f.kind in ("makespan", "task_time", "robot_makespan"):
            out.add(f.kind, f.system, f.subject, of="system")
            out.add(f.kind, f.foil, f.subject, of=of)
            if f.change is not None:
                out.add(f"{f.kind}_change", f.change, f.subject, of=of)
    span = view.makespan
    if span is not None:
        out.add("makespan", span.system, of="system")
        out.add("makespan", span.foil, of=of)
        out.add("makespan_change", span.change, of=of)
    for r in view.robots:
        if not r.shown:
            continue
        out.add("robot_makespan", r.system, r.robot, of="system")
        out.add("robot_makespan", r.foil, r.robot, of=of)
        if not r.infinite:
            out.add("robot_makespan_change", r.change, r.robot, of=of)
        for t in r.critical_tasks:
            out.add("task_time_change", t.change, t.subject, of=of)
        if style == "paper":
            continue
        if r.critical:
            _parts(out, r, of, shown=False)
        for s in r.starts:
            out.add("start", s.system, s.task, of="system")
            out.add("start", s.foil, s.task, of=of)


def _point(domain: Domain, out: _Claims, point: Sequence[float]) -> None:
    """A point of a motion cause, named by where D has it (a robot's start, a task's end)."""
    for name, xy in _points(domain):
        if abs(xy[0] - point[0]) <= 1e-9 and abs(xy[1] - point[1]) <= 1e-9:
            out.add("coordinate", point[0], f"{name}.x")
            out.add("coordinate", point[1], f"{name}.y")
            return


def _points(domain: Domain) -> list[tuple[str, tuple[float, float]]]:
    out = [(f"robots.{r.name}.start", r.start) for r in domain.robots]
    out += [(f"tasks.{t.name}.origin", t.origin) for t in domain.tasks]
    out += [(f"tasks.{t.name}.destination", t.destination) for t in domain.tasks if t.destination is not None]
    return out
