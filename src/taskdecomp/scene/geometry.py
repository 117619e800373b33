"""Grid geometry shared by the loader, the abstraction and verify.

Holds:
    STEPS -- compass direction -> (dx, dy), x to the right and y down.
    OPPOSITE -- each direction's opposite.
    neighbours -- the four cells beside a cell.
    components -- a set of cells split into its 4-connected parts, in reading order.
    as_cell -- a position (a tuple, a numpy array: MiniGrid's agent_pos) as a Cell of ints.
    cheapest -- Dijkstra from one node over a graph given as a function of its edges.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable, Hashable, Iterable
from typing import Any

from taskdecomp.scene.model import Cell

__all__ = ["OPPOSITE", "STEPS", "as_cell", "cheapest", "components", "neighbours"]

STEPS = {"east": (1, 0), "south": (0, 1), "west": (-1, 0), "north": (0, -1)}
OPPOSITE = {"east": "west", "west": "east", "north": "south", "south": "north"}


def neighbours(cell: Cell) -> list[Cell]:
    """The four cells beside ``cell``, in the order of STEPS (some may lie off the grid)."""
    return [(cell[0] + dx, cell[1] + dy) for dx, dy in STEPS.values()]


def components(cells: Iterable[Cell]) -> list[frozenset[Cell]]:
    """The 4-connected parts of ``cells``, ordered by their first cell in reading order.

    >>> components({(1, 1), (2, 1), (4, 1)})
    [frozenset({(1, 1), (2, 1)}), frozenset({(4, 1)})]
    """
    left = set(cells)
    parts = []
    for start in sorted(left, key=lambda c: (c[1], c[0])):
        if start not in left:
            continue
        part, frontier = {start}, [start]
        while frontier:
            for nxt in neighbours(frontier.pop()):
                if nxt in left and nxt not in part:
                    part.add(nxt)
                    frontier.append(nxt)
        left -= part
        parts.append(frozenset(part))
    return parts


def as_cell(position: Any) -> Cell:
    """``(x, y)`` of a position as plain ints."""
    x, y = position
    return (int(x), int(y))


def cheapest(start: Hashable, edges: Callable[[Any], Iterable[tuple[Any, int]]]) -> dict:
    """node -> the least total cost from ``start``, ``edges(node)`` giving (neighbour, cost)
    with costs of 0 or more (the planner's and verify's bounds walk the rooms with it).

    >>> cheapest("a", lambda n: {"a": [("b", 1), ("c", 4)], "b": [("c", 1)], "c": []}[n])
    {'a': 0, 'b': 1, 'c': 2}
    """
    best = {start: 0}
    frontier = [(0, 0, start)]
    order = 0  # ties in the queue go by insertion, so nodes need not be comparable
    while frontier:
        cost, _, node = heapq.heappop(frontier)
        if cost > best[node]:
            continue
        for other, step in edges(node):
            if cost + step < best.get(other, cost + step + 1):
                best[other] = cost + step
                order += 1
                heapq.heappush(frontier, (cost + step, order, other))
    return best
