"""The four real problem files from the public ITAGS repositories (read from
../shared/peers, never copied here)."""

from __future__ import annotations

import pytest
from import_problems import peers_or_skip

from cemrs_core.app.manager import Plugins
from cemrs_core.app.sources import open_scenario
from cemrs_core.base.errors import ScenarioError
from cemrs_core.model.domain import Domain
from cemrs_itags import plugin as itags_plugin
from cemrs_itags.fileimport import readers
from cemrs_itags.fileimport.importer import accepts, import_itags

SURVIVOR_TRAITS = ["aerial", "speed", "payload", "water", "construction"]


def _all_points(d: Domain) -> list[tuple[float, float]]:
    return [r.start for r in d.robots] + [t.origin for t in d.tasks] + [t.end for t in d.tasks]


def test_survivor_6r20t_on_the_iros_map() -> None:
    peers = peers_or_skip()
    result = import_itags(peers / "itags-survivor-6r20t.json", traits=SURVIVOR_TRAITS)
    d = result.domain
    assert (len(d.robots), len(d.tasks)) == (6, 20)
    assert d.map.kind == "grid" and d.map.bounds == (-106.0, -77.75, 106.0, 77.75)
    assert d.precedence == [("exstinguishFire_1", "repairBuilding_1"), ("exstinguishFire_2", "repairBuilding_5"),
                            ("exstinguishFire_3", "repairBuilding_10")]
    assert len(result.task_renames()) == 20  # every name repeats
    assert d.type_vector("CraneAerial") == [1, 4, 3.4, 2, 4]
    assert d.robot_types["FireTruckAerial"].speed == 6.0
    assert d.task("repairBuilding_3").requires == {"speed": 0.1, "construction": 6}
    assert d.task("exstinguishFire_2").kind == "exstinguishFire"
    assert d.task("exstinguishFire_2").destination == (52.5, -9.25)
    # both planners of the file plan on the same map: no species flies
    assert not any(rt.aerial for rt in d.robot_types.values())
    assert all(d.map.is_free(p) for p in _all_points(d))
    moved = {m.owner: m for m in result.moved}
    assert "robots.CraneGround0.start" in moved and "robots.Ambulance0.start" not in moved
    assert max(m.distance for m in result.moved) < 10.0  # a building's size, not across the map


def test_survivor_6r5t_leaves_out_the_task_not_planned() -> None:
    peers = peers_or_skip()
    result = import_itags(peers / "itags-survivor-6r5t.json")
    assert [t.name for t in result.domain.tasks] == ["moveSurvivor", "exstinguishFire", "clearRubble",
                                                     "repairBuilding"]
    assert result.domain.precedence == [("exstinguishFire", "repairBuilding")]
    assert any("lostTask is not in plan_task_indices" in n for n in result.notes)


@pytest.mark.parametrize(("name", "robots", "tasks", "precedences"),
                         [("qitags-polypixel-5r10t.json", 5, 10, 5), ("qitags-polypixel-10r20t.json", 10, 20, 15)])
def test_polypixel_problems_are_free_space(name: str, robots: int, tasks: int,
                                           precedences: int) -> None:
    peers = peers_or_skip()
    result = import_itags(peers / name)
    d = result.domain
    assert (len(d.robots), len(d.tasks), len(d.precedence)) == (robots, tasks, precedences)
    assert d.map.kind == "free" and result.moved == [] and result.renames == []
    assert d.traits == ["trait0"] and d.robot_types["warthog"].traits == {"trait0": 1.0}
    assert all(d.map.is_free(p) for p in _all_points(d))
    assert d.task("task0").origin == ((709.0, 802.0) if robots == 5 else (473.0, 722.0))


def test_every_peers_file_is_accepted_and_opens_through_the_reader_hook() -> None:
    peers = peers_or_skip()
    plugins = Plugins.empty()
    plugins.register(itags_plugin, "itags")
    assert [r.name for r in plugins.scenario_readers()] == ["itags"]
    for path in sorted(peers.glob("*.json")):
        assert accepts(path, path.read_bytes()[:4096]), path
        domain = open_scenario(str(path), plugins)
        assert domain.name == path.stem


def test_reader_returns_its_notes_with_the_domain() -> None:
    peers = peers_or_skip()
    result = readers.read(peers / "itags-survivor-6r20t.json", {"traits": ",".join(SURVIVOR_TRAITS)})
    assert result.domain.traits == SURVIVOR_TRAITS
    assert result.notes[:2] == ("tasks[0] exstinguishFire -> exstinguishFire_1",
                                "tasks[1] repairBuilding -> repairBuilding_1")
    assert "tasks[19] repairBuilding -> repairBuilding_10" in result.notes
    with pytest.raises(ScenarioError, match="unknown option"):
        readers.read(peers / "itags-survivor-6r20t.json", {"colour": "red"})
