"""The places of the text game: each room whole, or cut into zones where TextWorld needs it.

Holds:
    Zone -- a place of the text game: a room, or a part of one (its cells, its room).
    Exit -- a way between two zones: a door between rooms, or an open passage inside a room,
        with the compass side of each zone it leaves by.
    plan_zones -- a scene's rooms, doors and furniture -> its zones and exits, or ZoneError.
    ZoneError -- a room whose doors no cut into zones can tell apart (the loader reports it).

Why. A TextWorld room has one exit per compass side (``north_of(r, r') & north_of(r'', r')``
fails) and two rooms are linked once. A hallway with four doors on its north side, or two
doors between the kitchen and the living room, break both. Such a room is cut, across the
axis its doors line up on, into zones (a chain west to east, or north to south), each with at
most one door on a side; consecutive zones are joined by an open passage. A room with one
door per side stays one zone of its own name, so the bundled scenes' games are unchanged.

A zone is named by its room and a door it has, ``hallway by the study door``; when a zone
has no door, by its place: ``hallway (west)``, ``hallway (middle)``, ``hallway (east)``, or
``hallway (part 2 of 5)`` when there are more than three.

What makes a cut good. Every zone is one 4-connected piece whose free cells (not furniture)
are connected, so the agent walks inside it; consecutive zones touch by free cells, so the
passage can be walked; the cell in front of each door is free; each piece of furniture and
each thing on the floor has a free cell of its zone beside it, from which the agent uses it.
The passage between zones i and i+1 leaves zone i by the side pointing along the chain (east,
or south) when that side is free, else by another free side pair.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from taskdecomp.scene.geometry import OPPOSITE, STEPS, components, neighbours
from taskdecomp.scene.model import Cell, Exit, Zone

__all__ = ["Exit", "Zone", "ZoneError", "plan_zones"]


class ZoneError(ValueError):
    """No cut of a room into zones gives each zone one exit per compass side."""

    def __init__(self, message: str, cell: Cell) -> None:
        super().__init__(message)
        self.cell = cell


@dataclass(frozen=True)
class _DoorEnd:
    door: str
    side: str  # the side of the room it lies on
    front: Cell  # the room's cell in front of it
    other: str  # the room on the other side


def plan_zones(
    rooms: Iterable[tuple[str, frozenset[Cell]]],
    doors: Iterable[tuple[str, Cell, tuple[str, str], tuple[str, str]]],
    obstacles: dict[Cell, str],
    floor_things: Iterable[Cell] = (),
) -> tuple[tuple[Zone, ...], tuple[Exit, ...], dict[str, str]]:
    """Zones and exits of a scene.

    Args:
        rooms: (name, cells) per room.
        doors: (name, cell, (room_a, room_b), (side of room_a, side of room_b)) per door.
        obstacles: cell -> the name of the piece of furniture standing on it.
        floor_things: the cells of the movables on the floor at the start.

    Returns:
        the zones (rooms in order, each room's zones along its chain), the exits (doors in
        order, then passages), and piece of furniture -> the zone it is used from.

    Raises:
        ZoneError: a room that no cut makes expressible; the message names it and its doors.
    """
    rooms = list(rooms)
    doors = list(doors)
    ends: dict[str, list[_DoorEnd]] = {name: [] for name, _ in rooms}
    for name, cell, (room_a, room_b), (side_a, side_b) in doors:
        for room, side, other in ((room_a, side_a, room_b), (room_b, side_b, room_a)):
            dx, dy = STEPS[OPPOSITE[side]]
            ends[room].append(_DoorEnd(name, side, (cell[0] + dx, cell[1] + dy), other))
    # two doors between the same rooms: the first room of the pair keeps them in two zones
    apart: dict[str, list[set[str]]] = {name: [] for name, _ in rooms}
    by_pair: dict[tuple[str, str], set[str]] = {}
    order = {name: i for i, (name, _) in enumerate(rooms)}
    for name, _, pair, _ in doors:
        key = tuple(sorted(pair, key=order.__getitem__))
        by_pair.setdefault(key, set()).add(name)  # type: ignore[arg-type]
    for (first, _second), names in by_pair.items():
        if len(names) > 1:
            apart[first].append(names)
    free_cells = {c for _, cells in rooms for c in cells} - set(obstacles)
    things = set(floor_things)
    zones: list[Zone] = []
    passages: list[Exit] = []
    for name, cells in rooms:
        parts = _cut(name, cells, ends[name], apart[name], obstacles, free_cells, things)
        if parts is None:
            raise ZoneError(_why(name, ends[name], apart[name]), _first(cells))
        room_zones, room_passages = parts
        zones += room_zones
        passages += room_passages
    zone_of = {cell: zone.name for zone in zones for cell in zone.cells}
    exits = []
    for name, _cell, (room_a, room_b), sides in doors:
        ends_a = next(e for e in ends[room_a] if e.door == name)
        ends_b = next(e for e in ends[room_b] if e.door == name)
        exits.append(Exit((zone_of[ends_a.front], zone_of[ends_b.front]), sides, name))
    used: dict[frozenset[str], str | None] = {}
    for exit_ in exits:
        joined = frozenset(exit_.zones)
        if joined in used:
            raise ZoneError(
                f"the doors '{used[joined]}' and '{exit_.door}' join the same two places "
                f"({exit_.zones[0]} and {exit_.zones[1]}); two places are linked once",
                next(c for n, c, _, _ in doors if n == exit_.door),
            )
        used[joined] = exit_.door
    holder_zone = _holder_zones(obstacles, zone_of, free_cells)
    return tuple(zones), tuple(exits) + tuple(passages), holder_zone


def _first(cells: Iterable[Cell]) -> Cell:
    return min(cells, key=lambda c: (c[1], c[0]))


def _why(room: str, ends: list[_DoorEnd], apart: list[set[str]]) -> str:
    by_side: dict[str, list[str]] = {}
    for end in ends:
        by_side.setdefault(end.side, []).append(end.door)
    crowded = [f"{len(v)} on its {s} side ({', '.join(v)})" for s, v in by_side.items()
               if len(v) > 1]  # fmt: skip
    crowded += [f"{', '.join(sorted(g))} to the same room" for g in apart]
    return (
        f"the {room} has doors the text game cannot tell apart ({'; '.join(crowded)}), and no "
        "cut of the room into a row of parts, each with one door per side and walkable on its "
        "own, was found"
    )


def _holder_zones(obstacles, zone_of, free_cells) -> dict[str, str]:
    pieces: dict[str, list[Cell]] = {}
    for cell, name in obstacles.items():
        pieces.setdefault(name, []).append(cell)
    found = {}
    for name, cells in pieces.items():
        cells.sort(key=lambda c: (c[1], c[0]))
        beside = [zone_of[n] for c in cells for n in neighbours(c) if n in free_cells]
        own = zone_of.get(cells[0])
        found[name] = own if own in beside or not beside else beside[0]
    return found


def _names(room: str, count: int, axis: int, doors: list[list[str]]) -> list[str]:
    """By the door each zone has ("hallway by the study door"), else by its place."""
    if count == 1:
        return [room]
    if all(doors):
        return [f"{room} by the {names[0]}" for names in doors]
    if count <= 3:
        words = (("west", "east"), ("north", "south"))[axis]
        labels = [words[0], "middle", words[1]] if count == 3 else list(words)
        return [f"{room} ({label})" for label in labels]
    return [f"{room} (part {i} of {count})" for i in range(1, count + 1)]


def _cut(room, cells, ends, apart, obstacles, free_cells, things):
    """The room as one zone if its doors allow, else a chain of zones along an axis."""
    if _door_sides_ok(ends, apart, ends):
        return [Zone(room, room, frozenset(cells))], []
    # the axis whose doors crowd a side first: cuts across it separate them
    crowded = {e.side for e in ends if sum(o.side == e.side for o in ends) > 1}
    axes = [0, 1] if crowded & {"north", "south"} or not crowded else [1, 0]
    for axis in axes:
        found = _chain(room, cells, ends, apart, obstacles, free_cells, things, axis)
        if found is not None:
            return found
    return None


def _door_sides_ok(ends, apart, zone_ends) -> bool:
    sides = [e.side for e in zone_ends]
    if len(sides) != len(set(sides)):
        return False
    names = {e.door for e in zone_ends}
    return all(len(group & names) <= 1 for group in apart)


def _chain(room, cells, ends, apart, obstacles, free_cells, things, axis):
    """Slices of consecutive columns (axis 0) or rows (axis 1), cut greedily where a slice
    would get a second door on a side, each cut placed where the zones stay good."""
    lines = sorted({c[axis] for c in cells})
    by_line = {line: {c for c in cells if c[axis] == line} for line in lines}
    ends_at = {line: [e for e in ends if e.front[axis] == line] for line in lines}
    slices: list[list[int]] = []
    current: list[int] = []
    for line in lines:
        zone_ends = [e for ln in current for e in ends_at[ln]] + ends_at[line]
        if current and not _door_sides_ok(ends, apart, zone_ends):
            placed = _place_cut(current, line, by_line, ends_at, ends, apart, obstacles,
                                free_cells, things)  # fmt: skip
            if placed is None:
                return None
            done, current = placed
            slices.append(done)
        current.append(line)
        if not _door_sides_ok(ends, apart, [e for ln in current for e in ends_at[ln]]):
            return None  # one line alone has two doors on a side: cut the other way
    slices.append(current)
    parts = [frozenset(c for ln in s for c in by_line[ln]) for s in slices]
    if not all(_good(p, obstacles, free_cells, things) for p in parts):
        return None
    if not all(_touch(a, b, free_cells) for a, b in zip(parts, parts[1:], strict=False)):
        return None
    sides = _passage_sides(parts, ends, axis)
    if sides is None:
        return None
    doors = [sorted(e.door for e in ends if e.front in part) for part in parts]
    names = _names(room, len(parts), axis, doors)
    zones = [Zone(n, room, p) for n, p in zip(names, parts, strict=True)]
    passages = [
        Exit((names[i], names[i + 1]), side_pair, None) for i, side_pair in enumerate(sides)
    ]
    return zones, passages


def _place_cut(current, line, by_line, ends_at, ends, apart, obstacles, free_cells, things):
    """Split ``current + [line]`` into a finished slice and the start of the next, choosing
    the cut after the last door of the earlier slice, nearest the middle, that leaves the
    finished slice good; None if no cut does."""
    run = [*current, line]
    door_lines = [i for i, ln in enumerate(run) if ends_at[ln]]
    first_allowed = door_lines[-2] + 1 if len(door_lines) > 1 else 1
    choices = list(range(first_allowed, len(run)))
    middle = (first_allowed + len(run) - 1) / 2
    choices.sort(key=lambda i: (abs(i - middle), i))
    for i in choices:
        done, rest = run[:i], run[i:]
        part = frozenset(c for ln in done for c in by_line[ln])
        rest_ends = [e for ln in rest for e in ends_at[ln]]
        done_ends = [e for ln in done for e in ends_at[ln]]
        if (
            _door_sides_ok(ends, apart, done_ends)
            and _door_sides_ok(ends, apart, rest_ends)
            and _good(part, obstacles, free_cells, things)
            and _touch(part, frozenset(c for c in by_line[rest[0]]), free_cells)
        ):
            return done, rest[:-1]
    return None


def _good(part: frozenset[Cell], obstacles, free_cells, things) -> bool:
    """One piece, its free cells one walkable piece, each thing on its floor beside a free
    cell of it (furniture is used from any zone beside it: ``_holder_zones``)."""
    free = part & free_cells
    if not free or len(components(part)) != 1 or len(components(free)) != 1:
        return False
    return all(
        any(n in free and n not in things for n in neighbours(cell)) for cell in part & things
    )


def _touch(a: frozenset[Cell], b: frozenset[Cell], free_cells) -> bool:
    return any(n in b and n in free_cells for c in a & free_cells for n in neighbours(c))


def _passage_sides(parts, ends, axis) -> list[tuple[str, str]] | None:
    """A side pair per passage: along the chain where free, else another free pair."""
    used = [{e.side for e in ends if e.front in part} for part in parts]
    forward = ("east", "south")[axis]
    order = [forward, *(s for s in ("east", "south", "west", "north") if s != forward)]
    found = []
    for i in range(len(parts) - 1):
        side = next((s for s in order if s not in used[i] and OPPOSITE[s] not in used[i + 1]),
                    None)  # fmt: skip
        if side is None:
            return None
        used[i].add(side)
        used[i + 1].add(OPPOSITE[side])
        found.append((side, OPPOSITE[side]))
    return found


def zones_without_drop(scene) -> frozenset[str]:
    """The zones where nothing can be set down without blocking the way: every free cell,
    once taken, splits the zone's free cells or cuts a door, a piece of furniture or the next
    zone off from them (a corridor one cell wide). The planners never drop there."""
    furniture = {c for o in scene.holders for c in o.covers}
    doors = {o.cell for o in scene.door_objects}
    found = set()
    for zone in scene.zones:
        free = set(zone.cells) - furniture
        faced = {
            n
            for c in free
            for n in neighbours(c)
            if n not in free
            and (n in furniture or n in doors or scene.zone_of(n) not in (None, zone.name))
        }
        if not any(
            len(components(free - {cell})) == 1
            and all(any(n in free - {cell} for n in neighbours(f)) for f in faced)
            for cell in free
        ):
            found.add(zone.name)
    return frozenset(found)
