"""Generated homes as a person draws them (``taskdecomp generate --layout home``).

Holds:
    generate_home -- the YAML text of a home: a hallway one cell wide with rooms off both
        sides (several doors on each), rooms behind rooms, furniture over several cells,
        things stacked on their holders, keys in containers behind locked doors in a chain
        and a thing on the floor in the only gap between two pieces of furniture.

Why. The grid houses (:func:`taskdecomp.scene.generate.generate_house`) have one door per
side of a room, one-cell furniture and one thing per holder; the homes of ``tests/data/homes``
have none of that, and the benchmarks should look like them. What the robot does on such a
home must stay possible: furniture stands against a wall, never in front of a door nor
cutting a room in two, every piece keeps a free cell beside it, and a room keeps room to set
things down (:mod:`taskdecomp.scene.furnish`). The thing in the gap stands in the only way to
a side table that holds the first objective's thing, in an unlocked room with one door and
two rows between the door and the gap, so the robot meets it on its way to take that thing,
with a free hand (what it carries in, it sets down in those rows first), in the thing's own
zone: the one repair the plan's check in the simulator makes
(:mod:`taskdecomp.planner.execute`); nothing is put on that table and no key lies behind the
gap. Both ends of the hallway face a door: a dead end of one cell would take one thing set
down, where the text game, which counts no room, would set down two.
"""

from __future__ import annotations

import random
import string
from dataclasses import dataclass, field

from taskdecomp.scene.furnish import ROOM_KINDS, spot
from taskdecomp.scene.model import Cell

__all__ = ["generate_home"]

#: map letters: ASCII first, then Latin letters with accents for homes of many pieces
LETTERS = (
    string.ascii_uppercase
    + string.ascii_lowercase
    + string.digits
    + "".join(chr(c) for c in range(0xC0, 0x250) if chr(c).isalpha() and c not in (0xD7, 0xF7))
)
#: things per holder at the start, bottom to top
STACK = 3


@dataclass
class _Room:
    name: str
    kind: str
    x0: int
    y0: int
    w: int
    h: int
    row: str  # north, south, north back, south back, hall
    front: int | None = None  # the room in front of a room behind one
    doors: list[Cell] = field(default_factory=list)  # the room's cells in front of its doors
    locks: list[int] = field(default_factory=list)  # the locks on its way from the hall

    @property
    def cells(self) -> set[Cell]:
        return {(x, y) for x in range(self.x0, self.x0 + self.w)
                for y in range(self.y0, self.y0 + self.h)}  # fmt: skip


class _Home:
    """The home as it is built: the map, the rooms, the pieces and the things."""

    def __init__(self, rng: random.Random) -> None:
        self.rng = rng
        self.rooms: list[_Room] = []
        self.grid: list[list[str]] = []
        self.letters = iter(LETTERS)
        self.objects: list[str] = []  # the YAML lines of objects, in order
        self.names: dict[str, int] = {}
        #: name, kind, room index, for every piece of furniture
        self.holders: list[tuple[str, str, int]] = []
        self.stacks: dict[str, int] = {}

    def unique(self, name: str) -> str:
        self.names[name] = self.names.get(name, 0) + 1
        return name if self.names[name] == 1 else f"{name} {self.names[name]}"

    def draw(self, cells, entry: str) -> str:
        letter = next(self.letters)
        for x, y in cells:
            self.grid[y][x] = letter
        self.objects.append(f"  '{letter}': {{{entry}}}")
        return letter

    def door(self, cell: Cell, name: str, state: str, color: str | None = None) -> None:
        colour = f", color: {color}" if color else ""
        self.draw([cell], f"name: {self.unique(name)}, kind: door, state: {state}{colour}")

    def piece(self, room: int, cells, name: str, kind: str) -> str:
        name = self.unique(name)
        state = ", state: closed" if kind == "container" else ""
        self.draw(cells, f"name: {name}, kind: {kind}{state}")
        self.holders.append((name, kind, room))
        self.stacks[name] = 0
        return name

    def put(self, name: str, entry: str, holder: str) -> None:
        kind = next(k for n, k, _ in self.holders if n == holder)
        relation = "in" if kind == "container" else "on"
        self.objects.append(f"  {name}: {{{entry}, {relation}: {holder}}}")
        self.stacks[holder] += 1


