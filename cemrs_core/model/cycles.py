"""Cycles of a precedence network: the domain model refuses one, the precedence rule names one."""

from __future__ import annotations

from collections.abc import Iterable


def _acyclic(pairs: list[tuple[str, str]]) -> bool:
    """Kahn's test: every node can be taken once its predecessors are."""
    indegree: dict[str, int] = {}
    after: dict[str, list[str]] = {}
    for a, b in pairs:
        indegree.setdefault(a, 0)
        indegree[b] = indegree.get(b, 0) + 1
        after.setdefault(a, []).append(b)
    ready = [n for n, k in indegree.items() if k == 0]
    taken = 0
    while ready:
        node = ready.pop()
        taken += 1
        for nxt in after.get(node, ()):
            indegree[nxt] -= 1
            if indegree[nxt] == 0:
                ready.append(nxt)
    return taken == len(indegree)


def find_cycle(edges: Iterable[tuple[str, str]]) -> list[str] | None:
    """The tasks of one cycle among precedence pairs, first task repeated at the end; or None."""
    pairs = list(edges)
    if _acyclic(pairs):  # the common case, without loading networkx (a fast start for the CLI)
        return None
    import networkx as nx

    graph = nx.DiGraph(pairs)
    try:
        cycle = nx.find_cycle(graph)
    except nx.NetworkXNoCycle:
        return None
    return [str(e[0]) for e in cycle] + [str(cycle[0][0])]
