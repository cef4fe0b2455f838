"""What the detailed (operator's) wording reveals of D: every value its templates show.

A list of a task's needs or of a type's traits is complete (teams.py), so it reveals the
whole vector; a speed is revealed where the lead, a task's pace or a robot's travel names
it; a question the nearest plan drops for coverage reveals the needs the other robots lack
and, for a trait a robot has or not, that the other types lack it.
"""

from __future__ import annotations

from cemrs_core.plugin import Domain, Entry, Revealed, reveal, task_entries
from cemrs_explain.lead import driver_entries
from cemrs_explain.teams import revealed_by_lists
from cemrs_explain.values import Comparison, EmptyCoalitionView, TemplateValues, TraitDeficitView


def detailed_revealed(domain: Domain, values: TemplateValues) -> list[Revealed]:
    out: list[Revealed] = []
    _comparison(domain, values, out)
    for c in values.infeasibility:
        if isinstance(c, TraitDeficitView):
            revealed_by_lists(domain, [c.requirements], [c.team], out)
        elif isinstance(c, EmptyCoalitionView):
            reveal(domain, task_entries(domain, c.task.name), out)
    near = values.nearest
    if near is not None:
        for d in near.dropped:
            for g in d.gap:
                if d.task is not None:  # a coverage gap is always of a task
                    reveal(domain, [Entry("requirement", d.task, g.trait)], out)
                if g.binary:
                    reveal(domain, [Entry("trait", t, g.trait) for t in g.other_types], out)
        if near.found:
            _comparison(domain, near, out)
    return out


def _comparison(domain: Domain, view: Comparison, out: list[Revealed]) -> None:
    """The lead, the teams, the task lines and the robots of one comparison with S."""
    lead = view.lead
    if lead is not None and lead.show_driver:
        reveal(domain, driver_entries(lead.driver), out)
    for c in view.capabilities:
        revealed_by_lists(domain, [c.needs], [c.system_team, c.foil_team], out)
    for line in view.task_lines:
        t = line.time
        if t is not None and t.slowest_changed:
            reveal(domain, [Entry("speed", s.type) for s in (t.slowest_system, t.slowest_foil) if s is not None], out)
    for r in view.robots:
        if r.listed and not (r.idle or r.busy) and r.parts.travel.shown:
            reveal(domain, [Entry("speed", r.type)], out)
