"""The agent's view, computed straight from the world grid: MiniGrid's observation image,
cell for cell, without building, rotating and masking sub-grids of objects.

Holds:
    view_image -- the (view, view, 3) uint8 image MiniGrid's ``gen_obs`` gives: the cells in
        front of the agent (walls beyond the map), occluded as ``Grid.process_vis`` does,
        the carried object at the agent's cell.

Why: MiniGrid slices the grid, rotates it ``direction + 1`` times and encodes it, a few
hundred Python object moves per step; at training rates that was the largest part of a
step. tests/simulator/test_observation.py checks the two agree on every step of random
rollouts.
"""

from __future__ import annotations

import numpy as np
from minigrid.core.constants import DIR_TO_VEC, OBJECT_TO_IDX
from minigrid.core.world_object import Wall

__all__ = ["view_image"]

_OUTSIDE = Wall()
_EMPTY = (OBJECT_TO_IDX["empty"], 0, 0)
_UNSEEN = (0, 0, 0)


def _offsets(size: int) -> dict[int, list[tuple[int, int, int, int]]]:
    """Per direction: (i, j, dx, dy) for each view cell, the world cell being the agent's
    plus (dx, dy); the agent at view cell (size // 2, size - 1), looking up the view."""
    half = size // 2
    table = {}
    for direction, vector in enumerate(DIR_TO_VEC):
        fx, fy = (int(v) for v in vector)
        rx, ry = -fy, fx  # the agent's right
        table[direction] = [
            (i, j, fx * (size - 1 - j) + rx * (i - half), fy * (size - 1 - j) + ry * (i - half))
            for j in range(size)
            for i in range(size)
        ]
    return table


_OFFSETS: dict[int, dict[int, list[tuple[int, int, int, int]]]] = {}


def view_image(env) -> np.ndarray:
    """``env.gen_obs()["image"]`` as MiniGrid computes it (``see_through_walls`` False)."""
    size = env.agent_view_size
    half = size // 2
    offsets = _OFFSETS.get(size)
    if offsets is None:
        offsets = _OFFSETS[size] = _offsets(size)
    ax, ay = env.agent_pos
    grid = env.grid
    width, height, cells = grid.width, grid.height, grid.grid
    # view[i][j]: column i (left to right), row j (far to near); opaque: cannot see behind
    view = [[_OUTSIDE] * size for _ in range(size)]
    opaque = [[True] * size for _ in range(size)]
    for i, j, dx, dy in offsets[env.agent_dir]:
        x, y = ax + dx, ay + dy
        if 0 <= x < width and 0 <= y < height:
            cell = view[i][j] = cells[y * width + x]
            opaque[i][j] = cell is not None and not cell.see_behind()
    seen = _visible(opaque, size, half)
    view[half][size - 1] = env.carrying
    image = [
        [
            (cell.encode() if cell is not None else _EMPTY) if visible else _UNSEEN
            for cell, visible in zip(column, sight, strict=True)
        ]
        for column, sight in zip(view, seen, strict=True)
    ]
    return np.array(image, dtype=np.uint8)


def _visible(opaque: list, size: int, half: int) -> list:
    """``Grid.process_vis`` on the view: light spreads from the agent row by row, stopped
    by cells that cannot be seen behind."""
    mask = [[False] * size for _ in range(size)]
    mask[half][size - 1] = True
    for j in reversed(range(size)):
        for i in range(size - 1):
            if mask[i][j] and not opaque[i][j]:
                mask[i + 1][j] = True
                if j > 0:
                    mask[i + 1][j - 1] = True
                    mask[i][j - 1] = True
        for i in reversed(range(1, size)):
            if mask[i][j] and not opaque[i][j]:
                mask[i - 1][j] = True
                if j > 0:
                    mask[i - 1][j - 1] = True
                    mask[i][j - 1] = True
    return mask
