"""Shortest navigation in a SceneEnv's current grid.

Holds:
    path_to_face -- the fewest left/right/forward actions that leave the agent facing a cell.
    walkable -- whether the agent may stand on a cell now.
"""

from __future__ import annotations

from collections import deque

from minigrid.core.constants import DIR_TO_VEC

from taskdecomp.scene.model import Cell
from taskdecomp.simulator.env import HomeActions, SceneEnv

__all__ = ["path_to_face", "walkable"]


def walkable(env: SceneEnv, cell: Cell) -> bool:
    x, y = cell
    if not (0 <= x < env.width and 0 <= y < env.height):
        return False
    content = env.grid.get(x, y)
    return content is None or content.can_overlap()


def _ahead(cell: Cell, direction: int) -> Cell:
    dx, dy = DIR_TO_VEC[direction]
    return (cell[0] + int(dx), cell[1] + int(dy))


def path_to_face(
    env: SceneEnv, target: Cell, allowed: set[Cell] | None = None
) -> list[HomeActions] | None:
    """Breadth-first over (cell, direction): actions to end facing ``target``; None if no
    walkable path exists. ``allowed`` limits the cells the agent may cross."""
    start = (tuple(int(v) for v in env.agent_pos), int(env.agent_dir))
    parent: dict[tuple[Cell, int], tuple[tuple[Cell, int], HomeActions] | None] = {start: None}
    frontier = deque([start])
    while frontier:
        pose = frontier.popleft()
        cell, direction = pose
        if _ahead(cell, direction) == tuple(target):
            actions = []
            while parent[pose] is not None:
                pose, action = parent[pose]
                actions.append(action)
            return actions[::-1]
        moves = [
            ((cell, (direction - 1) % 4), HomeActions.left),
            ((cell, (direction + 1) % 4), HomeActions.right),
        ]
        ahead = _ahead(cell, direction)
        if walkable(env, ahead) and (allowed is None or ahead in allowed):
            moves.append(((ahead, direction), HomeActions.forward))
        for nxt, action in moves:
            if nxt not in parent:
                parent[nxt] = (pose, action)
                frontier.append(nxt)
    return None
