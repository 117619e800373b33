"""Small random homes for MiniGrid and the plain exhaustive search verify is checked against.

Holds:
    homes -- a Hypothesis strategy of scene files: 1-3 rooms in a row (2-3 cells wide, 2-3
        high), each door open, closed or locked at a random height; supports and containers
        (open or closed) of one or two cells anywhere that leaves the rooms connected and the
        doors free; keys of the locked doors and a spare one, and things, on the floor
        (anywhere, so sometimes in the way), on supports and in containers (stacks in the
        order listed, keys in containers behind locked doors); one objective or up to
        ``max_objectives``, sometimes a key to put somewhere; the agent anywhere, facing any
        way.
    explore -- every state reachable from a start by any action (nothing pruned, closing
        doors and containers included) and each one's exact distance to the goal.
"""

from __future__ import annotations

from collections import deque

from hypothesis import assume
from hypothesis import strategies as st

from taskdecomp.scene import parse_scene
from taskdecomp.scene.structure import door_blocked, rooms_disconnected
from taskdecomp.simulator.env import HomeActions

COLORS = ("red", "green", "blue", "purple", "yellow", "grey")
ROOMS = ("hall", "kitchen", "study")
SUPPORTS = ("sofa", "shelf", "table")
CONTAINERS = ("fridge", "drawer", "basket")
THINGS = ("book", "mug", "sock")
ACTIONS = tuple(HomeActions)


