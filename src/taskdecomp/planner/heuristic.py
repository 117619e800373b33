"""The quest planner's admissible heuristic: a lower bound on the commands left.

Holds:
    QuestBound -- mixed into :class:`~taskdecomp.planner.grounded.GroundedGame`: reads the
        grounded facts once (rooms, doors and passages, keys, the goals' things and holders)
        and bounds the commands a state still needs (``heuristic``).

The heuristic is admissible: each unmet goal fact ``in/on(o, h)`` needs its own put or
insert; each object of an unmet goal that is not in hand needs its own take; the player
must still reach every room where such an object or holder stands and the goal room, so it
needs at least as many 'go' commands as the door-graph distance to the farthest of them,
as a walk that crosses every door on every way to them (below), and as the carrying legs
(one hand: each goal object is carried from its room to its holder's on its own, after a
walk to the first); and the door commands on the cheapest way to the farthest of them, or
of the doors on every way to them, whichever is more: an 'open' per closed door; an
'unlock', an 'open' and, unless in hand, the key's 'take' per locked one, unless the task
moves that key itself. These are disjoint
kinds of command, so the sum never overestimates the remaining plan, and A* (which reopens a
state reached more cheaply) returns a shortest plan.

Passages. A room cut into zones (:mod:`taskdecomp.scene.zones`) joins its zones by open
passages: a way of one 'go' and no door command, counted as a door always open.

Doors on every way. A door whose removal from the door graph cuts the player's room from a
place the player must reach (a bridge) lies on every way there, so every plan passes it: its
door commands are counted once each, summed over all such doors of all such places. The
bridges form a tree, so the walk crosses each of them at least once and each not on the way
to where it ends at least twice: at least twice their number less the most on the way to
one place (on a house whose doors form a tree every door is a bridge). When such a door is
locked and its key not in hand (and not moved by the task), the key's place must be reached
too, to take it: it joins the places to reach, and so on for the doors on every way to it
(a key behind a locked door whose key is in a drawer behind another).
"""

from __future__ import annotations

from taskdecomp.scene.geometry import cheapest

__all__ = ["PASSAGE", "QuestBound"]

#: how the heuristic names an open passage between two zones of a room
PASSAGE = "passage:"


