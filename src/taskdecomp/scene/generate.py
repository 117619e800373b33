"""Generated scenes, for benchmarks and tests of scale.

Holds:
    row_of_rooms -- n rooms in a row joined by closed doors; the apple in a closed fridge in
        the last room, the table in the first.
    generate_house -- a house on a grid of rooms with locked doors, keys, furniture,
        distractors and a task (``taskdecomp generate``); or, ``layout="home"``, a home as a
        person draws it (:func:`taskdecomp.scene.home.generate_home`).
    LAYOUTS -- the layouts generate_house makes.
    GenerateError -- a house the arguments do not allow.
"""

from __future__ import annotations

import string

__all__ = ["LAYOUTS", "GenerateError", "generate_house", "row_of_rooms"]

#: grid: rooms on a grid, one door a side, one-cell furniture (the study's houses);
#: home: a hallway with rooms off both sides, furniture over cells, stacks, a thing in a gap
LAYOUTS = ("grid", "home")


def row_of_rooms(rooms: int) -> str:
    """The YAML text of a scene of ``rooms`` 3x3 rooms in a row (1 to 26 rooms)."""
    if not 1 <= rooms <= 26:
        raise ValueError(f"rooms must be 1..26, got {rooms}")
    width = 4 * rooms + 1
    grid = [["#"] * width for _ in range(5)]
    for index in range(rooms):
        for x in range(4 * index + 1, 4 * index + 4):
            for y in range(1, 4):
                grid[y][x] = "."
        if index < rooms - 1:
            grid[2][4 * index + 4] = string.ascii_lowercase[index]
    grid[1][1] = "@"
    grid[3][1] = "T"
    grid[1][4 * rooms - 1] = "F"
    lines = [
        f"name: row{rooms}",
        f"description: {rooms} rooms in a row; the apple is in the fridge of the last room.",
        "map: |",
        *(f"  {''.join(row)}" for row in grid),
        "rooms:",
        *(f"  room {i + 1}: [{4 * i + 2}, 2]" for i in range(rooms)),
        "objects:",
        "  T: {name: table, kind: support}",
        "  F: {name: fridge, kind: container, state: closed}",
        "  apple: {kind: movable, in: fridge}",
        *(
            f"  {string.ascii_lowercase[i]}: {{name: door {i + 1}, kind: door, state: closed}}"
            for i in range(rooms - 1)
        ),
        "agent: {direction: east}",
        "task: {object: apple, support: table, room: room 1}",
    ]
    return "\n".join(lines) + "\n"


#: map letters of a generated house (keys quoted in the YAML, so digits stay text)
LETTERS = (
    string.ascii_uppercase
    + string.ascii_lowercase
    + string.digits
    + "αβγδεζηθικλμνξπρστυφχψω"
    + "ΓΔΘΛΞΠΣΦΨΩ"
    + "абвгдежзийклмнопрстуфхцчшщыэюя"
    + "БГДЖЗИЙЛПФЦЧШЩЫЭЮЯ"
    + "աբգդեզէըթժիլխծկհձղճմյնշոչպջռսվտրցւփքօֆ"
)  # at least 64 rooms' 63 doors and 64 holders, 6 keys and 16 movables on floors: 149
ROOM_NAMES = (
    "living room", "kitchen", "bedroom", "study", "bathroom", "hall", "pantry", "attic",
    "cellar", "office", "nursery", "library", "garage", "laundry", "porch", "den",
)  # fmt: skip
MOVABLES = ("apple", "book", "cup", "ball", "pen", "plate", "towel", "shoe", "toy", "vase",
            "sock", "hat", "mug", "jar", "bowl", "comb")  # fmt: skip
SUPPORTS = ("table", "shelf", "desk", "counter", "bench", "stand")
CONTAINERS = ("fridge", "drawer", "box", "cabinet", "chest", "basket")
#: MiniGrid's colours: a locked door and its key share one, so at most six locks
LOCK_COLORS = ("red", "green", "blue", "purple", "yellow", "grey")
#: room interior, cells
ROOM_W, ROOM_H = 5, 4


class GenerateError(ValueError):
    """A house that cannot be made as asked."""