@st.composite
def homes(draw, max_objectives: int = 1) -> str:
    """A scene file (see the module's docstring); ``assume`` drops a layout that cuts a room
    in two or blocks a door. The draws lean to what is hard for a bound: a key in a room
    before its door (a chain when two are locked), in a holder, most often a container; a
    thing on a holder that already holds one (a stack); corridors one cell high."""
    chain = draw(st.integers(0, 3)) == 0  # two locks, the second key behind the first
    n = 3 if chain else draw(st.sampled_from([1, 2, 2, 3, 3]))
    widths = [draw(st.integers(1 if n > 1 else 2, 3 if n < 3 else 2)) for _ in range(n)]
    heights = [draw(st.sampled_from([1, 2, 2, 3] if n < 3 else [1, 2])) for _ in range(n)]
    if chain:  # room for the first key and for the middle room's container, off the way
        widths[0], heights[1] = 2, 2
    starts = [1 + sum(w + 1 for w in widths[:i]) for i in range(n)]
    grid = [["#"] * (sum(widths) + n + 1) for _ in range(max(heights) + 2)]
    free: list[list[tuple[int, int]]] = []
    for x0, w, h in zip(starts, widths, heights, strict=True):
        cells = [(x, y) for y in range(1, h + 1) for x in range(x0, x0 + w)]
        for x, y in cells:
            grid[y][x] = "."
        free.append(cells)
    letters = iter("ABCEFGHIJKLMNOPQRSTUVWXYZ")
    lines: list[str] = []
    colors = list(draw(st.permutations(COLORS)))
    locks: list[tuple[str, int]] = []  # (colour, the door's index)
    fronts = set()  # the cells in front of the doors, kept free of furniture
    for i in range(n - 1):
        state = draw(st.sampled_from(["open", "closed", "locked", "locked"]))
        state = "locked" if chain else state
        color, letter = colors.pop(), next(letters)
        x, y = starts[i] + widths[i], draw(st.integers(1, min(heights[i], heights[i + 1])))
        grid[y][x] = letter
        fronts |= {(x - 1, y), (x + 1, y)}
        lines.append(f"  {letter}: {{name: {color} door, kind: door, state: {state}, "
                     f"color: {color}}}")  # fmt: skip
        if state == "locked":
            locks.append((color, i))
    holders: list[tuple[str, str, int]] = []  # (name, kind, room)
    pieces: list[str] = []  # their letters on the map
    rooms = [i for i in range(n) if len(free[i]) > 2 and draw(st.integers(0, 2)) > 0]
    rooms += [draw(st.integers(0, n - 1))] * draw(st.integers(0, 1))
    while len(rooms) < 2:  # two holders at least: a thing has somewhere to go
        rooms.append(draw(st.sampled_from([i for i in range(n) if len(free[i]) > 2] or [0])))
    if chain:  # the second key's container in the middle room, a holder in the last
        rooms = [1, 2, *([0] if draw(st.booleans()) else [])]
    for k, room in enumerate(rooms[:3]):
        cells = [c for c in free[room] if c not in fronts]
        if len(free[room]) < 2 or not cells:
            continue
        cell = draw(st.sampled_from(cells))
        piece = [cell]
        if draw(st.integers(0, 2)) == 0:  # furniture over two cells
            dx, dy = draw(st.sampled_from([(1, 0), (0, 1)]))
            other = (cell[0] + dx, cell[1] + dy)
            if other in cells and len(free[room]) > 3:
                piece.append(other)
        letter = next(letters)
        pieces.append(letter)
        for x, y in piece:
            grid[y][x] = letter
            free[room].remove((x, y))
        if draw(st.integers(0, 2)) == 0 and not (chain and room == 1):
            lines.append(f"  {letter}: {{name: {SUPPORTS[k]}, kind: support}}")
            holders.append((SUPPORTS[k], "support", room))
        else:
            state = draw(st.sampled_from(["open", "closed"]))
            lines.append(f"  {letter}: {{name: {CONTAINERS[k]}, kind: container, state: {state}}}")
            holders.append((CONTAINERS[k], "container", room))
    assume(holders)
    named = [cells[0] for cells in free]  # each room named by a cell no furniture covers
    # (name, kind, colour, the room it starts in)
    movables = [(f"{color} key", "key", color, door if chain else draw(st.integers(0, door)))
                for color, door in locks]  # fmt: skip
    if len(locks) < 2 and draw(st.integers(0, 3)) == 0:  # a spare key that opens nothing
        movables.append((f"{colors[0]} key", "key", colors[0], draw(st.integers(0, n - 1))))
    for thing in THINGS[: draw(st.integers(1, max(1, min(2, 3 - len(movables)))))]:
        room = draw(st.sampled_from([0, 2])) if chain else draw(st.integers(0, n - 1))
        movables.append((thing, "movable", "grey", room))
    start: dict[str, str] = {}  # thing -> its holder, '' on the floor
    listed: list[str] = []  # the holders in the order things were put on them
    for name, kind, color, room in draw(st.permutations(movables)):  # a stack's bottom first
        if not chain and draw(st.integers(0, 4)) == 0:
            room = draw(st.integers(0, n - 1))  # anywhere, sometimes behind its own door
        here = [h for h in holders if h[2] == room]
        if not here or (len(free[room]) > 1 and draw(st.integers(0, 3)) == 0):
            if len(free[room]) > 1:
                x, y = free[room].pop(draw(st.integers(0, len(free[room]) - 1)))
                letter = next(letters)
                grid[y][x] = letter
                lines.append(f"  {letter}: {{name: {name}, kind: {kind}, color: {color}}}")
                start[name] = ""
                continue
            here = [h for h in holders if h[2] <= room] or holders
        stacked = [h for h in here if h[0] in listed]
        holder = draw(st.sampled_from(stacked if stacked and draw(st.booleans()) else here))
        relation = "in" if holder[1] == "container" else "on"
        lines.append(f"  {name}: {{kind: {kind}, {relation}: {holder[0]}, color: {color}}}")
        start[name] = holder[0]
        listed.append(holder[0])
    objectives = []
    things = sorted(start, key=lambda t: (t.endswith(" key"), t))  # mostly a thing first
    if draw(st.integers(0, 4)) == 0:
        things = draw(st.permutations(things))  # sometimes a key to put somewhere
    count = draw(st.integers(1, max_objectives))
    for thing in things[:1] + draw(st.permutations(things[1:]))[: count - 1]:
        goals = [h for h in holders if h[0] != start[thing]]
        if goals:
            support, _, room = draw(st.sampled_from(sorted(goals, key=lambda h: -h[2])))
            objectives.append(f"  - {{object: {thing}, support: {support}, room: {ROOMS[room]}}}")
    assume(objectives)
    furniture = {(x, y) for y, row in enumerate(grid) for x, c in enumerate(row) if c in pieces}
    for letter in pieces:  # each piece of furniture has a free cell beside it
        assume(any(grid[y + dy][x + dx] not in "#" and (x + dx, y + dy) not in furniture
                   for y, row in enumerate(grid) for x, c in enumerate(row) if c == letter
                   for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))))  # fmt: skip
    agent_room = 0 if chain else draw(st.sampled_from([0, 0, *range(n)]))
    assume(free[agent_room])
    x, y = draw(st.sampled_from(free[agent_room]))
    grid[y][x] = "@"
    text = "\n".join(
        ["name: random home", "map: |", *(f"  {''.join(row)}" for row in grid), "rooms:"]
        + [f"  {ROOMS[i]}: [{x}, {y}]" for i, (x, y) in enumerate(named)]
        + ["objects:", *lines]
        + [f"agent: {{direction: {draw(st.sampled_from(['east', 'south', 'west', 'north']))}}}"]
        + ["task:", *objectives]
    )
    return text + "\n"


