"""Generated scenes, for benchmarks and tests of scale.

Holds:
    row_of_rooms -- n rooms in a row joined by closed doors; the apple in a closed fridge in
        the last room, the table in the first.
"""

from __future__ import annotations

import string

__all__ = ["row_of_rooms"]


def row_of_rooms(rooms: int) -> str:
    """The YAML text of a scene of ``rooms`` 3x3 rooms in a row (1 to 26 rooms)."""
    if not 1 <= rooms <= 26:
        raise ValueError(f"rooms must be 1..26, got {rooms}")
    width = 4 * rooms + 1
    grid = [["#"] * width for _ in range(5)]
    for index in range(rooms):
        for x in range(4 * index + 1, 4 * index + 4):
            for y in range(1, 4):
                grid[y][x] = "."
        if index < rooms - 1:
            grid[2][4 * index + 4] = string.ascii_lowercase[index]
    grid[1][1] = "@"
    grid[3][1] = "T"
    grid[1][4 * rooms - 1] = "F"
    lines = [
        f"name: row{rooms}",
        f"description: {rooms} rooms in a row; the apple is in the fridge of the last room.",
        "map: |",
        *(f"  {''.join(row)}" for row in grid),
        "rooms:",
        *(f"  room {i + 1}: [{4 * i + 2}, 2]" for i in range(rooms)),
        "objects:",
        "  T: {name: table, kind: support}",
        "  F: {name: fridge, kind: container, state: closed}",
        "  apple: {kind: movable, in: fridge}",
        *(
            f"  {string.ascii_lowercase[i]}: {{name: door {i + 1}, kind: door, state: closed}}"
            for i in range(rooms - 1)
        ),
        "agent: {direction: east}",
        "task: {object: apple, support: table, room: room 1}",
    ]
    return "\n".join(lines) + "\n"