def generate_house(
    rooms: int,
    movables: int = 1,
    locked: int = 0,
    seed: int = 1,
    objectives: int = 1,
    layout: str = "grid",
) -> str:
    """The YAML text of a house: ``rooms`` rooms on a grid joined by doors along a random
    spanning tree, ``locked`` of them locked with their key somewhere the agent can reach
    first (sometimes in a container), a support or container in each room, ``movables``
    things to move (the first ``objectives`` make the task, the rest are distractors). Same
    arguments, same house. ``layout="home"``: a hallway with the rooms off it instead
    (:func:`taskdecomp.scene.home.generate_home`); the grid's houses are unchanged by it.

    Raises:
        GenerateError: a house the arguments do not allow (no rooms, more locks than doors
            or colours, more objectives than movables, more things than names).
    """
    import math
    import random

    if not 1 <= rooms <= 64:
        raise GenerateError(f"rooms must be 1 to 64, got {rooms}")
    if not 1 <= movables <= len(MOVABLES):
        raise GenerateError(f"movables must be 1 to {len(MOVABLES)}, got {movables}")
    if not 0 <= locked <= min(rooms - 1, len(LOCK_COLORS)):
        raise GenerateError(
            f"locked must be 0 to {min(rooms - 1, len(LOCK_COLORS))} for {rooms} room(s) (one "
            f"door fewer than rooms, one colour per lock), got {locked}"
        )
    if not 1 <= objectives <= min(3, movables):
        raise GenerateError(f"objectives must be 1 to {min(3, movables)}, got {objectives}")
    if layout not in LAYOUTS:
        raise GenerateError(f"layout must be one of {', '.join(LAYOUTS)}, got {layout!r}")
    if layout == "home":
        from taskdecomp.scene.home import generate_home

        return generate_home(rooms, movables, locked, seed, objectives)
    rng = random.Random(seed)
    cols = math.ceil(math.sqrt(rooms))
    rows = math.ceil(rooms / cols)
    width, height = cols * (ROOM_W + 1) + 1, rows * (ROOM_H + 1) + 1
    grid = [["#"] * width for _ in range(height)]
    origin = [((i % cols) * (ROOM_W + 1) + 1, (i // cols) * (ROOM_H + 1) + 1) for i in range(rooms)]
    for x0, y0 in origin:
        for y in range(y0, y0 + ROOM_H):
            for x in range(x0, x0 + ROOM_W):
                grid[y][x] = "."
    names = [ROOM_NAMES[i] if i < len(ROOM_NAMES) else f"room {i + 1}" for i in range(rooms)]
    # doors: a random spanning tree of the room grid, grown from the agent's room 0
    neighbours = {
        i: [j for j in range(rooms) if (abs(i % cols - j % cols) + abs(i // cols - j // cols)) == 1]
        for i in range(rooms)
    }
    tree: dict[int, int | None] = {0: None}
    reached: list[int] = [0]
    edges: list[tuple[int, int]] = []
    while len(tree) < rooms:
        i = rng.choice(reached)
        options = [j for j in neighbours[i] if j not in tree]
        if not options:
            reached.remove(i)
            continue
        j = rng.choice(options)
        tree[j] = i
        reached.append(j)
        edges.append((i, j))
    letters = iter(LETTERS)
    objects, doors = [], {}
    for i, j in edges:
        (xi, yi), (xj, yj) = origin[i], origin[j]
        if yi == yj:  # side by side: a door in the wall between, away from the corners
            x, y = max(xi, xj) - 1, yi + rng.randrange(1, ROOM_H - 1)
        else:
            x, y = xi + rng.randrange(1, ROOM_W - 1), max(yi, yj) - 1
        letter = next(letters)
        grid[y][x] = letter
        doors[(i, j)] = letter
    lock_edges = rng.sample(edges, locked)
    lock_colors = {edge: number for number, edge in enumerate(lock_edges)}

    # locks nearest the agent first: each key lies where the agent gets with the keys before
    depth = {0: 0}
    for i, j in edges:
        depth[j] = depth[i] + 1
    lock_edges.sort(key=lambda edge: (depth[edge[1]], edge))

    def reachable(opened: list[tuple[int, int]]) -> list[int]:
        """The rooms whose way from the agent's crosses no lock but those ``opened``."""
        found = []
        for room in range(rooms):
            here, fine = room, True
            while (up := tree[here]) is not None:
                fine = fine and ((up, here) not in lock_edges or (up, here) in opened)
                here = up
            if fine:
                found.append(room)
        return found

    for index, (i, j) in enumerate(edges):
        state = "locked" if (i, j) in lock_edges else "closed"
        color = LOCK_COLORS[lock_colors[i, j]] if (i, j) in lock_edges else "yellow"
        if state != "locked" and rng.random() < 0.3:
            state = "open"
        entry = f"name: door {index + 1}, kind: door, state: {state}, color: {color}"
        objects.append(f"  '{doors[i, j]}': {{{entry}}}")
    # furniture: one support or container per room, in a corner cell away from any door
    furniture = []
    used = {"support": 0, "container": 0}
    for i, (x0, y0) in enumerate(origin):
        kind = "container" if rng.random() < 0.4 else "support"
        pool = CONTAINERS if kind == "container" else SUPPORTS
        name = pool[used[kind] % len(pool)] + (
            "" if used[kind] < len(pool) else f" {used[kind] // len(pool) + 1}"
        )
        used[kind] += 1
        corner = rng.choice(
            [
                (x0, y0),
                (x0 + ROOM_W - 1, y0),
                (x0, y0 + ROOM_H - 1),
                (x0 + ROOM_W - 1, y0 + ROOM_H - 1),
            ]
        )
        letter = next(letters)
        grid[corner[1]][corner[0]] = letter
        state = ", state: closed" if kind == "container" else ""
        objects.append(f"  '{letter}': {{name: {name}, kind: {kind}{state}}}")
        furniture.append((name, kind, i))
    agent = origin[0]
    grid[agent[1] + 1][agent[0] + 1] = "@"
    # a holder starts with one thing at most (MiniGrid stacks them and hands out the top
    # one, TextWorld hands out any): a second thing for a room goes on its floor
    occupied: set[int] = set()
    floored: set[int] = set()

    def place(name: str, entry: str, rooms_allowed: list[int]) -> int:
        open_rooms = [r for r in rooms_allowed if r not in occupied or r not in floored]
        if not open_rooms:
            raise GenerateError(f"no room left for the {name}: ask for fewer movables or locks")
        room = rng.choice(open_rooms)
        holder = furniture[room]
        if room not in occupied:
            occupied.add(room)
            where = f"{'in' if holder[1] == 'container' else 'on'}: {holder[0]}"
            objects.append(f"  {name}: {{{entry}, {where}}}")
            return room
        x0, y0 = origin[room]
        inner = [(x, y) for x in range(x0 + 1, x0 + ROOM_W - 1)
                 for y in range(y0 + 1, y0 + ROOM_H - 1)]  # fmt: skip
        steps = ((1, 0), (-1, 0), (0, 1), (0, -1))
        cells = [(x, y) for x, y in inner if grid[y][x] == "."
                 and all(grid[y + dy][x + dx] in ".#" for dx, dy in steps)]  # fmt: skip
        if not cells:
            raise GenerateError(f"no room left for the {name}: ask for fewer movables or locks")
        floored.add(room)
        x, y = rng.choice(cells)
        letter = next(letters)
        grid[y][x] = letter
        objects.append(f"  '{letter}': {{name: {name}, {entry}}}")
        return room

    for number, edge in enumerate(lock_edges):
        color = LOCK_COLORS[lock_colors[edge]]
        place(f"{color} key", f"kind: key, color: {color}", reachable(lock_edges[:number]))
    things = []
    for k in range(movables):
        entry = f"kind: movable, color: {rng.choice(LOCK_COLORS)}"
        things.append((MOVABLES[k], place(MOVABLES[k], entry, list(range(rooms)))))
    tasks = []
    for name, room in things[:objectives]:
        target = rng.choice([f for f in furniture if f[2] != room] or furniture)
        tasks.append(f"{{object: {name}, support: {target[0]}, room: {names[target[2]]}}}")
    return scene_file(
        f"house{rooms}-s{seed}",
        f"generated, {rooms} rooms, {movables} movables, {locked} locked, seed {seed}",
        grid,
        [f"{names[i]}: [{x + 2}, {y + 1}]" for i, (x, y) in enumerate(origin)],
        objects,
        tasks,
    )


def scene_file(name: str, description: str, grid, rooms: list[str], objects: list[str],
               tasks: list[str]) -> str:  # fmt: skip
    """A generated scene's file: its map drawn by ``grid`` (rows of characters), ``rooms``
    (``name: [x, y]``), ``objects`` (their lines), the agent's heading random, one task or a
    list of ``tasks`` (flow mappings)."""
    lines = [
        f"name: {name}",
        f"description: {description}",
        "map: |",
        *(f"  {''.join(row)}" for row in grid),
        "rooms:",
        *(f"  {room}" for room in rooms),
        "objects:",
        *objects,
        "agent: {direction: random}",
        f"task: {tasks[0]}" if len(tasks) == 1 else "task: [" + ", ".join(tasks) + "]",
    ]
    return "\n".join(lines) + "\n"
