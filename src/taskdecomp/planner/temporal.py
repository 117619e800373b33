"""Plans for tasks with time: A* in the product of the TextWorld game and the task's DFA.

Holds:
    product_plan -- the shortest command sequence whose trace of game states the task's
        automaton accepts, or why there is none, as a SearchResult.
    fact_letters -- the game's facts -> the automaton's letters (the labelling function of the
        abstraction).

The product's states are (game state, automaton state, the holders' stacks); a command moves
the game, and the automaton reads the atoms true in the new game state. A state whose
automaton state is dead (a constraint broken) is never entered. The quest planner's pruning
and bound (:mod:`taskdecomp.planner.grounded`) carry over, per automaton state
(:mod:`taskdecomp.planner.product` computes them); why they are sound follows.

The bound is admissible. In automaton state q an atom is *required* when no path of the
automaton from q to acceptance avoids it, over all letters (the game's traces read some of
them): some later state of every accepted trace has it. The bound is the larger of the
automaton's distance to acceptance (each letter is one more state of the trace, so one more
command) and the quest heuristic with the required placements and one required room as its
goal. That heuristic adds up commands each unmet goal needs on its own (a put per placement, a
take per thing not in hand, the 'go's to reach every room of those things and holders and
the goal room, the door commands on the way, each thing carried on its own from where it lies
to its holder's room) and never reads that its goals hold at the same time. So it bounds any
rest of a trace that makes each goal true at some point: "A and B" at once, "A, then B" one
after the other (before A both are required, after it B only), and beside a constraint
(which only removes traces). One placement per thing is given to it: a thing placed twice is
carried the second time from its first holder, not from where it lies now. A* reopens a state
reached more cheaply, so the plan it returns is a shortest one.

The pruning keeps a shortest plan. It rests on the automaton being stutter invariant:
reading a letter twice leads where reading it once does, from every state (the minimal DFA of
a formula without X is; it is checked, and without it nothing is pruned and 'close' is
grounded), so a command whose state has the letter of the state before it can be cut from a
trace without changing the automaton's run. In automaton state q an atom is *irrelevant*
when it changes no transition of any state reachable from q; a thing, holder or door is
*named* in q when an atom that is not irrelevant names it. A thing is *kept* in a product
state (game state, q, stacks) when it is named, a key, or lies in a holder's stack above such
a thing. Say a drop *stands in* for a put on a holder when the game has that thing's drop in
the holder's room (a room, or zone, where a thing set down would block the way has none:
:func:`taskdecomp.scene.zones.zones_without_drop`). In such a state the planner leaves out:

(a) the take of a thing that is not kept;
(b) a put or insert of a thing where no relevant atom asks for it, when a drop stands in;
(c) the open of a container that is not named, holds no kept thing, and for each insert into
    which a drop stands in;
(d) a close of a thing whose open or closed no relevant atom names ('close' is grounded only
    when the spec has an open or closed atom at all).

Take an accepted rest of a plan from that state that uses some of these; it becomes one no
longer that uses none. Cut every command that handles a thing of (a), its takes and what lets
it go after each (with one hand no take comes between, and no rule reads a full hand): it
stays where it is, which no other command reads, and no thing taken lies under it in a stack
(that thing is kept, so it would be too). Cut each close of (d) and the open after it: no
command between needs the thing open, and only an open needs it closed ('lock' is never
grounded). Replace each put of (b) by the drop, and the next take of that thing from the
holder by a take from the floor: the same length, the thing lies where no relevant atom looks,
and it is on no stack to block a take. Now nothing goes into a container of (c) and nothing
comes out of it, so its opens and closes can be cut. Each state cut repeats its predecessor's
letter up to irrelevant atoms, and each state kept has its old letter up to them, so the
automaton's run from q ends where it did: the rest is still accepted, and never dead on the
way. Among the shortest plans take one whose first left-out command comes latest: rewriting
its rest from that command's state gives one as short whose first left-out command is later.
So some shortest plan uses none of them, and the pruned product holds it.

The same rewrite, stopped where an atom first holds, shows that an atom no state searched has,
relevant in every automaton state expanded, holds in no state of the unpruned product short of
breaking the spec: the reason given for a spec no plan satisfies names only such atoms.
"""

from __future__ import annotations

import heapq
import itertools
import time

from taskdecomp.abstraction.game import TextGame
from taskdecomp.ltl.task_spec import TaskSpec
from taskdecomp.planner.grounded import SKIPPED_VERBS, GroundedGame
from taskdecomp.planner.product import ProductRules, stutter_invariant
from taskdecomp.planner.product import fact_letters as _letters_of
from taskdecomp.planner.search import DEFAULT_BUDGET, SearchResult

