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


def view_image(env) -> np.ndarray:
    """``env.gen_obs()["image"]`` as MiniGrid computes it (``see_through_walls`` False)."""
    size = env.agent_view_size
    half = size // 2
    ax, ay = env.agent_pos
    dx, dy = (int(v) for v in DIR_TO_VEC[env.agent_dir])
    rx, ry = -dy, dx  # the agent's right
    grid = env.grid
    width, height, cells = grid.width, grid.height, grid.grid
    # view[i][j]: column i (left to right), row j (far to near); the agent at (half, size - 1)
    view = [[_OUTSIDE] * size for _ in range(size)]
    for j in range(size):
        ahead = size - 1 - j
        for i in range(size):
            side = i - half
            x, y = ax + dx * ahead + rx * side, ay + dy * ahead + ry * side
            if 0 <= x < width and 0 <= y < height:
                view[i][j] = cells[y * width + x]
    seen = _visible(view, size, half)
    view[half][size - 1] = env.carrying
    image = [
        [
            (cell.encode() if cell is not None else _EMPTY) if seen[i][j] else _UNSEEN
            for j, cell in enumerate(column)
        ]
        for i, column in enumerate(view)
    ]
    return np.array(image, dtype=np.uint8)


def _visible(view: list, size: int, half: int) -> list:
    """``Grid.process_vis`` on the view: light spreads from the agent row by row, stopped
    by cells that cannot be seen behind."""
    mask = [[False] * size for _ in range(size)]
    mask[half][size - 1] = True
    for j in reversed(range(size)):
        for i in range(size - 1):
            if not mask[i][j]:
                continue
            cell = view[i][j]
            if cell is not None and not cell.see_behind():
                continue
            mask[i + 1][j] = True
            if j > 0:
                mask[i + 1][j - 1] = True
                mask[i][j - 1] = True
        for i in reversed(range(1, size)):
            if not mask[i][j]:
                continue
            cell = view[i][j]
            if cell is not None and not cell.see_behind():
                continue
            mask[i - 1][j] = True
            if j > 0:
                mask[i - 1][j - 1] = True
                mask[i][j - 1] = True
    return mask
