"""Grid geometry shared by the loader, the abstraction and verify.

Holds:
    STEPS -- compass direction -> (dx, dy), x to the right and y down.
    OPPOSITE -- each direction's opposite.
    components -- a set of cells split into its 4-connected parts, in reading order.
    as_cell -- a position (a tuple, a numpy array: MiniGrid's agent_pos) as a Cell of ints.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from taskdecomp.scene.model import Cell

__all__ = ["OPPOSITE", "STEPS", "as_cell", "components"]

STEPS = {"east": (1, 0), "south": (0, 1), "west": (-1, 0), "north": (0, -1)}
OPPOSITE = {"east": "west", "west": "east", "north": "south", "south": "north"}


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
            x, y = frontier.pop()
            for dx, dy in STEPS.values():
                nxt = (x + dx, y + dy)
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