__all__ = ["fact_letters", "product_plan"]

#: a task with time grounds 'close' too
TEMPORAL_SKIPPED = frozenset(SKIPPED_VERBS - {"close"})


def fact_letters(grounded: GroundedGame, spec: TaskSpec) -> list[int]:
    """Per atom of the spec's automaton, the bit mask of the game facts that make it true."""
    return _letters_of(grounded, spec.automaton.atoms)


def _skipped(spec: TaskSpec) -> frozenset[str]:
    """The verbs not grounded: 'close' too when no atom reads open or closed (see (d))."""
    automaton = spec.automaton
    reads = any(a.predicate in ("open", "closed") for a in automaton.atoms)
    return (
        TEMPORAL_SKIPPED if reads or not stutter_invariant(automaton) else frozenset(SKIPPED_VERBS)
    )


def product_plan(text_game: TextGame, spec: TaskSpec, budget: int = DEFAULT_BUDGET) -> SearchResult:
    """A shortest plan of ``spec`` on the game (see the module docstring), or why none."""
    started = time.perf_counter()
    grounded = GroundedGame(text_game, skipped=_skipped(spec), prune=False)
    automaton = spec.automaton
    masks = fact_letters(grounded, spec)
    rules = ProductRules(grounded, automaton)

    def letter(state: int) -> int:
        return sum(1 << i for i, mask in enumerate(masks) if state & mask)

    def elapsed() -> float:
        return time.perf_counter() - started

    first = automaton.start(letter(grounded.start))
    if first in automaton.accepting:
        why = "holds at the start: nothing to do; ask for what the scene does not have yet"
        return SearchResult(None, 1, elapsed(), f"the spec '{spec.text}' {why}")
    if first == automaton.dead:
        why = "is broken at the start: the scene's first state already violates it"
        return SearchResult(None, 1, elapsed(), f"the spec '{spec.text}' {why}")
    stacks = grounded.stacks
    root = (grounded.start, first, stacks.start)
    best = {root: 0}
    parent: dict[tuple, tuple[tuple, str] | None] = {root: None}
    counter = itertools.count()
    # ties of f broken toward the deeper node, then first come (as the quest planner does)
    frontier = [(rules.bound(grounded.start, first), 0, next(counter), 0, root)]
    seen = letter(grounded.start)  # the atoms true in some state that keeps the spec
    kept = (1 << len(masks)) - 1  # the atoms relevant in every automaton state expanded
    while frontier:
        _, _, _, cost, node = heapq.heappop(frontier)
        if cost > best[node]:
            continue
        if node[1] in automaton.accepting:
            plan = []
            while (step := parent[node]) is not None:
                node, command = step
                plan.append(command)
            return SearchResult(tuple(reversed(plan)), len(best), elapsed())
        if len(best) > budget:
            return SearchResult(
                None, len(best), elapsed(),
                f"the search stopped after {budget:,} states without satisfying the spec",
                exhausted_budget=True,
            )  # fmt: skip
        state, q, order = node
        if rules.prunes:
            kept &= ~rules.irrelevant[q]
        for action in rules.successors(state, q, order):
            if not stacks.allows(order, action.command):
                continue  # MiniGrid takes from a holder's top only (planner/stacks.py)
            after = grounded.apply(state, action)
            q_after = automaton.step(q, letter(after))
            if q_after == automaton.dead:
                continue
            child = (after, q_after, stacks.after(order, action.command))
            seen |= letter(after)
            if cost + 1 < best.get(child, 1 << 60):
                estimate = rules.bound(after, q_after)
                best[child] = cost + 1
                parent[child] = (node, action.command)
                f = cost + 1 + estimate
                heapq.heappush(frontier, (f, -(cost + 1), next(counter), cost + 1, child))
    # an atom relevant in every state expanded that no state searched has holds in no state
    # of the whole product either (the rewrite of the module docstring keeps its states)
    never = [str(a) for i, a in enumerate(automaton.atoms) if not seen >> i & 1 and kept >> i & 1]
    why = (
        f"; {', '.join(never)} never hold{'s' if len(never) == 1 else ''} without breaking it"
        if never
        else ""
    )
    return SearchResult(
        None, len(best), elapsed(),
        f"no sequence of commands satisfies '{spec.text}' in this scene: every one either "
        f"breaks it or never completes it{why} ({len(best):,} states of the game and the "
        "automaton explored)",
    )  # fmt: skip