class QuestBound:
    """The heuristic's tables and the bound itself (see the module docstring)."""

    facts: list
    index: dict
    goal: int

    def _prepare_heuristic(self) -> None:
        facts = self.facts
        name = lambda v: v.name  # noqa: E731
        self._room_fact: dict[str, int] = {}
        links: dict[str, set[str]] = {}
        static_room: dict[str, str] = {}
        self._doors: list[tuple[str, str, str]] = []  # (room, door, room) both ways
        status: dict[tuple[str, str], int] = {}  # (open|closed|locked, door) -> fact bit
        keys: dict[str, str] = {}  # door -> its key
        in_hand: dict[str, int] = {}  # object -> the bit of in(object, I)
        for i, f in enumerate(facts):
            args = [name(a) for a in f.arguments]
            if f.name == "in" and args[1:] == ["I"]:
                in_hand[args[0]] = i
            elif f.name == "at" and args[0] == "P":
                self._room_fact[args[1]] = i
            elif f.name == "link":
                links.setdefault(args[0], set()).add(args[2])
                self._doors.append((args[0], args[1], args[2]))
            elif f.name == "at" and args[0][0] in "cs":
                static_room[args[0]] = args[1]
            elif f.name in ("open", "closed", "locked") and args[0][0] == "d":
                status[f.name, args[0]] = i
            elif f.name == "match":
                keys[args[1]] = args[0]
        # the open passages between zones of one room (taskdecomp.scene.zones): a way with
        # no door, one 'go' and no door command, as a door always open
        joined = {frozenset((here, there)) for here, _, there in self._doors}
        for f in facts:
            pair = frozenset(a.name for a in f.arguments)
            if f.name in ("north_of", "south_of", "east_of", "west_of") and pair not in joined:
                joined.add(pair)
                a, b = sorted(pair)
                for here, there in ((a, b), (b, a)):
                    links.setdefault(here, set()).add(there)
                    self._doors.append((here, f"{PASSAGE}{a}|{b}", there))
        self._status = status
        self._keys = set(keys.values())
        # what the door costs read of a state: the doors' status and the keys in hand
        self._door_mask = sum(1 << bit for bit in status.values())
        self._door_mask |= sum(1 << in_hand[k] for k in keys.values() if k in in_hand)
        self._door_cache: dict[tuple[str, int], dict[str, int]] = {}
        self._key_held = {door: in_hand.get(key, -1) for door, key in keys.items()}
        self._rooms = sorted(self._room_fact)
        self._distance = {room: _distances(room, links) for room in self._rooms}
        goal_facts = [facts[i] for i in range(len(facts)) if self.goal >> i & 1]
        self._goal_room = next((name(f.arguments[1]) for f in goal_facts if f.name == "at"), None)
        self._goals = []  # (goal fact bit, object, holder's room, held bit, {fact bit: room})
        for f in goal_facts:
            if f.name not in ("in", "on"):
                continue
            obj, holder = name(f.arguments[0]), name(f.arguments[1])
            held = in_hand.get(obj, -1)
            places = {}
            for i, g in enumerate(facts):
                args = [name(a) for a in g.arguments]
                if args[:1] == [obj] and g.name in ("at", "in", "on") and args[1] != "I":
                    places[i] = args[1] if g.name == "at" else static_room.get(args[1])
            self._goals.append((self.index[f], obj, static_room.get(holder), held, places))
        # a key the task itself moves: its take is counted with the goal objects' already
        goal_objects = {g[1] for g in self._goals}
        self._goal_key_doors = {door for door, key in keys.items() if key in goal_objects}
        # where each lock's key may lie: {fact bit: room}
        self._key_places = {
            door: {
                i: g.arguments[1].name if g.name == "at" else static_room.get(g.arguments[1].name)
                for i, g in enumerate(facts)
                if g.name in ("at", "in", "on")
                and g.arguments[0].name == key
                and g.arguments[1].name != "I"
            }
            for door, key in keys.items()
        }
        self._bridges, self._side = _bridges(self._rooms, self._doors)
        self._ways: dict[str, list[tuple[str, str]]] = {}  # room -> (door, room) out of it
        for here, door, there in self._doors:
            self._ways.setdefault(here, []).append((door, there))
        self._prepare_doors()

    def player_room(self, state: int) -> str | None:
        for room in self._rooms:
            if state >> self._room_fact[room] & 1:
                return room
        return None

    def heuristic(self, state: int) -> int:
        room = self.player_room(state)
        if room is None:
            return 0
        must_visit = {self._goal_room} if self._goal_room else set()
        distance = self._distance[room]
        puts = takes = legs = 0
        approach: int | None = None  # the walk to the first goal object not in hand
        holding_one = False
        for bit, _obj, holder_room, held, places in self._goals:
            if state >> bit & 1:
                continue
            puts += 1
            must_visit.add(holder_room)
            if held >= 0 and state >> held & 1:
                holding_one = True
                legs += distance.get(holder_room, 0) if holder_room else 0
                continue
            takes += 1
            where = next((r for i, r in places.items() if state >> i & 1), None)
            must_visit.add(where)
            if where is not None and holder_room is not None:
                legs += self._distance[where].get(holder_room, 0)
                near = distance.get(where, 0)
                approach = near if approach is None else min(approach, near)
        rooms = [r for r in must_visit if r]
        # one hand: each goal object is carried on its own from its room to its holder's
        carried = legs + (0 if holding_one or approach is None else approach)
        walk_b, doors_b, rooms = self._bridge_bounds(state, room, rooms)
        walk = max(walk_b, max((distance.get(r, 0) for r in rooms), default=0))
        door_key = (room, state & self._door_mask)
        costs = self._door_cache.get(door_key)
        if costs is None:
            costs = self._door_cache[door_key] = self._door_costs(state, room)
        doors = max(doors_b, max((costs.get(r, 0) for r in rooms), default=0))
        return puts + takes + max(walk, carried) + doors

    def _bridge_bounds(self, state: int, room: str, rooms: list[str]):
        """The doors on every way from ``room`` to the ``rooms`` (bridges of the door graph),
        with the places of the keys of those locked and not in hand added to the rooms, and
        of the keys of the bridges on the ways to those, until none is added: the walk is at
        least twice the bridges less the most on the way to one place (the walk need not
        come back from its last), and each bridge's door commands are needed once."""
        side, bridges = self._side, self._bridge_info
        here = side[room]
        targets, used = list(rooms), 0
        frontier = list(rooms)
        while frontier:
            new = (here ^ side[frontier.pop()]) & ~used
            used |= new
            while new:
                low = new & -new
                new ^= low
                place = _key_room(state, bridges[low.bit_length() - 1])
                if place is not None and place not in targets:
                    targets.append(place)
                    frontier.append(place)
        most = max(((here ^ side[t]).bit_count() for t in targets), default=0)
        walk = 2 * used.bit_count() - most
        doors = 0
        while used:
            low = used & -used
            doors += _door_step(state, bridges[low.bit_length() - 1])
            used ^= low
        return walk, doors, targets

    def _key_place(self, state: int, door: str) -> str | None:
        """The room of the key a locked ``door`` still needs fetched, else None."""
        return _key_room(state, self._door_info[door])

    def _door_step(self, state: int, door: str) -> int:
        """The door commands a pass through ``door`` needs now (:func:`_door_step`)."""
        return _door_step(state, self._door_info[door])

    def _prepare_doors(self) -> None:
        """Each door's (and passage's) :data:`DoorInfo`, by name and by bridge."""
        status = self._status
        self._door_info: dict[str, DoorInfo] = {}
        for _, door, _ in self._doors:
            self._door_info[door] = (
                door.startswith(PASSAGE),
                status.get(("locked", door), -1),
                status.get(("open", door), -1),
                self._key_held.get(door, -1),
                door in self._goal_key_doors,
                tuple(self._key_places.get(door, {}).items()),
            )
        self._bridge_info = [self._door_info[door] for door in self._bridges]

    def _door_costs(self, state: int, start: str) -> dict[str, int]:
        """Room -> the fewest door commands on a way there from ``start``: an 'open' per
        closed door, and for a locked one its 'unlock', its 'open' and, unless its key is in
        hand, the key's 'take' (Dijkstra; not a 'go', nor a put or take of a goal object)."""

        info, ways = self._door_info, self._ways

        def edges(room: str):
            return [(there, _door_step(state, info[door])) for door, there in ways.get(room, ())]

        return cheapest(start, edges)


