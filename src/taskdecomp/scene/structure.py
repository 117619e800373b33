"""What a scene's geometry must allow for any task to be done in it (assumptions A2-A4).

Holds:
    rooms_disconnected -- where a room's free cells fall apart (supports and containers are
        obstacles), or None.
    door_blocked -- a door whose cell in front, on either side, holds a support or container,
        or None.
    require_structure -- raise StructureError with both, for the commands that plan, train or
        make a reward env (verify reports them as A2/A3 and A4).
    StructureError -- a scene no agent can act in as it is drawn.
"""

from __future__ import annotations

from taskdecomp.errors import TaskdecompError
from taskdecomp.scene.geometry import STEPS, components
from taskdecomp.scene.model import DIRECTIONS, Cell, Scene

__all__ = ["StructureError", "door_blocked", "require_structure", "rooms_disconnected"]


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


def door_blocked(scene: Scene) -> str | None:
    obstacles = _obstacles(scene)
    for door in scene.doors:
        for room, side in zip(door.rooms, door.sides, strict=True):
            # the door is on `side` of `room`, so the room's cell is the other way
            dx, dy = STEPS[DIRECTIONS[(DIRECTIONS.index(side) + 2) % 4]]
            cell = (door.cell[0] + dx, door.cell[1] + dy)
            if cell in obstacles:
                return (
                    f"door '{door.name}' at {door.cell}: the {room}'s cell {cell} in front of it "
                    f"holds the {obstacles[cell]}"
                )
    return None


def require_structure(scene: Scene) -> None:
    """Raise StructureError when furniture cuts a room in two or blocks a door."""
    problems = [p for p in (rooms_disconnected(scene), door_blocked(scene)) if p]
    if problems:
        raise StructureError(
            f"{scene.label}: {'; '.join(problems)}: no agent could get past it. Move the "
            "support or container on the map (taskdecomp verify shows the checks)"
        )