def load(text: str):
    """The scene of ``text``, or ``assume`` fails where furniture cuts a room or a door."""
    scene = parse_scene(text)
    assume(rooms_disconnected(scene) is None and door_blocked(scene) is None)
    return scene


def optimal_paths(dfa, start, limit: int):
    """(states, distance of each to the goal) of the states on the shortest solutions from
    ``start``, or None past ``limit`` states or where no goal is reached: breadth-first
    from the start through every state no farther than the nearest goal, then back from the
    goals over those states. A state on a shortest solution is as far from the goal as the
    rest of that solution, and every state of it is among those searched, so its distance
    is exact (where a bound must be admissible for A* to find the optimum)."""
    depth = {start: 0}
    layer, successors = [start], {}
    goal = 0 if dfa.is_goal(start) else None
    while layer and goal is None:
        following = []
        for state in layer:
            out = successors[state] = []
            for action in ACTIONS:
                after = dfa.step(state, action)
                if after == state:
                    continue
                out.append(after)
                if after not in depth:
                    if len(depth) >= limit:
                        return None
                    depth[after] = depth[state] + 1
                    following.append(after)
                    if dfa.is_goal(after):
                        goal = depth[after]
        layer = following
    if goal is None:
        return None
    before: dict = {}
    for state, out in successors.items():
        for after in out:
            before.setdefault(after, []).append(state)
    distance = {s: 0 for s, d in depth.items() if d == goal and dfa.is_goal(s)}
    frontier = deque(distance)
    while frontier:
        state = frontier.popleft()
        for previous in before.get(state, ()):
            if previous not in distance:
                distance[previous] = distance[state] + 1
                frontier.append(previous)
    on_paths = [s for s, d in distance.items() if depth[s] + d == goal]
    return on_paths, [distance[s] for s in on_paths]


def explore(dfa, start, limit: int):
    """(states, distance of each to the goal, None where none is reached) of every state
    reachable from ``start`` by any action, or None past ``limit`` states."""
    index = {start: 0}
    states, successors = [start], []
    for state in states:
        out = []
        for action in ACTIONS:
            after = dfa.step(state, action)
            if after == state:
                continue
            j = index.get(after)
            if j is None:
                if len(states) >= limit:
                    return None
                j = index[after] = len(states)
                states.append(after)
            out.append(j)
        successors.append(out)
    before: list[list[int]] = [[] for _ in states]
    for i, out in enumerate(successors):
        for j in out:
            before[j].append(i)
    distance: list[int | None] = [0 if dfa.is_goal(s) else None for s in states]
    frontier = deque(i for i, d in enumerate(distance) if d == 0)
    while frontier:
        j = frontier.popleft()
        for i in before[j]:
            if distance[i] is None:
                distance[i] = distance[j] + 1  # type: ignore[operator]
                frontier.append(i)
    return states, distance
