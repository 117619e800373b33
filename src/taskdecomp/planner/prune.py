"""What the optimal planner leaves out of the grounded game, and why a shortest plan remains.

Holds:
    useless_actions -- the grounded actions no shortest plan of the quest needs.
    movers -- the things some shortest plan may take, and for a distractor among them the
        holder it is taken from.

What is left out. Call *relevant* a thing in a goal ``in/on(o, h)`` and a key of a locked
door; call *uncovered* a thing that starts in a holder's stack above a relevant one (MiniGrid's
holders are stacks, taken from the top only: :mod:`taskdecomp.planner.stacks`), and
*movers* the relevant and the uncovered things. A *distractor* is a thing that is not
relevant. Say ``o`` *can be dropped* by ``h`` when the game has a 'drop o' in the room (or
zone) of ``h``: not in a zone where a thing set down would block the way, where the
grounding has no drop (:func:`taskdecomp.scene.zones.zones_without_drop`). Left out are:

(a) every take of a thing that is not a mover;
(b) a take of an uncovered distractor from the floor, or from a holder other than its start
    holder by which it can be dropped;
(c) the open of a container that is neither a goal's holder nor holds a mover at the start,
    and by which every mover can be dropped;
(d) a put or insert of a thing on or in a holder other than its goal's, by which it can be
    dropped (a drop does as well).

Why a shortest plan remains. Take any shortest plan (with the stacks, without 'close':
:mod:`taskdecomp.planner.search`) and rewrite it in steps, none of which lengthens it or breaks
it, into one that uses none of the left-out actions. Three facts are used throughout: the
rules have no negative preconditions, so a fact made true where it was false never stops a
later command; deleting a thing from a holder's stack never stops a take from that holder,
since what was on top stays on top; and with one hand, no take comes between a take and the
command that lets go of the thing (a drop, put or insert), so cutting both leaves the hand
free where it was full, which no command needs.

1. Replace each put or insert of ``o`` on or in ``h`` that no goal asks for, where ``o`` can
   be dropped by ``h``, by that drop (the player is in ``h``'s room; a drop needs only that
   and ``o`` in hand), and a later take of ``o`` from ``h`` by a take from the floor (it needs
   the player, ``o`` in the room and a free hand; not ``h`` open, nor ``o`` on top).
   ``h``'s stack loses ``o``, which stops no other take; the goal does not ask for ``o`` on
   ``h``. Now a thing is put where no goal asks for it only by a holder where it cannot be
   dropped.
2. For each distractor that is on the floor at some time, cut every command that handles it
   afterwards (its takes from the floor and its takes and lets-go after them). It stays on
   the floor, which nothing but its take reads (the floor is no stack), and only leaves the
   stacks it was to be put on; the goal asks nothing of it.
3. Cut every command that handles a distractor that is not a mover. It stays where it
   starts: on the floor, or in a stack where nothing relevant lies under it, and nothing under
   it is a mover (the movers of a stack are all above its lowest relevant thing). So the
   things that stay in a stack lie under every thing that is ever taken from it, and every
   thing put there goes on top of them: no take finds one of them on top of what it takes.
   Now only movers are taken; an uncovered distractor is first taken from its start holder,
   is never taken from the floor (step 2), and is taken from another holder only after a
   put there, so only from one by which it cannot be dropped (step 1).
4. Cut the open of each container that is neither a goal's holder nor holds a mover at the
   start, and by which every mover can be dropped: nothing is inserted into it (step 1),
   nothing taken from it (only movers are taken; none starts in it or is inserted), and
   nothing else reads whether it is open or closed (the 'close' is not in the plan).

The plan that results is no longer than the one we started from, so it is shortest, and it
uses none of (a)-(d). Hence the pruned game has a plan exactly when the full one has, of the
same shortest length.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from taskdecomp.planner.grounded import GroundedAction, GroundedGame

__all__ = ["movers", "useless_actions"]


def movers(grounded: GroundedGame) -> tuple[set[str], dict[str, str]]:
    """The relevant things (entity ids: goals' things and the locks' keys) and the uncovered
    distractors, each with the holder it starts in or on (see the module docstring)."""
    name_of = grounded.text_game.name_of
    relevant = {obj for _, obj, *_ in grounded._goals} | grounded._keys
    ids = {name_of(arg.name): arg.name for fact in grounded.facts for arg in fact.arguments}
    stacks = grounded.stacks
    uncovered: dict[str, str] = {}
    for holder, i in stacks.index.items():
        things = [ids[name] for name in stacks.start[i] if name in ids]
        lowest = next((k for k, thing in enumerate(things) if thing in relevant), len(things))
        for thing in things[lowest + 1 :]:
            if thing not in relevant:
                uncovered[thing] = ids[holder]
    return relevant, uncovered


def useless_actions(grounded: GroundedGame) -> set[GroundedAction]:
    """The actions (a)-(d) of the module docstring."""
    facts = grounded.facts
    relevant, uncovered = movers(grounded)
    moving = relevant | set(uncovered)
    goals = set()
    for bit, *_ in grounded._goals:
        thing, holder = facts[bit].arguments
        goals.add((thing.name, holder.name))
    goal_holders = {holder for _, holder in goals}
    start = grounded.start_facts
    room_of = {f.arguments[0].name: f.arguments[1].name for f in start
               if f.name == "at" and f.arguments[0].name[0] in "cs"}  # fmt: skip
    holding = {f.arguments[1].name for f in start
               if f.name == "in" and f.arguments[0].name in moving}  # fmt: skip
    # (thing, room): the game has a drop of the thing there
    droppable = set()
    for action in grounded.actions:
        if action.command.startswith("drop "):
            pre = [facts[i] for i in range(len(facts)) if action.pre >> i & 1]
            thing = next(f.arguments[0].name for f in pre if f.name == "in")
            droppable.add((thing, facts[action.room].arguments[1].name))

    def dropped_by(thing: str, holder: str) -> bool:
        return (thing, room_of.get(holder)) in droppable

    useless_bits = 0
    takes: dict[int, str] = {}  # the bit of in(o, I) of an uncovered o -> o
    for i, f in enumerate(facts):
        args = [a.name for a in f.arguments]
        if f.name == "in" and args[1:] == ["I"] and args[0] in uncovered:
            takes[i] = args[0]
        elif f.name == "in" and args[1:] == ["I"] and args[0] not in moving:
            useless_bits |= 1 << i  # (a) a take of a thing that is not a mover
        elif (
            f.name == "open"
            and args[0][0] == "c"
            and args[0] not in goal_holders | holding
            and all(dropped_by(thing, args[0]) for thing in moving)
        ):
            useless_bits |= 1 << i  # (c) a container no shortest plan needs open
        elif (
            f.name in ("in", "on")
            and args[1][0] in "cs"
            and tuple(args) not in goals
            and dropped_by(*args)
        ):
            useless_bits |= 1 << i  # (d) a thing put where no goal wants it: drop it
    useless = set()
    for action in grounded.actions:
        if action.add & useless_bits:
            useless.add(action)
            continue
        for bit, thing in takes.items():
            if action.add >> bit & 1:
                # (b) where it is taken from: the floor or a holder, by the fact it needs
                source = _source(facts, action.pre, thing)
                if source[0] not in "cs" or (
                    source != uncovered[thing] and dropped_by(thing, source)
                ):
                    useless.add(action)
    return useless


def _source(facts, pre: int, thing: str) -> str:
    """Where a take of ``thing`` with the preconditions ``pre`` takes it from: a room's or a
    holder's entity id."""
    needed = (facts[i] for i in range(len(facts)) if pre >> i & 1)
    return next(
        f.arguments[1].name
        for f in needed
        if f.name in ("at", "in", "on") and f.arguments[0].name == thing
    )
