"""The admissible estimate of the actions left, for verify's A* (:mod:`taskdecomp.verify.search`).

Holds:
    Bound -- with sub-tasks, without them (the goal alone), and with a task spec.
"""

from __future__ import annotations

from taskdecomp.planner.subtasks import SubTask
from taskdecomp.scene.geometry import cheapest
from taskdecomp.simulator.navigation import actions_to_face
from taskdecomp.verify.dfa import VECTORS, DFAState, SceneDFA
from taskdecomp.verify.objectives import objectives_bound, placing_bound

__all__ = ["Bound"]


class Bound:
    """An admissible estimate of the actions left to the goal (A* reopens a state reached
    more cheaply, so admissible is enough for its optimum).

    With a task spec: the spec automaton's distance to acceptance (each letter on the way is
    one more state, so one more action), and for a final state of several objectives the
    largest of the objectives' goal-alone bounds below (each must hold at the end, and each
    bound ignores the others' things); with sub-tasks, the larger of that and theirs.

    Walks count turns and forward moves from the agent's pose to one facing a target
    (:func:`~taskdecomp.simulator.navigation.actions_to_face`, with doors crossable and
    movables ignored, so never more than the real walk).

    With sub-tasks: one manipulation for each sub-task left, plus the walks from the agent
    to the current sub-task's target and on through the later ones' targets in order (the
    door or container, the holder or cell of the object to take, the support or container
    to put into; :meth:`_chain`).

    The goal alone: 0 once the object is on its support (only a walk to the room can be
    left); else the object needs a put, a toggle for each door not open on the fewest-such
    way to the object's room and to the support's (the larger of the two), and a take
    unless held,
    the walk to face it, and from there the walk to face the support (from the cell next to
    the object nearest to the support: the agent takes it facing it from one of them); a held
    object needs the walk to face the support and the put. A take falls by at most one (its
    own action: the agent stands next to the object), and dropping a held object in front
    keeps the estimate within one of what it was, since the object then lies next to the
    agent, whose neighbours are within two moves of the object's.
    """

    @classmethod
    def of(cls, dfa: SceneDFA, subtasks: tuple[SubTask, ...] | None) -> Bound:
        """The bound of ``dfa`` and ``subtasks``, built once: its fields and estimates serve
        the searches from every start direction."""
        key = None if subtasks is None else tuple(subtasks)
        if key not in dfa.bounds:
            dfa.bounds[key] = cls(dfa, subtasks)
        return dfa.bounds[key]

    def __init__(self, dfa: SceneDFA, subtasks: tuple[SubTask, ...] | None) -> None:
        self.dfa, self.subtasks = dfa, subtasks
        self.fields: dict = {}
        self.legs: dict = {}
        self.toggles: dict = {}
        self.orders: dict = {}  # objectives._orders' estimates
        self.memo: dict = {}
        self.support = dfa.scene.object(dfa.task.support).cell
        self.locks = self._locks()
        self.door_rooms = {o.cell: dfa.scene.door(o.name).rooms[0] for o in dfa.scene.door_objects}
        unlocking = [key for _, key, _ in self.locks]
        self.shared_keys = {k for k in unlocking if unlocking.count(k) > 1}  # several doors
        self.goal_place = [(dfa.goal_object, dfa.goal_support)]
        # a final state of several objectives: each one's goal-alone bound, on the same state
        # layout (the scene is the same), and the largest of them
        reach = dfa.spec.reach if dfa.spec is not None else None
        self.parts = [Bound(SceneDFA(dfa.scene, task), None) for task in reach or ()]
        for part in self.parts:
            # one scene: its walking fields, legs and door toggles serve every part
            part.fields, part.legs, part.toggles = self.fields, self.legs, self.toggles
        keys = {k.name for k in dfa.scene.keys}
        # the other objectives' takes and puts are actions of their own, apart from all an
        # objective's bound counts, unless a key is one of them (its take is counted there)
        self.apart = not any(task.object in keys for task in reach or ())
        self.places = [(dfa.movable_index[t.object], dfa.holder_index[t.support])
                       for t in reach or ()]  # fmt: skip

    def _locks(self) -> list:
        """(door object, its key's name, room -> the side of the door it is on) for each door
        that starts locked and whose key is not the task's object; the sides only where the
        door is the one way between them (else the rooms all get the same side)."""
        scene = self.dfa.scene
        keys = {k.color: k.name for k in scene.keys}
        found = []
        for door_object in scene.door_objects:
            key = keys.get(door_object.color)
            if door_object.state != "locked" or key is None or key == self.dfa.task.object:
                continue
            door = scene.door(door_object.name)
            side = {door.rooms[0]: 0}
            frontier = [door.rooms[0]]
            while frontier:
                room = frontier.pop()
                for other in scene.doors:
                    if other.name == door.name or room not in other.rooms:
                        continue
                    there = other.rooms[1] if other.rooms[0] == room else other.rooms[0]
                    if there not in side:
                        side[there] = 0
                        frontier.append(there)
            sides = {r.name: side.get(r.name, 1) for r in scene.rooms}
            found.append((door_object, key, sides))
        return found

    def room_at(self, cell) -> str | None:
        """The room of ``cell``; for a door's cell, the first of the rooms it joins (the
        agent stands there only with the door open, and every other door the one way
        between two sides has both of this one's rooms on one side)."""
        room = self.dfa.scene.room_of(cell)
        if room is None and cell in self.door_rooms:
            return self.door_rooms[cell]
        return room

    def field(self, cell):
        """(cell, direction) -> the fewest moves to face ``cell``
        (:func:`~taskdecomp.simulator.navigation.actions_to_face`)."""
        if cell not in self.fields:
            self.fields[cell] = actions_to_face(self.dfa.scene, cell)
        return self.fields[cell]

    def walk(self, state: DFAState, target) -> int:
        """The fewest moves from the agent's pose to one facing ``target``."""
        return self.field(target).get((state.agent, state.direction), 0)

    def _where(self, state: DFAState, name: str):
        """The cell of a movable (its holder's when held), None when carried."""
        m = self.dfa.movable_index[name]
        if state.carrying == m:
            return None
        floor = state.floor[m]
        if floor is not None:
            return floor
        return next(self.dfa.holders[h].cell for h, items in enumerate(state.held) if m in items)

    def _closed(self, state: DFAState, holder: int) -> int:
        """1 when holder ``holder`` is a closed container (a toggle before using it)."""
        switch = self.dfa.container_switch.get(holder)
        return int(switch is not None and state.status[switch] == "closed")

    def _shut(self, state: DFAState, name: str) -> int:
        """1 when the movable ``name`` lies in a closed container, else 0."""
        m = self.dfa.movable_index[name]
        holder = next((h for h, items in enumerate(state.held) if m in items), None)
        return 0 if holder is None else self._closed(state, holder)

    def __call__(self, state: DFAState, done: int) -> int:
        key = (state, done)
        known = self.memo.get(key)
        if known is None:
            known = self.memo[key] = self._estimate(state, done)
        return known

    def _estimate(self, state: DFAState, done: int) -> int:
        spec = self.dfa.spec
        if spec is not None:  # each letter on the way to acceptance is one more state
            if state.spec in spec.automaton.accepting:
                return 0  # a goal, whatever holds now (the spec's acceptance may be for good)
            left = spec.automaton.distance[state.spec] or 0
            if self.parts:  # all objectives must hold at once: each one's bound is a bound
                left = max(left, objectives_bound(self, state))
            return max(left, self._subtasks_left(state, done)) if self.subtasks else left
        if self.subtasks:
            return self._subtasks_left(state, done)
        return max(self._goal_alone(state), placing_bound(self, state, self.goal_place))

    def _subtasks_left(self, state: DFAState, done: int) -> int:
        """One manipulation for each sub-task left, and the walks between their targets in
        order (see :meth:`_chain`)."""
        subtasks = self.subtasks or ()
        if done >= len(subtasks):
            return 0
        return len(subtasks) - done + self._chain(state, subtasks[done:])

    def _chain(self, state: DFAState, subtasks) -> int:
        """The forward moves of any way through ``subtasks`` in order: each is completed
        facing its target (the door or container, the holder or cell of the thing to take,
        the support or container to put into), so the moves from completing one to facing
        the next are at least the walk from the cells next to the first target to facing
        the second (:func:`_least_next_to`), and the first's at least the agent's walk to
        it. Where a thing will lie is known until a sub-task drops it on the floor; a target
        not known is skipped, which keeps a lower bound: the walk from the cells next to
        the target before it to the one after is no longer than the two legs through it."""
        scene = self.dfa.scene
        where: dict = {}
        total, previous = 0, None
        for sub in subtasks:
            target = None
            if sub.verb in ("open", "close"):
                target = scene.object(sub.object).cell
            elif sub.verb in ("put", "insert") and sub.target:
                target = scene.object(sub.target).cell
            elif sub.verb == "take":
                target = (
                    where[sub.object] if sub.object in where else self._where(state, sub.object)
                )
            if sub.verb in ("put", "insert", "drop"):
                where[sub.object] = target  # None: dropped somewhere on the floor
            if target is None:
                continue
            if previous is None:
                total += self.walk(state, target)
            else:
                total += self._leg(previous, target)
            previous = target
        return total

    def _leg(self, start, target) -> int:
        """The fewest moves from a pose facing ``start`` (after a manipulation there) to
        one facing ``target``."""
        key = (start, target)
        known = self.legs.get(key)
        if known is None:
            holder = self.dfa.holder_at.get(start)
            piece = (start,) if holder is None else self.dfa.holders[holder].covers
            known = self.legs[key] = _least_next_to(self.field(target), piece)
        return known

    def _goal_alone(self, state: DFAState) -> int:
        dfa = self.dfa
        if dfa.goal_object in state.held[dfa.goal_support]:
            return 0  # in place already: what is left is a walk, bounded below by nothing
        where = self._where(state, self.dfa.task.object)
        here = dfa.scene.room_of(state.agent)
        toggles = self._toggles(state, here)
        support_room = dfa.scene.room_of(self.support)
        shut = self._closed(state, dfa.goal_support)  # a closed container to put into
        if where is None:
            estimate = (self.walk(state, self.support) + 1 + toggles.get(support_room, 0)
                        + shut)  # fmt: skip
            # held: to cross a locked door it is put down, and later taken again and put
            return max(estimate, self._keys_first(state, here, support_room, 4))
        # from where the object is taken (facing it from a cell next to it) to the support
        onward = self._leg(where, self.support)
        object_room = dfa.scene.room_of(where)
        doors = max(toggles.get(object_room, 0), toggles.get(support_room, 0))
        shut += self._shut(state, dfa.task.object)  # and the one it is taken from
        # with one hand, whatever is carried is put down before the object is taken
        busy = int(state.carrying != -1)
        estimate = self.walk(state, where) + 1 + onward + 1 + doors + shut + busy
        # a locked door to cross: past it, the key is put down (one hand), the object taken
        # and put; the object cannot be in hand at the toggle, the key is
        return max(estimate, self._keys_first(state, here, object_room, 3),
                   self._keys_first(state, object_room, support_room, 3))  # fmt: skip

    def _keys_first(self, state: DFAState, start, end, after: int) -> int:
        """For each locked door every way from room ``start`` to room ``end`` crosses: the
        walk to face its key (unless held), the pickup, the walk on to face the door, the
        toggle, and the ``after`` manipulations the task still needs past it; the largest of
        these (0 when no door applies): each is a part of any way to the goal."""
        dfa = self.dfa
        largest = 0
        if start is None or end is None:  # in a doorway: no room to tell the side of
            return 0
        for door, key, sides in self.locks:
            if state.status[dfa.switch_index[door.name]] != "locked":
                continue
            if sides.get(start) == sides.get(end):
                continue
            where = self._where(state, key)
            if where is None:  # the key in hand
                walk = self.walk(state, door.cell)
            else:
                walk = self.walk(state, where) + 1 + self._leg(where, door.cell)
                walk += self._shut(state, key)
            largest = max(largest, walk + 1 + after)
        return largest

    def _toggles(self, state: DFAState, start, status: tuple[str, ...] | None = None) -> dict:
        """Room -> the fewest doors not open on a way from ``start`` (each needs a toggle, a
        manipulation apart from the moves, the take and the put counted beside it); with
        ``status``, the doors' and containers' status read from it instead."""
        if start is None:
            return {}
        status = state.status if status is None else status
        key = (status, start)
        known = self.toggles.get(key)
        if known is not None:
            return known
        dfa = self.dfa

        def edges(room):
            for door in dfa.scene.doors:
                if room in door.rooms:
                    other = door.rooms[1] if door.rooms[0] == room else door.rooms[0]
                    yield other, int(status[dfa.switch_index[door.name]] != "open")

        known = self.toggles[key] = cheapest(start, edges)
        return known


def _least_next_to(field: dict, piece) -> int:
    """The least value of a pose field over the poses facing a cell of ``piece`` (one cell,
    or the cells a piece of furniture covers) from a cell next to it (0: none): where the
    agent stands after a manipulation there."""
    return min((field[pose] for x, y in piece for direction, (dx, dy) in enumerate(VECTORS)
                if (pose := ((x - dx, y - dy), direction)) in field),
               default=0)  # fmt: skip
