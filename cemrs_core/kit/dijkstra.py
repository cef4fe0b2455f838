"""Shortest paths of a small graph without scipy (the visibility graph of a town map)."""

from __future__ import annotations

import numpy as np


def all_pairs(n: int, i: np.ndarray, j: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """All-pairs shortest paths of a small undirected graph, as scipy's ``shortest_path``
    gives them (lengths summed edge by edge from the source; predecessors, -9999 for none),
    without scipy: importing it costs a 4x7 plan more than these searches take.

    Dijkstra from every source at once: each step settles, for every source, its nearest
    vertex not settled yet (ties to the lower index, as a heap of (distance, vertex) pops
    them) and relaxes that vertex's edges, so every length is the same sum, in the same
    order, as one search per source gives; n numpy steps instead of n heap searches."""
    weight = np.full((n, n), np.inf)
    weight[i, j] = w
    weight[j, i] = w
    dist = np.full((n, n), np.inf)
    np.fill_diagonal(dist, 0.0)
    pred = np.full((n, n), -9999, dtype=np.int32)
    todo = dist.copy()  # each source's distances to the vertices it has not settled
    rows = np.arange(n)
    for _ in range(n):
        u = todo.argmin(axis=1)
        du = todo[rows, u]
        if not (du < np.inf).any():  # every source has settled all it can reach
            break
        todo[rows, u] = np.inf
        reach = du[:, None] + weight[u]  # a source that is done has du = inf: it changes nothing
        better = reach < dist
        np.copyto(dist, reach, where=better)
        np.copyto(todo, reach, where=better)
        np.copyto(pred, np.broadcast_to(u[:, None].astype(np.int32), pred.shape), where=better)
    return dist, pred
