"""What a scene's geometry must allow for any task to be done in it (assumptions A2-A4).

Holds:
    rooms_disconnected -- where a room's free cells fall apart (supports and containers are
        obstacles), or None.
    door_blocked -- a door whose cell in front, on either side, holds a support or container,
        or None.
    blocked_door_names -- the names of all such doors (the loader leaves them out of the
        text game's exits: no agent passes them).
    rooms_cut_off -- a room no agent reaches from the start through the doors it can pass
        (assumption A4: the rooms are connected through their doors), or None.
    require_structure -- raise StructureError with A2/A3's and A4's problems, for the commands
        that plan, train or make a reward env (verify reports them as A2/A3 and A4).
    StructureError -- a scene no agent can act in as it is drawn.

A door with furniture in front of it (a bed pushed against it) is a wall for the agent, not a
fault of the scene: A4 asks that the rooms be connected through their doors, and a room still
reached through another door is; the planners never plan through the blocked one.
"""

from __future__ import annotations

from taskdecomp.errors import TaskdecompError
from taskdecomp.scene.geometry import STEPS, components
from taskdecomp.scene.model import DIRECTIONS, Cell, Door, Scene

__all__ = [
    "StructureError",
    "blocked_door_names",
    "door_blocked",
    "require_structure",
    "rooms_cut_off",
    "rooms_disconnected",
]


class StructureError(TaskdecompError):
    """A room cut in two by furniture, or a door blocked by it."""


def _obstacles(scene: Scene) -> dict[Cell, str]:
    """Cells no agent stands on, whatever is moved: supports and containers."""
    return {cell: o.name for o in scene.holders for cell in o.covers}


def rooms_disconnected(scene: Scene) -> str | None:
    obstacles = _obstacles(scene)
    for room in scene.rooms:
        parts = components(set(room.cells) - set(obstacles))
        if len(parts) > 1:
            shown = "; ".join(str(sorted(p)[:4]) + ("..." if len(p) > 4 else "") for p in parts)
            return f"the {room.name}'s free cells fall apart into {len(parts)} parts: {shown}"
    return None


def _blocking(door: Door, obstacles: dict[Cell, str]) -> tuple[str, Cell] | None:
    """(room, cell) of a side of the door whose cell in front holds furniture, or None."""
    for room, side in zip(door.rooms, door.sides, strict=True):
        # the door is on `side` of `room`, so the room's cell is the other way
        dx, dy = STEPS[DIRECTIONS[(DIRECTIONS.index(side) + 2) % 4]]
        cell = (door.cell[0] + dx, door.cell[1] + dy)
        if cell in obstacles:
            return room, cell
    return None


def blocked_door_names(doors: tuple[Door, ...], obstacles: dict[Cell, str]) -> frozenset[str]:
    """The doors with a support or container in front of them, on either side."""
    return frozenset(d.name for d in doors if _blocking(d, obstacles) is not None)


def door_blocked(scene: Scene) -> str | None:
    obstacles = _obstacles(scene)
    for door in scene.doors:
        found = _blocking(door, obstacles)
        if found is not None:
            room, cell = found
            return (
                f"door '{door.name}' at {door.cell}: the {room}'s cell {cell} in front of it "
                f"holds the {obstacles[cell]}"
            )
    return None


def rooms_cut_off(scene: Scene) -> str | None:
    """A4: every room reached from the agent's through the doors an agent can pass."""
    blocked = blocked_door_names(scene.doors, _obstacles(scene))
    start = scene.room_of(scene.agent_cell)
    reached = {start}
    frontier = [start]
    while frontier:
        room = frontier.pop()
        for door in scene.doors:
            if door.name not in blocked and room in door.rooms:
                other = door.rooms[1 - door.rooms.index(room)]
                if other not in reached:
                    reached.add(other)
                    frontier.append(other)
    missing = [r.name for r in scene.rooms if r.name not in reached]
    if not missing:
        return None
    why = door_blocked(scene)
    return f"the {', '.join(missing)} cannot be entered: " + (why or "no door leads there")


def require_structure(scene: Scene) -> None:
    """Raise StructureError when furniture cuts a room in two or blocks a door."""
    problems = [p for p in (rooms_disconnected(scene), rooms_cut_off(scene)) if p]
    if problems:
        raise StructureError(
            f"{scene.label}: {'; '.join(problems)}: no agent could get past it. Move the "
            "support or container on the map (taskdecomp verify shows the checks)"
        )
