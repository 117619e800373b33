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
from taskdecomp.verify.jobs import Job, jobs_of, stack_tops

if TYPE_CHECKING:
    from taskdecomp.verify.bound import Bound

__all__ = ["objectives_bound", "placing_bound"]


def objectives_bound(bound: Bound, state: DFAState) -> int:
    """The largest of: the largest objective's goal-alone bound plus the takes and puts the
    others still need (one hand: each is its own action); and the best order of their puts
    (:func:`_orders`).

    An objective's goal-alone bound counts putting down what the hand holds before its
    thing is taken; where that is another objective's thing, the put may be that one's own,
    so it is counted once."""
    needs = [0 if m in state.held[h] else 1 + (state.carrying != m)
             for m, h in bound.places]  # fmt: skip
    total = sum(needs) if bound.apart else 0
    held = any(state.carrying == m for m, _ in bound.places)
    largest = max(
        part._goal_alone(state)
        + total
        - (need + int(held and state.carrying != m) if bound.apart else 0)
        for part, need, (m, _) in zip(bound.parts, needs, bound.places, strict=True)
    )
    return max(largest, placing_bound(bound, state, bound.places))


def placing_bound(bound: Bound, state: DFAState, places) -> int:
    """The best order of the carrying intervals (:func:`_orders`), with the toggles of the
    closed containers and doors on the way and the things on top of the jobs' things: for
    one objective or several.

    (A sum of each thing's carrying legs alone is no bound: a thing put down on a piece of
    furniture and taken again from its far side skips the walk round it.)"""
    left = [(m, h) for m, h in places if m not in state.held[h]]
    if not left:
        return 0
    jobs = jobs_of(bound, state, left)
    carrying = _orders(bound, state, jobs)
    return (carrying + _containers(bound, state, jobs, left) + _doors(bound, state, jobs, left)
            + stack_tops(state, jobs))  # fmt: skip


def _containers(bound: Bound, state: DFAState, jobs: list[Job], left) -> int:
    """A toggle for each closed container that a job's thing (a key's too) lies in or a thing
    goes into, each counted once."""
    dfa = bound.dfa
    if not dfa.container_switch:
        return 0
    shut = {h for _, h in left if bound._closed(state, h)}
    for job in jobs:
        holder = next((h for h, items in enumerate(state.held) if job.movable in items), None)
        if holder is not None and bound._closed(state, holder):
            shut.add(holder)
    return len(shut)


def _doors(bound: Bound, state: DFAState, jobs: list[Job], left) -> int:
    """A toggle for each door not open on the cheapest way to the farthest room the agent
    must still reach (the things' rooms and their holders', the keys' rooms), but for the
    doors the keys' jobs unlock: their toggles are counted there."""
    dfa = bound.dfa
    rooms = {bound.room_at(dfa.holders[h].cell) for _, h in left}
    rooms |= {bound.room_at(bound._where(state, dfa.movables[job.movable].name) or state.agent)
              for job in jobs}  # fmt: skip
    status = list(state.status)
    for job in jobs[len(left) :]:
        status[dfa.door_at[job.target]] = "open"
    toggles = bound._toggles(state, bound.room_at(state.agent), tuple(status))
    return max((toggles.get(room, 0) for room in rooms), default=0)


def _orders(bound: Bound, state: DFAState, jobs: list[Job]) -> int:
    """The cheapest order of the carrying intervals: one for each thing to put (from its last
    take to its put) and one for each key of a locked door the things need, chained
    (:func:`~taskdecomp.verify.jobs.jobs_of`: from the key's take to the toggle, then put
    down: more takes follow), each after the jobs it needs (the door opens before its thing
    is taken, and the hand holds one thing).

    A thing is either taken last where it lies now (the walk from where the interval
    before ended, or from the agent, to facing it, the leg on to its target, the take and
    the put or toggle), or moved first: an errand to facing it, a take and a drop, some
    time before its last interval (and after the jobs that open its way to it), which
    starts from where it was dropped. The walks on from a drop are at least those from the
    cells next to the thing's first place (the agent walked on from there), and the walk
    from the interval before the last one to facing its target is no longer than the two
    walks through the drop. The thing in hand starts the first interval, or is dropped and
    taken again. Anything else in hand is put down first."""
    dfa = bound.dfa
    carried = state.carrying
    busy = int(carried != -1 and all(carried != job.movable for job in jobs))
    where = [None if carried == job.movable else bound._where(state, dfa.movables[job.movable].name)
             for job in jobs]  # fmt: skip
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
        for j, (_, target, extra, access, needs) in enumerate(jobs):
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
                if all(phase[k] == 2 for k in access):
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
