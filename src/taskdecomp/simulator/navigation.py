"""Shortest navigation in a SceneEnv's current grid.

Holds:
    path_to_face -- the fewest left/right/forward actions that leave the agent facing a cell.
    walkable -- whether the agent may stand on a cell now.
    distances_to_face -- for every cell of a scene, the fewest forward moves to a cell next
        to a target (doors counted open, movables not in the way): the navigation shaping's
        distance.
"""

from __future__ import annotations

from collections import deque

from minigrid.core.constants import DIR_TO_VEC

from taskdecomp.scene.geometry import STEPS, as_cell
from taskdecomp.scene.model import Cell, Scene
from taskdecomp.simulator.env import HomeActions, SceneEnv

__all__ = ["actions_to_face", "distances_to_face", "path_to_face", "walkable"]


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
    env: SceneEnv,
    target: Cell | frozenset[Cell] | set[Cell],
    allowed: set[Cell] | frozenset[Cell] | None = None,
    into: bool = False,
) -> list[HomeActions] | None:
    """Breadth-first over (cell, direction): actions to end facing ``target`` (a cell, or
    any cell of a set: a piece of furniture over several); with ``into``, to end standing on
    one of them. None if no walkable path exists. ``allowed`` limits the cells the agent may
    cross."""
    targets = {tuple(target)} if isinstance(target, tuple) else set(target)
    start = (as_cell(env.agent_pos), int(env.agent_dir))
    parent: dict[tuple[Cell, int], tuple[tuple[Cell, int], HomeActions] | None] = {start: None}
    frontier = deque([start])
    while frontier:
        pose = frontier.popleft()
        cell, direction = pose
        if (cell if into else _ahead(cell, direction)) in targets:
            actions = []
            while (step := parent[pose]) is not None:
                pose, action = step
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


def _furniture(scene: Scene) -> set[Cell]:
    return {cell for obj in scene.holders for cell in obj.covers}


def _piece(scene: Scene, target: Cell) -> list[Cell]:
    """The cells to face for ``target``: every cell of the piece of furniture it is a cell
    of (facing any one of them is facing the piece), else the cell alone."""
    target = (int(target[0]), int(target[1]))
    for obj in scene.holders:
        if target in obj.covers:
            return list(obj.covers)
    return [target]


def distances_to_face(scene: Scene, target: Cell) -> dict[Cell, int]:
    """Breadth-first from the cells next to ``target`` (every cell of its piece, for a piece
    of furniture drawn over several): cell -> the fewest forward moves from
    it to a cell from which the agent can face ``target`` (turns not counted). Walls,
    containers and supports block; doors are crossed whatever their state and movables are
    ignored, so the field depends on the scene alone and holds for every episode. A cell
    that cannot reach ``target``, and ``target`` itself, are absent.

    >>> from taskdecomp.scene import load_scene
    >>> scene = load_scene("medium")
    >>> field = distances_to_face(scene, scene.object("fridge").cell)
    >>> field[(4, 2)], field[(1, 1)]
    (0, 6)
    """
    piece = _piece(scene, target)
    blocked = {*piece, *scene.walls} | _furniture(scene)

    def open_neighbours(cell: Cell):
        for dx, dy in STEPS.values():
            nxt = (cell[0] + dx, cell[1] + dy)
            if 0 <= nxt[0] < scene.width and 0 <= nxt[1] < scene.height and nxt not in blocked:
                yield nxt

    field = dict.fromkeys((n for cell in sorted(piece) for n in open_neighbours(cell)), 0)
    frontier = deque(field)
    while frontier:
        cell = frontier.popleft()
        for nxt in open_neighbours(cell):
            if nxt not in field:
                field[nxt] = field[cell] + 1
                frontier.append(nxt)
    return field


def actions_to_face(scene: Scene, target: Cell) -> dict[tuple[Cell, int], int]:
    """Breadth-first back from the poses facing ``target``: (cell, direction) -> the fewest
    moves (turns and forward moves) from that pose to one facing ``target``, with what
    blocks and what does not as in :func:`distances_to_face`, so never more than the moves
    in any episode. Directions are MiniGrid's (0 east, 1 south, 2 west, 3 north)."""
    piece = _piece(scene, target)
    blocked = {*piece, *scene.walls} | _furniture(scene)

    def free(cell) -> bool:
        return 0 <= cell[0] < scene.width and 0 <= cell[1] < scene.height and cell not in blocked

    field: dict[tuple[Cell, int], int] = {}
    for x, y in sorted(piece):
        for direction, (dx, dy) in enumerate(DIR_TO_VEC):
            cell = (x - int(dx), y - int(dy))
            if free(cell):
                field[(cell, direction)] = 0
    frontier = deque(field)
    while frontier:
        pose = frontier.popleft()
        (x, y), direction = pose
        dx, dy = DIR_TO_VEC[direction]
        behind = (x - int(dx), y - int(dy))
        # the poses one move before: a turn either way, or a forward move from behind
        before = [((x, y), (direction + 1) % 4), ((x, y), (direction - 1) % 4)]
        if free(behind):
            before.append((behind, direction))
        for previous in before:
            if previous not in field:
                field[previous] = field[pose] + 1
                frontier.append(previous)
    return field