def generate_home(rooms: int, movables: int, locked: int, seed: int, objectives: int) -> str:
    """A home of ``rooms`` rooms (the hallway one of them), ``locked`` locked doors whose
    keys lie in containers (key 2 behind lock 1, ...), ``movables`` things stacked up to
    three on the holders (the first ``objectives`` make the task). Same arguments, same home.
    The arguments are checked by :func:`taskdecomp.scene.generate.generate_house`.

    Raises:
        GenerateError: more locks than the home's doors allow, more things than places.
    """
    from taskdecomp.scene.generate import LOCK_COLORS, MOVABLES, GenerateError, scene_file

    rng = random.Random(seed)
    home = _Home(rng)
    gap = _lay_out(home, rooms)
    # the gap room keeps no lock on its way: key 1 has a room to lie in
    lockable = [i for i, r in enumerate(home.rooms) if r.row != "hall" and i != gap]
    if locked > min(len(lockable), len(LOCK_COLORS)):
        raise GenerateError(
            f"locked must be 0 to {min(len(lockable), len(LOCK_COLORS))} for a home of {rooms} "
            f"room(s) (the first key lies in a room with no lock), got {locked}"
        )
    depth = {i: 2 if home.rooms[i].front is not None else 1 for i in lockable}
    locks = sorted(rng.sample(lockable, locked), key=lambda i: (depth[i], i))
    for number, room in enumerate(locks):
        for r in home.rooms:
            if r is home.rooms[room] or r.front == room:
                r.locks.append(number)
    _draw_doors(home, gap, locks, [LOCK_COLORS[n] for n in range(locked)])
    far = _furnish(home, gap)
    for number, room in enumerate(locks):  # key j where keys before it lead, after lock j-1
        reachable = [i for i, r in enumerate(home.rooms) if set(r.locks) <= set(range(number))]
        opened = [i for i in reachable if number - 1 in home.rooms[i].locks] or reachable
        boxes = [n for n, k, i in home.holders if k == "container" and i in opened
                 and home.stacks[n] < STACK] or [n for n, k, i in home.holders  # fmt: skip
                 if k == "container" and i in reachable and home.stacks[n] < STACK]  # fmt: skip
        if not boxes:
            raise GenerateError("no container left for a key: ask for fewer locks")
        color = LOCK_COLORS[number]
        home.put(f"{home.rooms[room].name} key", f"kind: key, color: {color}", rng.choice(boxes))
    things: list[tuple[str, str]] = []  # name, its holder (or '' on the floor)
    for k in range(movables):
        name, entry = MOVABLES[k], f"kind: movable, color: {rng.choice(LOCK_COLORS)}"
        free = [n for n, _, _ in home.holders if home.stacks[n] < STACK and n != far]
        if k == 0 and far is not None:
            holder = far
        elif k == movables - 1 and k >= objectives and gap is not None:  # the last distractor
            cell = _gap_cell(home, gap)  # in the gap (none when every thing is an objective)
            home.draw([cell], f"name: {name}, {entry}")
            things.append((name, ""))
            continue
        elif (
            k >= objectives
            and (
                stacked := [n for n in free + ([far] if far else []) if 0 < home.stacks[n] < STACK]
            )
            and (rng.random() < 0.6 or max(home.stacks.values()) < 2)
        ):
            holder = rng.choice(stacked)  # on a key or a thing to move: a stack
        elif free:
            holder = rng.choice(free)
        else:
            raise GenerateError(f"no place left for the {name}: ask for fewer movables")
        home.put(name, entry, holder)
        things.append((name, holder))
    tasks = []
    room_of = {n: i for n, _, i in home.holders}
    for number, (name, holder) in enumerate(things[:objectives]):
        others = [(n, k, i) for n, k, i in home.holders if n not in (holder, far)]
        targets = [h for h in others if h[1] == "support" and h[2] != room_of[holder]] or others
        if number == 0 and locks:  # the first goes behind the last lock: the whole chain
            targets = [h for h in targets if h[2] == locks[-1]] or targets
        target, _, room = rng.choice(targets)
        tasks.append(f"{{object: {name}, support: {target}, room: {home.rooms[room].name}}}")
    return scene_file(
        f"home{rooms}-s{seed}",
        f"generated home, {rooms} rooms off a hallway, {movables} movables, {locked} locked, "
        f"seed {seed}",
        home.grid,
        [f"{r.name}: [{r.doors[0][0]}, {r.doors[0][1]}]" for r in home.rooms],
        home.objects,
        tasks,
    )


