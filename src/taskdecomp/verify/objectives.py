"""The bound of a final state of several objectives, for verify's A*
(:class:`~taskdecomp.verify.bound.Bound`).

Holds:
    objectives_bound -- an admissible estimate of the actions left until every objective's
        thing is in place.

One hand carries one thing: between an objective's last take and its put the agent holds
it, so the puts come in some order, and each objective's last take falls after the put
before it. Every estimate here counts actions of distinct kinds (forward moves, takes,
puts and drops, toggles), each kind at least as often as any solution needs.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from taskdecomp.verify.dfa import DFAState

if TYPE_CHECKING:
    from taskdecomp.verify.bound import Bound

__all__ = ["objectives_bound", "placing_bound"]


def objectives_bound(bound: Bound, state: DFAState) -> int:
    """The largest of: the largest objective's goal-alone bound plus the takes and puts the
    others still need (one hand: each is its own action); the carrying legs of all of them
    (:func:`_legs`); and the best order of their puts (:func:`_orders`)."""
    needs = [0 if m in state.held[h] else 1 + (state.carrying != m)
             for m, h in bound.places]  # fmt: skip
    total = sum(needs) if bound.apart else 0
    largest = max(
        part._goal_alone(state) + total - (need if bound.apart else 0)
        for part, need in zip(bound.parts, needs, strict=True)
    )
    return max(largest, placing_bound(bound, state, bound.places, legs=True))


def placing_bound(bound: Bound, state: DFAState, places, legs: bool = False) -> int:
    """The best order of the carrying intervals (:func:`_orders`), or with ``legs`` the
    carrying legs (:func:`_legs`) where they are more, with the toggles of the closed
    containers and doors on the way: for one objective or several."""
    left = [(m, h) for m, h in places if m not in state.held[h]]
    if not left:
        return 0
    carrying = _orders(bound, state, left)
    if legs:
        carrying = max(carrying, _legs(bound, state, left))
    return carrying + _containers(bound, state, left) + _doors(bound, state, left)


def _containers(bound: Bound, state: DFAState, left) -> int:
    """A toggle for each closed container that one of the things lies in or goes into,
    each counted once."""
    dfa = bound.dfa
    shut = {h for _, h in left if bound._closed(state, h)}
    for m, _ in left:
        holder = next((h for h, items in enumerate(state.held) if m in items), None)
        if holder is not None and bound._closed(state, holder):
            shut.add(holder)
    return len(shut) if dfa.container_switch else 0


def _doors(bound: Bound, state: DFAState, left) -> int:
    """A toggle for each door not open on the cheapest way to the farthest room the agent
    must still reach: the things' rooms and their holders'."""
    dfa = bound.dfa
    rooms = {dfa.scene.room_of(dfa.holders[h].cell) for _, h in left}
    rooms |= {dfa.scene.room_of(where) for m, _ in left
              if (where := bound._where(state, dfa.movables[m].name)) is not None}  # fmt: skip
    toggles = bound._toggles(state, dfa.scene.room_of(state.agent))
    return max((toggles.get(room, 0) for room in rooms), default=0)


def _legs(bound: Bound, state: DFAState, left) -> int:
    """Each thing is carried on its own: the forward moves made holding it are at least the
    walk from the cells next to it to facing its holder (a drop and a take again, two
    actions of their own, shift it by at most two cells), and the moves before the first
    take at least the walk to the nearest; with each thing's take and put."""
    dfa = bound.dfa
    total, approach, holding = 0, None, False
    for m, h in left:
        target = dfa.holders[h].cell
        total += 1  # the put
        if state.carrying == m:
            holding = True
            total += bound.walk(state, target)
            continue
        where = bound._where(state, dfa.movables[m].name)
        total += 1 + bound._leg(where, target)  # the take, the leg
        walk = bound.walk(state, where)
        approach = walk if approach is None else min(approach, walk)
    return total + (0 if holding or approach is None else approach)


