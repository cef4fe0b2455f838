"""paths_deadline: an inner block never extends an outer one, so a caller's limit (an
explainer's, or exact's around its hint) holds through a planner that sets its own."""

from __future__ import annotations

import time

import pytest

from cemrs_core.kit.deadline import PathsTimeout, check_deadline, paths_deadline
from cemrs_core.kit.paths import ShortestPaths
from cemrs_core.model.domain import Map


def test_an_inner_deadline_keeps_the_earlier_one_and_the_outer_comes_back() -> None:
    now = time.perf_counter()
    with paths_deadline(now - 1):  # already passed
        with paths_deadline(now + 3600), pytest.raises(PathsTimeout):  # a later one does not lift it
            check_deadline()
        with paths_deadline(None), pytest.raises(PathsTimeout):  # nor does none of its own
            check_deadline()
    with paths_deadline(now + 3600):
        with paths_deadline(now - 1), pytest.raises(PathsTimeout):  # an earlier one holds inside
            check_deadline()
        check_deadline()  # and the outer one is back after it
    check_deadline()  # no deadline at all


def test_a_passed_outer_deadline_stops_the_paths_inside_a_planners_own_block() -> None:
    # a map of its own (the path cache is per process): nothing of it is built yet
    world = Map.model_validate({"bounds": [0, 0, 997, 997], "obstacles": [
        {"rect": [100 + 150 * i, 100 + 150 * j, 50, 50]} for i in range(5) for j in range(5)]})
    with paths_deadline(time.perf_counter() - 1), paths_deadline(time.perf_counter() + 3600), \
            pytest.raises(PathsTimeout):
        ShortestPaths(world).length((10, 10), (990, 990))
    assert ShortestPaths(world).length((10, 10), (990, 990)) > 0  # nothing half-built was kept