def _lay_out(home: _Home, count: int) -> int | None:
    """The rooms' places and the map's walls; the gap room's index, or None."""
    rng = home.rng
    others = count - 1
    kinds = [ROOM_KINDS[i % len(ROOM_KINDS)][0] for i in range(others)]
    rng.shuffle(kinds)
    back = rng.randint(others // 6, others // 4) if others >= 4 else 0
    front = others - back
    north, south = (front + 1) // 2, front // 2
    widths = [rng.choice((4, 5, 6)) for _ in range(front)]
    rows = {"north": list(range(north)), "south": list(range(north, front))}
    length = max([6, *(sum(widths[i] for i in r) + len(r) - 1 for r in rows.values() if r)])
    for r in rows.values():
        if r:
            widths[r[-1]] += length - (sum(widths[i] for i in r) + len(r) - 1)
    behind = rng.sample(range(north, front), min(back, south))
    behind += rng.sample(range(north), back - len(behind))
    height = {row: rng.choice((3, 4)) for row in ("north", "south", "north back", "south back")}
    # the gap room: one door, no room behind; two rows on the door's side of the gap (where
    # the robot sets down what it carries in), the gap's row, one or two beyond it
    single = [i for i in range(front) if i not in behind]
    long = [i for i in single if dict(ROOM_KINDS)[kinds[i]][0][3] == 1]  # not a 2x2 bed
    gap = rng.choice(long or single) if single else None
    if gap is not None:
        height["north" if gap < north else "south"] = rng.choice((4, 5))
    y = 1
    if any(i < north for i in behind):
        y += height["north back"] + 1
    y_north = y
    y_hall = y_north + height["north"] + 1 if north else y
    y_south = y_hall + 2
    y_end = y_south + height["south"] if south else y_hall + 1  # the last row, a wall
    if any(i >= north for i in behind):
        y_end += height["south back"] + 1
    home.grid = [["#"] * (length + 2) for _ in range(y_end + 1)]
    if count == 1:  # a studio: one room, no hallway
        home.rooms.append(_Room("living room", "living room", 1, y_hall, length, 4, "hall"))
        home.grid += [["#"] * (length + 2) for _ in range(3)]
    else:
        home.rooms.append(_Room("hallway", "hallway", 1, y_hall, length, 1, "hall"))
    for r in rows.values():
        x = 1
        for i in r:
            row = "north" if i < north else "south"
            y0 = y_north if row == "north" else y_south
            home.rooms.append(_Room(kinds[i], kinds[i], x, y0, widths[i], height[row], row))
            x += widths[i] + 1
    for i in sorted(behind):
        f = home.rooms[1 + i]
        row = f"{f.row} back"
        y0 = 1 if row == "north back" else y_south + height["south"] + 1
        kind = kinds[len(home.rooms) - 1]
        home.rooms.append(_Room(kind, kind, f.x0, y0, f.w, height[row], row, front=1 + i))
    names: dict[str, int] = {}
    for room in home.rooms:
        names[room.name] = names.get(room.name, 0) + 1
        room.name += f" {names[room.name]}" if names[room.name] > 1 else ""
        for x, y in room.cells:
            home.grid[y][x] = "."
    home.grid[y_hall][1] = "@"
    return None if gap is None else 1 + gap


def _draw_doors(home: _Home, gap, locks, colors) -> None:
    """A door from each front room to the hallway and from each back room to its front
    room, at a random place of the wall; a few sliding doors between unlocked neighbours."""
    rng, hall = home.rng, home.rooms[0]
    # the hallway's two ends face doors, so no end of it is a dead end with room for one
    # thing (the text game does not count how many things a place has room for)
    east = "south" if any(r.row == "south" for r in home.rooms) else "north"
    last = max((i for i, r in enumerate(home.rooms) if r.row == east), default=0)
    for i, r in enumerate(home.rooms):
        if r.row == "hall":
            continue
        x = rng.randrange(r.x0, r.x0 + r.w)
        x = r.x0 if i == 1 else r.x0 + r.w - 1 if i == last else x
        if r.front is None:
            inside = (x, r.y0 + r.h - 1) if r.row == "north" else (x, r.y0)
            outside = (x, hall.y0)
        else:
            f = home.rooms[r.front]
            inside = (x, r.y0 + r.h - 1) if r.row == "north back" else (x, r.y0)
            outside = (x, f.y0) if r.row == "north back" else (x, f.y0 + f.h - 1)
            f.doors.append(outside)
        if r.front is None:
            hall.doors.append(outside)
        r.doors.insert(0, inside)
        wall = (x, (inside[1] + outside[1]) // 2)
        if i in locks:
            home.door(wall, f"{r.name} door", "locked", colors[locks.index(i)])
        else:
            home.door(wall, f"{r.name} door", rng.choice(("closed", "closed", "open")))
    if not hall.doors:
        hall.doors.append((1, hall.y0))
    sliding = 0
    for i in range(1, len(home.rooms) - 1):
        a, b = home.rooms[i], home.rooms[i + 1]
        if (a.row != b.row or a.front is not None or b.front is not None or gap in (i, i + 1)
                or a.locks or b.locks or sliding == 2 or rng.random() > 0.3):  # fmt: skip
            continue
        y = rng.randrange(a.y0, a.y0 + a.h)
        wall = (a.x0 + a.w, y)
        if (wall[0] - 1, y) in a.doors or (wall[0] + 1, y) in b.doors:
            continue
        a.doors.append((wall[0] - 1, y))
        b.doors.append((wall[0] + 1, y))
        home.door(wall, "sliding door", "closed")
        sliding += 1


def _furnish(home: _Home, gap) -> str | None:
    """Each room's pieces against its walls; the gap room's row of two pieces with the gap
    and the side table behind them. The side table's name, or None."""
    far = None
    for i, r in enumerate(home.rooms):
        if r.row == "hall" and len(home.rooms) > 1:
            continue
        pieces = dict(ROOM_KINDS)[r.kind]
        if i == gap:
            far = _furnish_gap(home, i, pieces)
            continue
        kept = {(1, home.rooms[0].y0), *r.doors}  # the agent's cell, the doors' fronts
        for name, kind, w, h in pieces:
            cells = spot(home.rng, home.grid, (r.x0, r.y0, r.w, r.h), kept, (w, h))
            if cells is not None:
                home.piece(i, cells, name, kind)
    return far


def _furnish_gap(home: _Home, room: int, pieces) -> str:
    """The row two from the door's: the main piece from one wall, a gap, a second piece to
    the other wall; the side table against the far wall, at an end of it."""
    r = home.rooms[room]
    near = r.doors[0][1]
    row = near - 2 if r.row == "north" else near + 2
    far_y = r.y0 if r.row == "north" else r.y0 + r.h - 1
    left = home.rng.randrange(1, r.w - 1)  # the main piece's width; the gap; the rest
    (main, main_kind, _, _), (second, second_kind, _, _) = pieces
    home.piece(room, [(r.x0 + i, row) for i in range(left)], main, main_kind)
    home.piece(room, [(x, row) for x in range(r.x0 + left + 1, r.x0 + r.w)], second, second_kind)
    end = home.rng.choice((r.x0, r.x0 + r.w - 1))
    return home.piece(room, [(end, far_y)], "side table", "support")


def _gap_cell(home: _Home, room: int) -> Cell:
    r = home.rooms[room]
    near = r.doors[0][1]
    row = near - 2 if r.row == "north" else near + 2
    return next((x, row) for x in range(r.x0, r.x0 + r.w) if home.grid[row][x] == ".")
