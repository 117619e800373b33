"""The scene: a home as data (the white box of assumption A1).

Holds:
    Cell, Kind, SceneObject, Room, Door, Scene -- immutable values built by the loader.
    DIRECTIONS -- compass names of MiniGrid's four agent directions.

Coordinates are MiniGrid's: x to the right, y down, (0, 0) the top-left wall.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from taskdecomp.scene.kinds import KINDS, Kind

__all__ = [
    "COLORS",
    "DIRECTIONS",
    "KINDS",
    "Cell",
    "Door",
    "Exit",
    "Room",
    "Scene",
    "SceneObject",
    "Zone",
]

Cell = tuple[int, int]

#: MiniGrid's colours, the only ones its observation encodes.
COLORS = ("red", "green", "blue", "purple", "yellow", "grey")
#: MiniGrid's agent directions by index: 0 east (+x), 1 south (+y), 2 west, 3 north.
DIRECTIONS = ("east", "south", "west", "north")


@dataclass(frozen=True)
class SceneObject:
    """One object of the scene as it starts.

    Attributes:
        name: unique name, as the task and the text game call it ("apple").
        kind: a name of :data:`~taskdecomp.scene.kinds.KINDS`.
        color: one of COLORS.
        state: "open", "closed" or "locked" for doors, "open" or "closed" for containers,
            None for the others.
        cell: the map cell it stands on; for an object in or on another, that one's cell.
        letter: its map letter, None for an object placed with ``in:`` or ``on:``.
        holder: the container or support it starts in or on, if any.
        relation: "in" or "on" when it has a holder, else None.
        aliases: other names commands may use ("refrigerator" for the fridge).
        cells: every map cell it covers: furniture drawn over several cells (a sofa ``SS``)
            covers them all; empty for an object in or on another. ``cell`` is the first.
    """

    name: str
    kind: str
    color: str
    state: str | None
    cell: Cell
    letter: str | None = None
    holder: str | None = None
    relation: str | None = None
    aliases: tuple[str, ...] = ()
    cells: tuple[Cell, ...] = ()

    @property
    def covers(self) -> tuple[Cell, ...]:
        """The map cells it stands on (its one cell for most objects)."""
        return self.cells or (self.cell,)

    @property
    def spec(self) -> Kind:
        """What its kind allows (:class:`~taskdecomp.scene.kinds.Kind`)."""
        return KINDS[self.kind]

    @property
    def is_movable(self) -> bool:
        return KINDS[self.kind].movable

    @property
    def is_holder(self) -> bool:
        """A container or a support: something movables go in or on."""
        return KINDS[self.kind].holds is not None


@dataclass(frozen=True)
class Room:
    """A room: a connected set of free cells bounded by walls and doors; ``aliases`` are
    other names commands may use ("lounge")."""

    name: str
    cells: frozenset[Cell]
    aliases: tuple[str, ...] = ()


@dataclass(frozen=True)
class Door:
    """A door and the two rooms it joins, with the side of each room it lies on."""

    name: str
    cell: Cell
    rooms: tuple[str, str]
    #: compass side of rooms[0] and of rooms[1] the door is on, e.g. ("east", "west").
    sides: tuple[str, str]


@dataclass(frozen=True)
class Zone:
    """A place of the text game: a room, or a part of one cut by :mod:`taskdecomp.scene.zones`."""

    name: str
    room: str
    cells: frozenset[Cell]


@dataclass(frozen=True)
class Exit:
    """A way between two zones: a door, or an open passage between zones of one room."""

    zones: tuple[str, str]
    #: the side of zones[0] and of zones[1] it leaves by, e.g. ("east", "west")
    sides: tuple[str, str]
    #: the door's name, or None for an open passage between two zones of one room
    door: str | None


@dataclass(frozen=True)
class Scene:
    """A validated scene. Build one with :func:`taskdecomp.scene.load_scene`."""

    name: str
    description: str
    width: int
    height: int
    map_rows: tuple[str, ...]
    walls: frozenset[Cell]
    rooms: tuple[Room, ...]
    doors: tuple[Door, ...]
    objects: tuple[SceneObject, ...]
    agent_cell: Cell
    #: index into DIRECTIONS, or None for a direction drawn at every reset.
    agent_direction: int | None
    #: the default task as the file wrote it: {"object": .., "support": .., "room": ..}.
    task: dict[str, str] | None = None
    #: every objective of the default task (``task:`` may list up to three), the first is
    #: ``task``; planned together by ``taskdecomp plan``.
    objectives: tuple[dict[str, str], ...] = ()
    source: Path | None = None
    #: the default task with time, an LTLf formula as the file wrote it (checked where used:
    #: :func:`taskdecomp.ltl.scene_spec`), and its line in the file
    spec: str | None = None
    spec_line: int | None = None
    #: the places of the text game: each room whole, or cut into zones (scene.zones)
    zones: tuple[Zone, ...] = ()
    #: the ways between zones: the doors, and the passages between zones of one room
    exits: tuple[Exit, ...] = ()
    #: piece of furniture -> the zone the text game has it in (where it is used from)
    holder_zones: dict[str, str] = field(default_factory=dict, compare=False)
    _room_of_cell: dict[Cell, str] = field(default_factory=dict, repr=False, compare=False)
    _zone_of_cell: dict[Cell, str] = field(default_factory=dict, repr=False, compare=False)
    #: name -> object (the first of a name), built anew for every Scene (dataclasses.replace too)
    _by_name: dict[str, SceneObject] = field(
        default_factory=dict, init=False, repr=False, compare=False
    )

    def __post_init__(self) -> None:
        for obj in self.objects:
            self._by_name.setdefault(obj.name, obj)
        if not self._room_of_cell:
            for room in self.rooms:
                for cell in room.cells:
                    self._room_of_cell[cell] = room.name
        if not self.zones:  # a Scene built by hand: each room one zone, each door an exit
            zones = tuple(Zone(r.name, r.name, r.cells) for r in self.rooms)
            exits = tuple(Exit(d.rooms, d.sides, d.name) for d in self.doors)
            object.__setattr__(self, "zones", zones)
            object.__setattr__(self, "exits", exits)
        if not self._zone_of_cell:
            for zone in self.zones:
                for cell in zone.cells:
                    self._zone_of_cell[cell] = zone.name

    def zone_of(self, cell: Cell | Iterable[Any]) -> str | None:
        """The zone of the text game a cell belongs to (its room's name when the room is
        one zone); None for walls and door cells."""
        x, y = cell
        return self._zone_of_cell.get((int(x), int(y)))

    def zone(self, name: str) -> Zone:
        for zone in self.zones:
            if zone.name == name:
                return zone
        raise KeyError(name)

    def zone_of_object(self, name: str) -> str | None:
        """The zone the text game has a piece of furniture or a thing on the floor in."""
        if name in self.holder_zones:
            return self.holder_zones[name]
        return self.zone_of(self.object(name).cell)

    def room_of(self, cell: Cell | Iterable[Any]) -> str | None:
        """The room a cell (or a position such as MiniGrid's agent_pos) belongs to; None
        for walls and door cells."""
        x, y = cell
        return self._room_of_cell.get((int(x), int(y)))

    def object(self, name: str) -> SceneObject:
        """The object called ``name`` (KeyError if there is none)."""
        return self._by_name[name]

    def objects_of_kind(self, *kinds: str) -> tuple[SceneObject, ...]:
        return tuple(obj for obj in self.objects if obj.kind in kinds)

    @property
    def holders(self) -> tuple[SceneObject, ...]:
        """The containers and supports, in file order."""
        return tuple(obj for obj in self.objects if obj.is_holder)

    @property
    def keys(self) -> tuple[SceneObject, ...]:
        return tuple(obj for obj in self.objects if obj.spec.unlocks)

    @property
    def door_objects(self) -> tuple[SceneObject, ...]:
        return tuple(obj for obj in self.objects if obj.spec.door)

    @property
    def blocked_doors(self) -> tuple[SceneObject, ...]:
        """The doors no exit of the text game goes through: furniture stands in front of
        them (:func:`taskdecomp.scene.structure.blocked_door_names`), so no agent passes."""
        used = {link.door for link in self.exits}
        return tuple(obj for obj in self.door_objects if obj.name not in used)

    def room(self, name: str) -> Room:
        for room in self.rooms:
            if room.name == name:
                return room
        raise KeyError(name)

    def door(self, name: str) -> Door:
        for door in self.doors:
            if door.name == name:
                return door
        raise KeyError(name)

    @property
    def label(self) -> str:
        """How messages name the scene: its file when it has one, else its name."""
        return str(self.source) if self.source else self.name
