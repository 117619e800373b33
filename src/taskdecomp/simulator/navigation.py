"""Reachability and shortest navigation: one rule for where the agent may walk, over a
SceneEnv's current grid or over a scene file's layout, with which doors it crosses a
parameter.

Holds:
    Doors -- which doors a walk crosses: the open ones (the grid as it is now) or any (a
        closed or locked one is opened on the way).
    walkable -- the rule: whether the agent may stand on a cell of an env (empty floor or a
        door it crosses; a thing on the floor blocks) or of a scene (no wall, no furniture;
        things move, so none blocks).
    neighbours -- the four cells beside a cell (:mod:`taskdecomp.scene.geometry`'s).
    distances -- breadth-first over the walkable cells: cell -> the fewest steps from the
        nearest of some start cells.
    path_to_face -- the fewest left/right/forward actions that leave the agent facing a cell
        (the grid as it is now, open doors only).
    distances_to_face -- for every cell of a scene, the fewest forward moves to a cell next
        to a target (any door, things not in the way): the navigation shaping's distance.
    actions_to_face -- the same counted in turns and forward moves, per pose: verify's bound.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Collection, Iterable
from enum import Enum

from minigrid.core.constants import DIR_TO_VEC
from minigrid.core.world_object import Door

from taskdecomp.scene.geometry import as_cell, neighbours
from taskdecomp.scene.model import Cell, Scene
from taskdecomp.simulator.env import HomeActions, SceneEnv

__all__ = [
    "Doors",
    "actions_to_face",
    "distances",
    "distances_to_face",
    "neighbours",
    "path_to_face",
    "walkable",
]


class Doors(Enum):
    """Which doors a walk crosses."""

    #: the open ones only: the grid as it is now (the walk to a target, the route observed)
    OPEN = "open"
    #: closed and locked ones too, opened on the way: where the agent can still get to (the
    #: keep-paths rule), or a field that holds for every episode (the navigation potential)
    ANY = "any"


def walkable(
    world: SceneEnv | Scene, doors: Doors = Doors.OPEN, avoid: Collection[Cell] = ()
) -> Callable[[Cell], bool]:
    """The rule of where the agent may stand, as a test of a cell: inside ``world``, not in
    ``avoid``, and, in an env, empty floor or a door that ``doors`` crosses, read from the
    grid at each call (a thing on the floor, a holder, a wall block); in a scene, neither
    wall nor furniture, with its doors' states as the file gives them (the things move,
    so none blocks: what is walkable in every episode).

    >>> from taskdecomp.scene import load_scene
    >>> scene = load_scene("hard")  # its door, at (4, 4), locked
    >>> walkable(scene)((4, 4)), walkable(scene, Doors.ANY)((4, 4))
    (False, True)
    """
    width, height, avoid = world.width, world.height, frozenset(avoid)
    if isinstance(world, Scene):
        blocked = {*avoid, *world.walls, *(c for obj in world.holders for c in obj.covers)}
        if doors is Doors.OPEN:
            blocked |= {obj.cell for obj in world.door_objects if obj.state != "open"}
        return lambda cell: 0 <= cell[0] < width and 0 <= cell[1] < height and cell not in blocked
    grid = world.grid

    def free(cell: Cell) -> bool:
        x, y = cell
        if not (0 <= x < width and 0 <= y < height) or cell in avoid:
            return False
        content = grid.get(x, y)
        return (
            content is None
            or content.can_overlap()
            or (doors is Doors.ANY and isinstance(content, Door))
        )

    return free


def distances(
    world: SceneEnv | Scene,
    starts: Iterable[Cell],
    doors: Doors = Doors.OPEN,
    avoid: Collection[Cell] = (),
) -> dict[Cell, int]:
    """Breadth-first over the cells :func:`walkable` (with ``doors`` and ``avoid``): cell ->
    the fewest steps to it from the nearest of ``starts`` that may be walked on, the cells
    out of reach absent.

    >>> from taskdecomp.scene import load_scene
    >>> scene = load_scene("hard")
    >>> len(distances(scene, [(1, 1)])), len(distances(scene, [(1, 1)], Doors.ANY))
    (14, 19)
    """
    free = walkable(world, doors, avoid)
    field = dict.fromkeys((as_cell(start) for start in starts if free(as_cell(start))), 0)
    frontier = deque(field)
    while frontier:
        cell = frontier.popleft()
        for nxt in neighbours(cell):
            if nxt not in field and free(nxt):
                field[nxt] = field[cell] + 1
                frontier.append(nxt)
    return field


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
    one of them. None if no walkable path exists (:func:`walkable`: the grid as it is now,
    open doors only). ``allowed`` limits the cells the agent may cross."""
    free = walkable(env)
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
        if free(ahead) and (allowed is None or ahead in allowed):
            moves.append(((ahead, direction), HomeActions.forward))
        for nxt, action in moves:
            if nxt not in parent:
                parent[nxt] = (pose, action)
                frontier.append(nxt)
    return None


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
    return distances(scene, (side for cell in piece for side in neighbours(cell)), Doors.ANY, piece)


def actions_to_face(scene: Scene, target: Cell) -> dict[tuple[Cell, int], int]:
    """Breadth-first back from the poses facing ``target``: (cell, direction) -> the fewest
    moves (turns and forward moves) from that pose to one facing ``target``, with what
    blocks and what does not as in :func:`distances_to_face`, so never more than the moves
    in any episode. Directions are MiniGrid's (0 east, 1 south, 2 west, 3 north)."""
    free = walkable(scene, Doors.ANY, _piece(scene, target))
    field: dict[tuple[Cell, int], int] = {}
    for x, y in sorted(_piece(scene, target)):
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
