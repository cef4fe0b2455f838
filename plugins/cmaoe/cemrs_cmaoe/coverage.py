"""Coverage with the domain's Q and Y* alone (no planner): the cheap test of a candidate.

Coverage is the core's rule (``covers``: a non-empty coalition whose traits add up to
every requirement, within ``EPS``). Coverage is necessary for feasibility, so a
candidate allocation with an uncovered task is discarded without scheduling it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from itertools import combinations

import numpy as np

from cemrs_core.plugin import Domain, covers


class Coverage:
    """Coverage tests for one domain, with a count of the coalitions examined."""

    def __init__(self, domain: Domain, tick: Callable[[], None] | None = None) -> None:
        self.domain = domain
        # plain floats: ``covers`` loops over a few traits, and numpy's scalars are slow there
        self._q: list[list[float]] = np.asarray(domain.Q, dtype=float).tolist()
        self._y: list[list[float]] = np.asarray(domain.Y, dtype=float).tolist()
        self.examined = 0  # coalitions whose coverage was tested
        self._tick = tick  # called every 1024 tests: the time limit holds in a long enumeration

    def covers(self, task: int, robots: Sequence[int]) -> bool:
        self.examined += 1
        if self._tick is not None and not self.examined % 1024:
            self._tick()
        return covers(self._q, self._y[task], robots)

    def uncovered(self, matrix: np.ndarray) -> list[int]:
        """Indices of the tasks the allocation matrix leaves uncovered, in domain order."""
        return [m for m in range(len(self.domain.tasks))
                if not self.covers(m, [int(n) for n in np.flatnonzero(matrix[m])])]

    def irredundant_additions(
        self, task: int, base: Sequence[int], allowed: Sequence[int], size: int
    ) -> Iterator[tuple[int, ...]]:
        """Every set X of ``size`` robots from ``allowed`` such that base + X covers the
        task and base + X - {x} does not, for each x in X; in lexicographic order."""
        for extra in combinations(sorted(allowed), size):
            team = [*base, *extra]
            if not self.covers(task, team):
                continue
            if all(not self.covers(task, [n for n in team if n != x]) for x in extra):
                yield extra
