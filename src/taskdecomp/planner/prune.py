"""What the optimal planner leaves out of the grounded game, and why a shortest plan remains.

Holds:
    useless_actions -- the grounded actions no shortest plan of the quest needs.
    movers -- the things some shortest plan may take, and for a distractor among them the
        holder it is taken from.

What is left out. Call *relevant* a thing in a goal ``in/on(o, h)`` and a key of a locked
door; call *uncovered* a thing that starts in a holder's stack above a relevant one (MiniGrid's
holders are stacks, taken from the top only: :mod:`taskdecomp.planner.stacks`), and
*movers* the relevant and the uncovered things. A *distractor* is a thing that is not
relevant. Left out are: (a) every take of a thing that is not a mover; (b) a take of an
uncovered distractor other than its take from its holder at the start (from the floor, or
from another holder); (c) the open of a container that is neither a goal's holder nor holds
a mover at the start; (d) a put or insert of a thing on or in a holder other than its goal's
(a drop does as well).

Why a shortest plan remains. Take any shortest plan (with the stacks, without 'close':
:mod:`taskdecomp.planner.search`) and rewrite it in steps, none of which lengthens it or breaks
it, into one that uses none of the left-out actions. Two facts are used throughout: the
rules have no negative preconditions, so a fact made true where it was false never stops a
later command; and deleting a thing from a holder's stack never stops a take from that
holder, since what was on top stays on top.

1. Replace each put or insert of ``o`` on or in ``h`` that no goal asks for by a drop of
   ``o``, in the same room (``h`` does not move, and a drop needs only ``o`` in hand), and a
   later take of ``o`` from ``h`` by a take from the floor (it needs the player, ``o`` in
   the room and a free hand; not ``h`` open, nor ``o`` on top). ``h``'s stack loses ``o``,
   which stops no other take; the goal does not ask for ``o`` on ``h``. Now a distractor is
   only ever let go of by a drop, and whatever is put on a holder is a goal's thing put on
   its goal's holder.
2. Cut each take of a distractor after its first (a take from the floor, by 1) together with
   the drop that ends it (none if it is held at the end): with one hand, no take comes
   between them; the distractor stays on the floor, which nothing but its take reads (the
   floor is no stack), and the hand is free where it was full, which no command needs.
3. Cut the first take of every distractor that is not a mover, with its drop, all at once.
   Such a thing starts on the floor, or in a stack where no relevant thing lies under it,
   and nothing under it is a mover (the movers of a stack are all above its lowest relevant
   thing). So the things that now stay in a stack lie under every thing a plan takes from it
   at the start, and every thing put there goes on top of them: no take finds one of them
   on top of what it takes. The rest is as in step 2. Now only movers are taken, and an
   uncovered distractor only from its start holder (it is never put back there).
4. Cut the open of each container that is neither a goal's holder nor holds a mover at the
   start: nothing is inserted into it (step 1: only goals' holders receive), nothing taken
   from it (only movers are taken, and none is in it), and nothing else reads whether it is
   open or closed (the 'close' is not in the plan).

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
    goals = set()
    for bit, *_ in grounded._goals:
        thing, holder = facts[bit].arguments
        goals.add((thing.name, holder.name))
    goal_holders = {holder for _, holder in goals}
    moving = relevant | set(uncovered)
    holding = {
        f.arguments[1].name
        for f in grounded.text_game.game.world.state.facts
        if f.name == "in" and f.arguments[0].name in moving
    }
    useless_bits = 0
    taken: dict[int, str] = {}  # the bit of in(o, I) of an uncovered o -> its start holder
    for i, f in enumerate(facts):
        args = [a.name for a in f.arguments]
        if f.name == "in" and args[1:] == ["I"] and args[0] in uncovered:
            taken[i] = uncovered[args[0]]
        elif f.name == "in" and args[1:] == ["I"] and args[0] not in moving:
            useless_bits |= 1 << i  # (a) a take of a thing that is not a mover
        elif f.name == "open" and args[0][0] == "c" and args[0] not in goal_holders | holding:
            useless_bits |= 1 << i  # (c) a container no shortest plan needs open
        elif f.name in ("in", "on") and args[1][0] in "cs" and tuple(args) not in goals:
            useless_bits |= 1 << i  # (d) a thing put where no goal wants it: drop it
    # (b) an uncovered distractor is taken from its start holder only
    start_place = {
        bit: i
        for bit, holder in taken.items()
        for i, f in enumerate(facts)
        if f.name in ("in", "on")
        and [a.name for a in f.arguments] == [facts[bit].arguments[0].name, holder]
    }
    useless = set()
    for action in grounded.actions:
        if action.add & useless_bits:
            useless.add(action)
            continue
        for bit, place in start_place.items():
            if action.add >> bit & 1 and not action.pre >> place & 1:
                useless.add(action)
    return useless