def _orders(bound: Bound, state: DFAState, left) -> int:
    """The cheapest order of the carrying intervals: one for each thing to put (from its last
    take to its put) and one for each key of a locked door a thing must cross (from its
    take to the toggle, then put down: more takes follow), which comes before those
    things' last intervals (the door opens before they cross, and the hand holds one thing).

    A thing is either taken last where it lies now (the walk from where the interval
    before ended, or from the agent, to facing it, the leg on to its target, the take and
    the put or toggle), or moved first: an errand to facing it, a take and a drop, some
    time before its last interval, which starts from where it was dropped. The walks on
    from a drop are at least those from the cells next to the thing's first place (the
    agent walked on from there), and the walk from the interval before the last one to
    facing its target is no longer than the two walks through the drop. The thing in hand
    starts the first interval, or is dropped and taken again. Anything else in hand is put
    down first."""
    dfa = bound.dfa
    keys = _keys(bound, state, left)
    # a thing's job needs the keys of the doors it crosses first; a key's job needs nothing
    jobs = [(m, dfa.holders[h].cell, 0,
             frozenset(len(left) + k for k, key in enumerate(keys) if i in key[3]))
            for i, (m, h) in enumerate(left)]  # fmt: skip
    jobs += [(m, door, extra, frozenset()) for m, door, extra, _ in keys]
    carried = state.carrying
    busy = int(carried != -1 and all(carried != m for m, *_ in jobs))
    where = [None if carried == m else bound._where(state, dfa.movables[m].name)
             for m, *_ in jobs]  # fmt: skip
    # after the first interval the agent stands at a thing or a target, so the rest of an
    # order depends on the jobs and where their things are alone: one table per such world
    # serves every pose of the agent in it
    world = (carried, tuple(jobs), tuple(where))
    table = bound.orders.get(world)
    if table is None:
        table = bound.orders[world] = {}

    def moves(phase: tuple, previous):
        """(cost, phase after, where the agent is then) of each next interval or errand;
        a phase per job: 0 not started, 1 errand made, 2 done."""
        first = previous is None
        for j, (_, target, extra, needs) in enumerate(jobs):
            if phase[j] == 2:
                continue
            ready = all(phase[k] == 2 for k in needs)
            done, errand = phase[:j] + (2,) + phase[j + 1 :], phase[:j] + (1,) + phase[j + 1 :]
            if where[j] is None:  # in hand: put or toggled first, or dropped and taken again
                if ready:
                    finish = 1 if first and phase[j] == 0 else 3
                    yield walk(previous, target) + finish + extra, done, target
            elif phase[j] == 0:
                if ready:
                    leg = walk(previous, where[j]) + bound._leg(where[j], target)
                    yield leg + 2 + extra, done, target
                yield walk(previous, where[j]) + 2, errand, where[j]
            elif ready:
                yield walk(previous, target) + 2 + extra, done, target

    def walk(previous, cell) -> int:
        return bound.walk(state, cell) if previous is None else bound._leg(previous, cell)

    def rest(phase: tuple, previous) -> int:
        known = table.get((phase, previous))
        if known is None:
            if all(p == 2 for p in phase):
                known = 0
            else:
                known = min(step + rest(after, point)
                            for step, after, point in moves(phase, previous))  # fmt: skip
            table[(phase, previous)] = known
        return known

    start = (0,) * len(jobs)
    return busy + min(step + rest(after, point) for step, after, point in moves(start, None))


def _keys(bound: Bound, state: DFAState, left) -> list:
    """The key intervals: (key, door cell, 1 for the drop after the toggle, the jobs of
    the things whose last intervals come after), for each door still locked that one of the things
    must cross (it is the one way between their sides) whose key opens no other such door
    and is not itself a thing to put."""
    dfa = bound.dfa
    scene = dfa.scene
    names = {dfa.movables[m].name for m, _ in left}
    found = []
    for door, key, sides in bound.locks:
        if key in bound.shared_keys or key in names:
            continue
        if state.status[dfa.switch_index[door.name]] != "locked":
            continue
        crossing = set()
        for index, (m, h) in enumerate(left):
            where = bound._where(state, dfa.movables[m].name) or state.agent
            start, end = scene.room_of(where), scene.room_of(dfa.holders[h].cell)
            if start is not None and end is not None and sides.get(start) != sides.get(end):
                crossing.add(index)
        if crossing:
            found.append((dfa.movable_index[key], door.cell, 1, frozenset(crossing)))
    return found
