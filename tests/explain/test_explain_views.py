"""What the templates receive: robot types grouped once, the pace-setting member, causes."""

from __future__ import annotations

from dataclasses import fields

import pytest

from cemrs_core.model.explanation import Factor
from cemrs_core.plugin import TraitDeficit
from cemrs_core.scenarios.loader import load_scenario
from cemrs_explain.values import NearestValues, Slowest, TemplateValues, TraitDeficitView, TypeGroup
from cemrs_explain.values_doc import values_markdown
from cemrs_explain.views import capability_view, infeasibility_views, slowest, type_groups

DOMAIN = load_scenario("sar-1")


def test_a_type_appears_once_with_its_vector_and_all_its_robots() -> None:
    groups = type_groups(DOMAIN, ["firetruck1", "ambulance1", "firetruck2"])
    assert groups == [
        TypeGroup(type="firetruck", vector=[1500, 0, 1, 1], speed=7, robots=["firetruck1", "firetruck2"]),
        TypeGroup(type="ambulance", vector=[2500, 1, 1, 0], speed=8, robots=["ambulance1"]),
    ]


def test_a_wrong_trait_shows_in_the_group_vector() -> None:
    wrong = DOMAIN.with_trait("ambulance", "forklift", 1)
    assert type_groups(wrong, ["ambulance1"])[0].vector == [2500, 1, 1, 1]


def test_the_slowest_member_sets_the_pace_ties_in_domain_order() -> None:
    assert slowest(DOMAIN, ["ambulance1", "dumptruck1"]) == Slowest(robot="dumptruck1", type="dumptruck", speed=4)
    pace = slowest(DOMAIN, ["firetruck2", "firetruck1"])
    assert pace is not None and pace.robot == "firetruck1"
    assert slowest(DOMAIN, []) is None


def test_a_capability_view_names_who_joined_and_who_left() -> None:
    f = Factor(kind="allocation", subject="D1", system=["firetruck1", "ambulance1"],
               foil=["dumptruck1", "firetruck1"], change=None)
    view = capability_view(DOMAIN, f)
    assert view.added == ["dumptruck1"] and view.removed == ["ambulance1"]
    assert [g.type for g in view.groups] == ["dumptruck", "firetruck", "ambulance"]
    assert view.task.requirement == [1150, 0, 1, 1]


def test_deficits_of_one_task_are_grouped_with_the_coalition_types() -> None:
    causes = [TraitDeficit(task="D3", trait="capacity", required=4200, provided=2500, coalition=["ambulance1"]),
              TraitDeficit(task="D3", trait="forklift", required=1, provided=0, coalition=["ambulance1"])]
    (view,) = infeasibility_views(DOMAIN, causes)
    assert isinstance(view, TraitDeficitView) and view.kind == "trait_deficit" and view.task.name == "D3"
    assert [s.trait for s in view.shortfalls] == ["capacity", "forklift"]
    assert view.groups[0].vector == [2500, 1, 1, 0]
    assert [(s.trait, s.binary, s.entry) for s in view.short] == [
        ("capacity", False, "tasks.D3.requires.capacity"), ("forklift", True, "tasks.D3.requires.forklift")]


@pytest.mark.parametrize("view", [TemplateValues, NearestValues])
def test_the_pack_guide_names_every_value_a_template_receives(view: type) -> None:
    # the guide's values tables are generated from values_doc at build time: every field is in them
    tables = values_markdown()
    assert f"**`{view.__name__}`**" in tables
    assert [f.name for f in fields(view) if f"`{f.name}`" not in tables] == []