#: what the bounds read of a door or passage: (a passage, the bit of locked(door) or -1, of
#: open(door) or -1, of its key in hand or -1, whether the task moves its key, and the
#: places its key may lie: (fact bit, room) each)
DoorInfo = tuple[bool, int, int, int, bool, tuple[tuple[int, str | None], ...]]


def _door_step(state: int, info: DoorInfo) -> int:
    """The door commands a pass through a door needs now: none if open (or a passage), an
    'open' if closed; 'unlock', 'open' and, unless its key is in hand (or moved by the
    task), the key's 'take' if locked."""
    passage, locked, opened, held, moved, _ = info
    if passage:
        return 0
    if locked >= 0 and state >> locked & 1:
        return 2 if moved or (held >= 0 and state >> held & 1) else 3
    return 0 if opened >= 0 and state >> opened & 1 else 1


def _key_room(state: int, info: DoorInfo) -> str | None:
    """The room of the key a locked door still needs fetched, else None."""
    _, locked, _, held, moved, places = info
    if locked < 0 or not state >> locked & 1 or moved or (held >= 0 and state >> held & 1):
        return None
    return next((room for bit, room in places if state >> bit & 1), None)


def _bridges(rooms: list[str], doors: list[tuple[str, str, str]]):
    """The doors (and passages) whose removal cuts the door graph, and per room a bit mask
    of the bridges it lies on the first side of: a bridge separates two rooms exactly when
    their masks differ at its bit."""
    names = sorted({door for _, door, _ in doors})
    bridges: list[str] = []
    side = dict.fromkeys(sorted(set(rooms) | {a for a, _, _ in doors}), 0)
    for door in names:
        ends = [(a, b) for a, d, b in doors if d == door]
        start = ends[0][0]
        found, frontier = {start}, [start]
        while frontier:
            here = frontier.pop()
            for a, d, b in doors:
                if a == here and d != door and b not in found:
                    found.add(b)
                    frontier.append(b)
        if ends[0][1] in found:
            continue  # another way round: not a bridge
        bit = 1 << len(bridges)
        bridges.append(door)
        for room in found:
            side[room] |= bit
    return bridges, side


def _distances(start: str, links: dict[str, set[str]]) -> dict[str, int]:
    """Room -> the fewest 'go' commands from ``start``."""
    return cheapest(start, lambda room: ((other, 1) for other in sorted(links.get(room, ()))))
