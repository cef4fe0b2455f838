"""Problem families: generated domains that stress different things, for benchmarks.

Each family is a function ``(n_robots, n_tasks, seed) -> Domain`` (the grid family also
takes the folder its map files go in), listed in ``FAMILIES`` with a one-line summary.
Every problem it makes is valid and feasible: every point in free space and reachable,
the task network a DAG, and every task coverable by the whole team. The same arguments
give the same domain, and a scenario saved from it the same bytes. See docs/generate.md.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from cemrs_core.base.errors import CemrsError
from cemrs_core.model.domain import Domain
from cemrs_core.scenarios.families.districts import district_problem
from cemrs_core.scenarios.families.gridmaps import grid_problem, map_files
from cemrs_core.scenarios.families.precedence import chain_problem, dag_problem
from cemrs_core.scenarios.families.rare import rare_trait_problem
from cemrs_core.scenarios.families.speeds import speed_mix_problem
from cemrs_core.scenarios.generate import sar_problem

__all__ = ["FAMILIES", "ProblemFamily", "chain_problem", "dag_problem", "district_problem", "grid_problem",
           "problem_family", "rare_trait_problem", "sar_problem", "speed_mix_problem"]


@dataclass(frozen=True)
class ProblemFamily:
    """One family: its ``name`` (``cemrs generate NAME``), a one-line ``summary``, the
    ``function`` that makes a problem, the smallest sizes it makes, and whether it writes
    map files beside the scenario (``maps``)."""

    name: str
    summary: str
    function: Callable[..., Domain]
    min_robots: int = 3
    min_tasks: int = 1
    maps: bool = False

    def problem_name(self, n_robots: int, n_tasks: int, seed: int) -> str:
        """The domain's name, and its file's stem: ``FAMILY-RxT-seedS``."""
        return f"{self.name}-{n_robots}x{n_tasks}-seed{seed}"

    def files(self, n_robots: int, n_tasks: int, seed: int, suffix: str = ".yaml") -> list[str]:
        """Every file a problem takes in its folder: the scenario first, then any map files."""
        stem = self.problem_name(n_robots, n_tasks, seed)
        return [stem + suffix, *(map_files(stem) if self.maps else [])]

    def check_size(self, n_robots: int, n_tasks: int) -> None:
        """A size below the family's smallest is a ``CemrsError`` naming it."""
        for what, n, least in (("robots", n_robots, self.min_robots), ("tasks", n_tasks, self.min_tasks)):
            if n < least:
                raise CemrsError(f"{self.name}: needs {least} {what} at least, got {n}")

    def make(self, n_robots: int, n_tasks: int, seed: int, folder: str | Path | None = None) -> Domain:
        """The problem of this size and seed (``check_size`` first); a family with ``maps``
        writes them in ``folder``."""
        self.check_size(n_robots, n_tasks)
        if self.maps:
            if folder is None:
                raise ValueError(f"{self.name}: give the folder its map files go in")
            return self.function(n_robots, n_tasks, seed, folder)
        return self.function(n_robots, n_tasks, seed)


FAMILIES: dict[str, ProblemFamily] = {f.name: f for f in (
    ProblemFamily("sar", "the paper's search-and-rescue town, scaled: debris, camps, rescues after camps, bombs",
                  sar_problem),
    ProblemFamily("districts", "tasks clustered in 2-6 districts far apart, the fleet at a depot in the middle",
                  district_problem),
    ProblemFamily("chains", "deep precedence: a few long chains, each task after the one before",
                  chain_problem, min_tasks=2),
    ProblemFamily("dag", "deep precedence: a wide layered network, each task after one to three of the layer before",
                  dag_problem, min_tasks=3),
    ProblemFamily("rare", "rare traits: tasks only one mix of robot types can cover, one or two robots of each",
                  rare_trait_problem, min_robots=4),
    ProblemFamily("speeds", "speed-diverse fleet, 1.5 to 15 m/s (aerial drones): strong robots slow, fast ones weak",
                  speed_mix_problem),
    ProblemFamily("grid", "an occupancy-grid floor plan of rooms and doors (PGM + map_server YAML), indoor robots",
                  grid_problem, maps=True),
)}
"""The families by name, in the order ``cemrs generate --list`` shows them."""


def problem_family(name: str) -> ProblemFamily:
    """The family called ``name``; an unknown name is a ``CemrsError`` listing the families."""
    try:
        return FAMILIES[name]
    except KeyError:
        raise CemrsError(f"unknown problem family '{name}'; families: {', '.join(FAMILIES)}") from None
