"""The agent's view, computed straight from the world grid: MiniGrid's observation image,
cell for cell, without building, rotating and masking sub-grids of objects.

Holds:
    GridCodes -- the grid's cells encoded once (walls around it), a cell encoded again when
        a step changes it.
    view_image -- the (view, view, 3) uint8 image MiniGrid's ``gen_obs`` gives: the cells in
        front of the agent (walls beyond the map), occluded as ``Grid.process_vis`` does,
        the carried object at the agent's cell.

Why: MiniGrid slices the grid, rotates it ``direction + 1`` times and encodes it, a few
hundred Python object moves per step; at training rates that was the largest part of a
step. Here the view is one gather from the encoded grid, and the occlusion, which depends
on which of the view's cells cannot be seen behind, is looked up by that pattern (a house
shows the agent a few hundred). tests/simulator/test_observation.py checks the two agree on
every step of random rollouts, the shield's undo included.
"""

from __future__ import annotations

import numpy as np
from minigrid.core.constants import DIR_TO_VEC, OBJECT_TO_IDX
from minigrid.core.world_object import Wall

__all__ = ["GridCodes", "view_image"]

_WALL = Wall().encode()
_EMPTY = (OBJECT_TO_IDX["empty"], 0, 0)
#: occlusion patterns kept per view size before the table starts again
_MAX_PATTERNS = 100_000


class GridCodes:
    """``grid``'s cells encoded, ``codes[x + pad, y + pad]``, and whether each cannot be
    seen behind; ``pad`` cells of wall around the map, so a view never leaves the arrays.
    A step that changes a cell (a manipulation, an undo) calls :meth:`update` on it."""

    def __init__(self, grid, pad: int) -> None:
        self.grid, self.pad = grid, pad
        shape = (grid.width + 2 * pad, grid.height + 2 * pad)
        self.codes = np.empty((*shape, 3), dtype=np.uint8)
        self.codes[...] = _WALL
        self.opaque = np.ones(shape, dtype=bool)
        for y in range(grid.height):
            for x in range(grid.width):
                self.update(x, y)

    def update(self, x: int, y: int) -> None:
        cell = self.grid.grid[y * self.grid.width + x]
        self.codes[x + self.pad, y + self.pad] = _EMPTY if cell is None else cell.encode()
        self.opaque[x + self.pad, y + self.pad] = cell is not None and not cell.see_behind()


def _offsets(size: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per direction: the world offsets (dx, dy) of view cell [i, j] (column i left to
    right, row j far to near), the agent at view cell (size // 2, size - 1)."""
    half = size // 2
    i, j = np.meshgrid(np.arange(size), np.arange(size), indexing="ij")
    table = []
    for vector in DIR_TO_VEC:
        fx, fy = (int(v) for v in vector)
        rx, ry = -fy, fx  # the agent's right
        table.append((fx * (size - 1 - j) + rx * (i - half), fy * (size - 1 - j) + ry * (i - half)))
    return table


_OFFSETS: dict[int, list[tuple[np.ndarray, np.ndarray]]] = {}
_HIDDEN: dict[int, dict[bytes, np.ndarray]] = {}


def view_image(env, codes: GridCodes | None = None) -> np.ndarray:
    """``env.gen_obs()["image"]`` as MiniGrid computes it (``see_through_walls`` False);
    ``codes``: the env's grid encoded (built here when not given)."""
    size = env.agent_view_size
    offsets = _OFFSETS.get(size)
    if offsets is None:
        offsets = _OFFSETS[size] = _offsets(size)
        _HIDDEN[size] = {}
    if codes is None or codes.pad < size:
        codes = GridCodes(env.grid, size)
    dx, dy = offsets[env.agent_dir]
    column = codes.opaque.shape[1]
    at = (int(env.agent_pos[0]) + codes.pad) * column + int(env.agent_pos[1]) + codes.pad
    cells = dx * column + dy + at  # flat indices into the (x, y) arrays
    image = codes.codes.reshape(-1, 3)[cells]
    opaque = codes.opaque.reshape(-1)[cells]
    patterns = _HIDDEN[size]
    key = opaque.tobytes()
    hidden = patterns.get(key)
    if hidden is None:
        if len(patterns) >= _MAX_PATTERNS:
            patterns.clear()
        hidden = patterns[key] = ~np.array(_visible(opaque.tolist(), size, size // 2))
    image[hidden] = 0
    carried = env.carrying
    image[size // 2, size - 1] = _EMPTY if carried is None else carried.encode()
    return image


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
