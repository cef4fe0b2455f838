"""Shortest paths of a small graph in plain Python (the visibility graph of a town map)."""

from __future__ import annotations

import heapq
import math

import numpy as np


def all_pairs(n: int, i: np.ndarray, j: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """All-pairs shortest paths of a small undirected graph, as scipy's ``shortest_path``
    gives them (lengths summed edge by edge from the source; predecessors, -9999 for none),
    in plain Python: importing scipy costs a 4x7 plan more than these searches take."""
    adjacent: list[list[tuple[int, float]]] = [[] for _ in range(n)]
    for a, b, c in zip(i.tolist(), j.tolist(), w.tolist(), strict=True):
        adjacent[a].append((b, c))
        adjacent[b].append((a, c))
    dist = np.full((n, n), np.inf)
    pred = np.full((n, n), -9999, dtype=np.int32)
    for source in range(n):
        d, p, done = [math.inf] * n, [-9999] * n, [False] * n
        d[source] = 0.0
        heap = [(0.0, source)]
        while heap:
            du, u = heapq.heappop(heap)
            if done[u]:
                continue
            done[u] = True
            for v, c in adjacent[u]:
                if du + c < d[v]:
                    d[v], p[v] = du + c, u
                    heapq.heappush(heap, (d[v], v))
        dist[source], pred[source] = d, p
    return dist, pred
