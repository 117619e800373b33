"""The simulator's DFA state (the paper's Definition 3) as a plain hashable value.

Holds:
    ObjectState -- one object: cell, kind, open/closed/locked, carried, what it is in or on.
    ObjectView -- status, carried and holder alone, which is what the sub-task rules read.
    SimState -- the agent's cell, direction, room and load, and every object's ObjectState.

The room of every cell is static and lives on the scene (``Scene.room_of``); each state also
carries the room of the agent and of each object, which the abstraction's facts need.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

from taskdecomp.scene.model import Cell

__all__ = ["ObjectState", "ObjectView", "SimState"]


class ObjectView(NamedTuple):
    """The part of an object's state the sub-task rules read."""

    status: str | None
    carried: bool
    holder: str | None


@dataclass(frozen=True)
class ObjectState:
    """o_i = (cell, carried, kind, status) of Definition 3, with its holder and room.

    Attributes:
        name: the object's scene name.
        kind: movable, key, container, support or door.
        cell: where it is; a carried object is at the agent's cell, a held one at its holder's.
        room: the room of that cell (None in a doorway or for a door).
        status: "open", "closed" or "locked" for doors and containers, else None.
        carried: whether the agent holds it.
        holder: the container or support it is in or on, else None.
    """

    name: str
    kind: str
    cell: Cell
    room: str | None
    status: str | None = None
    carried: bool = False
    holder: str | None = None


@dataclass(frozen=True)
class SimState:
    """x = (agent cell, agent direction, carried object, o_1..o_k)."""

    agent_cell: Cell
    agent_direction: int
    agent_room: str | None
    carrying: str | None
    objects: tuple[ObjectState, ...]

    def object(self, name: str) -> ObjectState:
        """The state of the object called ``name`` (KeyError if none)."""
        for obj in self.objects:
            if obj.name == name:
                return obj
        raise KeyError(name)
