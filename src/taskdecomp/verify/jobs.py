"""The carrying jobs of the goal alone's bound, keys chained through the locked doors, for
verify's A* (:func:`taskdecomp.verify.objectives.placing_bound`).

Holds:
    Job -- one carrying interval some solution cannot do without: a thing from where it
        lies to its holder, or a key to its door; and the jobs that must be done first.
    jobs_of -- the things' jobs and those of every key they need, chained: a key behind
        another locked door needs that door's key first.
    stack_tops -- the takes and drops of what lies on top of a job's thing.

A door that starts locked and is the one way between two sides of the home (``Bound.locks``)
splits the cells in two. A thing that lies on the agent's far side cannot be taken until the
door is unlocked: it cannot come across while the door is locked, and the agent cannot
reach it (a cell next to it is on its side, or the door's own cell, passable once open).
One that lies on one side and must end on the other crosses the door, and the key is in
hand at the unlocking, so the door opens before its last take (the hand holds the thing
from then to its put). A key is a thing whose end is the door it opens; its own door does not
count. Every key so needed is a job too, with its own needs: the office key before the
garage key that lies in the office, before the hammer in the workshop behind the garage.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

from taskdecomp.scene.model import Cell
from taskdecomp.verify.dfa import DFAState

if TYPE_CHECKING:
    from taskdecomp.verify.bound import Bound

__all__ = ["Job", "jobs_of", "stack_tops"]


class Job(NamedTuple):
    movable: int
    #: the holder's cell for a thing, the door's for a key
    target: Cell
    #: 1 for a key: put down after the unlocking (another take follows: the job needing it)
    extra: int
    #: the jobs done (their key's door unlocked) before any take of this one's thing
    access: frozenset[int]
    #: and before its last take
    needs: frozenset[int]


def jobs_of(bound: Bound, state: DFAState, left) -> list[Job]:
    """The jobs of the things to put, ``left`` ((movable, holder) pairs), first, then one per
    key they need, chained (see the module's docstring). A key that opens several doors, or
    is itself a thing to put, is no job; nor is a door already unlocked. Where the needs go
    round in a circle (no solution from here), none is kept."""
    dfa = bound.dfa
    names = {dfa.movables[m].name for m, _ in left}
    locks = [(door, dfa.movable_index[key], sides) for door, key, sides in bound.locks
             if key not in bound.shared_keys and key not in names
             and state.status[dfa.switch_index[door.name]] == "locked"]  # fmt: skip
    agent = bound.room_at(state.agent)
    # (movable, where it lies, its end, its own lock or None)
    items: list[tuple[int, Cell, Cell, int | None]] = [
        (m, _at(bound, state, m), dfa.holders[h].cell, None) for m, h in left
    ]
    access: list[set[int]] = []
    needs: list[set[int]] = []
    chosen: dict[int, int] = {}  # lock -> the index of its key's job
    index = 0
    while index < len(items):
        _, place, end, own = items[index]
        here, there = bound.room_at(place), bound.room_at(end)
        access.append(set())
        needs.append(set())
        for lock, (door, key, sides) in enumerate(locks):
            if lock == own or None in (agent, here, there):
                continue
            reach = sides[agent] != sides[here]
            if not reach and sides[here] == sides[there]:
                continue
            if lock not in chosen:
                chosen[lock] = len(items)
                items.append((key, _at(bound, state, key), door.cell, lock))
            (access if reach else needs)[index].add(chosen[lock])
        index += 1
    if _circular(needs, access):
        access = needs = [set() for _ in items]
    return [Job(m, end, int(own is not None), frozenset(a), frozenset(a | n))
            for (m, _, end, own), a, n in zip(items, access, needs, strict=True)]  # fmt: skip


def _at(bound: Bound, state: DFAState, m: int) -> Cell:
    """The cell of movable ``m`` (its holder's), the agent's when carried."""
    return bound._where(state, bound.dfa.movables[m].name) or state.agent


def _circular(needs: list[set[int]], access: list[set[int]]) -> bool:
    """Whether some job needs itself, through the others."""
    graph = [a | n for a, n in zip(access, needs, strict=True)]
    done: set[int] = set()
    for start in range(len(graph)):
        seen, frontier = set(), list(graph[start])
        while frontier:
            job = frontier.pop()
            if job == start:
                return True
            if job not in seen and job not in done:
                seen.add(job)
                frontier.extend(graph[job])
        done.add(start)
    return False


def stack_tops(state: DFAState, jobs: list[Job]) -> int:
    """Two actions (its take, and its drop or put before the hand takes the job's thing) for
    each movable that is no job's own and lies above a job's thing on a holder: a holder
    hands out its top only, so each is taken off before the thing under it."""
    mine = {job.movable for job in jobs}
    above: set[int] = set()
    for items in state.held:
        for level, m in enumerate(items):
            if m in mine:
                above.update(items[level + 1 :])
    return 2 * len(above - mine)
