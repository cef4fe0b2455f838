"""Every problem a family makes is valid and feasible, over families, sizes 4x7..20x40 and seeds.

Valid: it loads back from its file as the same domain. Feasible: every start, origin and
destination lies in free space and every one reaches every other (the paths planners use),
the task network is a DAG, and the whole team covers every task. And each family has the
shape it promises (chains deep, rare tasks one mix of types, speeds a factor of ten apart).
"""

from __future__ import annotations

import math
import os

import networkx as nx
import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy import ndimage

from cemrs_core.app import FAMILIES, sar_problem
from cemrs_core.model.rules import unmeetable
from cemrs_core.plugin import Domain, ShortestPaths, load_scenario, save_scenario
from cemrs_core.scenarios.families.rare import RARE

EXAMPLES = 200 if os.environ.get("CEMRS_FUZZ") == "long" else 40
SETTINGS = settings(max_examples=EXAMPLES, derandomize=True, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
families = st.sampled_from(sorted(FAMILIES))
robots = st.integers(4, 20)
tasks = st.integers(7, 40)
seeds = st.integers(0, 2**31 - 1)


def points(d: Domain) -> list[tuple[float, float]]:
    return [r.start for r in d.robots] + [t.origin for t in d.tasks] + [t.end for t in d.tasks]


def assert_reachable(d: Domain) -> None:
    """Every point reaches the first robot's start: on a grid through one 4-connected region
    of free cells, elsewhere by the core's shortest paths (what the planners use)."""
    grid = d.map.occupancy
    if grid is not None:
        labels, _ = ndimage.label(~grid.occupied)
        regions = {int(labels[grid.cell(p)]) for p in points(d)}
        assert len(regions) == 1 and 0 not in regions, f"{d.name}: points in regions {regions}"
        return
    paths = ShortestPaths(d.map)
    home = d.robots[0].start
    far = [p for p in points(d) if not math.isfinite(paths.length(home, p))]
    assert far == [], f"{d.name}: cannot reach {far[:3]} from {home}"


@SETTINGS
@given(name=families, n_robots=robots, n_tasks=tasks, seed=seeds)
def test_every_problem_is_valid_and_feasible(tmp_path_factory, name, n_robots, n_tasks, seed) -> None:
    folder = tmp_path_factory.mktemp("problems")
    family = FAMILIES[name]
    d = family.make(n_robots, n_tasks, seed, folder)
    assert (len(d.robots), len(d.tasks), d.name) == (n_robots, n_tasks, family.problem_name(n_robots, n_tasks, seed))
    assert all(d.map.is_free(p) for p in points(d))
    assert nx.is_directed_acyclic_graph(d.network)
    assert unmeetable(d) == []
    assert all(any(v > 0 for v in t.requires.values()) for t in d.tasks), "a task that needs nothing"
    assert_reachable(d)
    path = folder / family.files(n_robots, n_tasks, seed)[0]
    save_scenario(d, path)
    assert load_scenario(path) == d


@SETTINGS
@given(n_robots=robots, n_tasks=tasks, seed=seeds)
def test_a_rare_task_takes_one_robot_of_each_type_of_its_mix_and_only_they_have_its_traits(
        n_robots, n_tasks, seed) -> None:
    d = FAMILIES["rare"].make(n_robots, n_tasks, seed)
    rare = [t for t in d.tasks if any(u in t.requires for u in ("weld", "scan", "lift"))]
    assert len(rare) >= round(0.45 * n_tasks) > 0
    for t in rare:
        holders = {u: [k for k, rt in d.robot_types.items() if rt.traits.get(u, 0) > 0] for u in t.requires}
        assert all(len(h) == 1 for h in holders.values()), (t.name, holders)  # one type has each trait
        mix = {h[0] for h in holders.values()}
        assert len(mix) >= 2 and mix <= set(RARE)
    per_type = {k: sum(r.type == k for r in d.robots) for k in RARE}
    assert set(per_type.values()) == {1 if n_robots < 10 else 2}


@SETTINGS
@given(n_robots=robots, n_tasks=tasks, seed=seeds)
def test_chains_are_deep_and_the_dag_is_wide(n_robots, n_tasks, seed) -> None:
    chains = FAMILIES["chains"].make(n_robots, n_tasks, seed)
    k = max(1, round(math.sqrt(n_tasks / 3)))
    assert nx.number_weakly_connected_components(chains.network) == k
    assert len(nx.dag_longest_path(chains.network)) == math.ceil(n_tasks / k)
    assert all(chains.network.in_degree(t) <= 1 and chains.network.out_degree(t) <= 1 for t in chains.network)
    dag = FAMILIES["dag"].make(n_robots, n_tasks, seed)
    depth = len(nx.dag_longest_path(dag.network))
    assert depth == (3 if n_tasks < 12 else 4)
    sources = [t for t in dag.network if dag.network.in_degree(t) == 0]
    assert len(sources) == math.ceil(n_tasks / depth)  # the first layer, all of it free to start
    assert any(dag.network.in_degree(t) >= 2 for t in dag.network) or n_tasks < 12


@SETTINGS
@given(n_robots=robots, n_tasks=tasks, seed=seeds)
def test_districts_are_clusters_far_apart(n_robots, n_tasks, seed) -> None:
    from scipy.cluster.hierarchy import fcluster, linkage

    d = FAMILIES["districts"].make(n_robots, n_tasks, seed)
    origins = np.array([t.origin for t in d.tasks])
    # within a district two tasks are at most 850 m apart (its diagonal), between two 1 km at least
    clusters = fcluster(linkage(origins, "single"), t=900.0, criterion="distance")
    assert len(set(clusters)) == min(6, max(2, round(n_tasks / 6)))
    for t, c in zip(d.tasks, clusters, strict=True):  # a task's name starts with its district's letter
        assert all(u.name[0] == t.name[0] for u, cu in zip(d.tasks, clusters, strict=True) if cu == c)


@SETTINGS
@given(n_robots=robots, n_tasks=tasks, seed=seeds)
def test_a_speed_mix_spans_a_factor_of_ten_with_a_drone(n_robots, n_tasks, seed) -> None:
    d = FAMILIES["speeds"].make(n_robots, n_tasks, seed)
    assert max(d.phi) / min(d.phi) >= 10
    assert any(d.robot_types[r.type].aerial for r in d.robots)


def test_the_sar_family_is_the_generator_the_tests_and_benchmarks_have_always_used(tmp_path) -> None:
    assert FAMILIES["sar"].function is sar_problem
    assert FAMILIES["sar"].make(10, 20, 4) == sar_problem(10, 20, 4)


def test_the_grid_family_writes_its_map_beside_the_scenario(tmp_path, monkeypatch) -> None:
    family = FAMILIES["grid"]
    d = family.make(4, 7, 0, tmp_path)
    scenario, map_yaml, image = family.files(4, 7, 0)
    assert (scenario, map_yaml, image) == ("grid-4x7-seed0.yaml", "maps/grid-4x7-seed0.yaml",
                                           "maps/grid-4x7-seed0.pgm")
    assert d.map.kind == "grid" and d.map.grid == map_yaml
    assert (tmp_path / image).read_bytes().startswith(b"P5\n")
    save_scenario(d, tmp_path / scenario)
    assert "grid: maps/grid-4x7-seed0.yaml" in (tmp_path / scenario).read_text()
    elsewhere = tmp_path / "other"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    assert load_scenario(tmp_path / scenario) == d  # read from its own folder, wherever the reader stands
    grid = d.map.occupancy
    assert grid is not None and grid.occupied.mean() > 0.02  # walls, not an empty hall
