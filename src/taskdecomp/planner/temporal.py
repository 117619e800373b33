"""Plans for tasks with time: A* in the product of the TextWorld game and the task's DFA.

Holds:
    product_plan -- the shortest command sequence whose trace of game states the task's
        automaton accepts, or why there is none, as a SearchResult.
    fact_letters -- the game's facts -> the automaton's letters (the labelling function of the
        abstraction).

The product's states are (game state, automaton state); a command moves the game, and the
automaton reads the atoms true in the new game state. A state whose automaton state is dead
(a constraint broken) is never entered. Every verb the agent can do is grounded, 'close'
included (a spec may ask for a closed thing), and nothing is pruned: the quest planner's
pruning argues from a final-state goal, which a spec need not be.

The heuristic is admissible: the automaton's distance to acceptance counts letters, and each
letter is one more state of the trace, so one more command.
"""

from __future__ import annotations

import heapq
import itertools
import time

from taskdecomp.abstraction.game import TextGame
from taskdecomp.planner.grounded import SKIPPED_VERBS, GroundedGame
from taskdecomp.planner.search import DEFAULT_BUDGET, SearchResult
from taskdecomp.spec.formula import Atom
from taskdecomp.spec.task_spec import TaskSpec

__all__ = ["fact_letters", "product_plan"]

#: a task with time grounds 'close' too
TEMPORAL_SKIPPED = frozenset(SKIPPED_VERBS - {"close"})


def _atom_facts(atom: Atom) -> list[tuple[str, ...]]:
    """The game facts (predicate, scene names...) any of which makes ``atom`` true."""
    p, args = atom.predicate, atom.args
    if p in ("on", "in"):
        return [(p, *args)]
    if p == "open":
        return [("open", args[0])]
    if p == "closed":
        return [("closed", args[0]), ("locked", args[0])]
    if p == "holding":
        return [("in", args[0], "I")]
    return [("at", "P", args[0])]  # at


def fact_letters(grounded: GroundedGame, spec: TaskSpec) -> list[int]:
    """Per atom of the spec's automaton, the bit mask of the game facts that make it true."""
    text_game = grounded.text_game
    bit_of = {}
    for i, fact in enumerate(grounded.facts):
        names = tuple(text_game.name_of(a.name) for a in fact.arguments)
        bit_of[(fact.name, *names)] = i
    return [
        sum(1 << bit_of[f] for f in _atom_facts(atom) if f in bit_of)
        for atom in spec.automaton.atoms
    ]


def product_plan(text_game: TextGame, spec: TaskSpec, budget: int = DEFAULT_BUDGET) -> SearchResult:
    """A shortest plan of ``spec`` on the game (see the module docstring), or why none."""
    started = time.perf_counter()
    grounded = GroundedGame(text_game, skipped=TEMPORAL_SKIPPED, prune=False)
    automaton = spec.automaton
    masks = fact_letters(grounded, spec)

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
    frontier = [(automaton.distance[first] or 0, next(counter), 0, root)]
    seen = letter(grounded.start)  # the atoms true in some state that keeps the spec
    while frontier:
        _, _, cost, node = heapq.heappop(frontier)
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
        for action in grounded.successors(state):
            if not stacks.allows(order, action.command):
                continue  # MiniGrid takes from a holder's top only (planner/stacks.py)
            after = grounded.apply(state, action)
            q_after = automaton.step(q, letter(after))
            if q_after == automaton.dead:
                continue
            child = (after, q_after, stacks.after(order, action.command))
            seen |= letter(after)
            if cost + 1 < best.get(child, 1 << 60):
                best[child] = cost + 1
                parent[child] = (node, action.command)
                estimate = automaton.distance[q_after] or 0
                heapq.heappush(frontier, (cost + 1 + estimate, next(counter), cost + 1, child))
    never = [str(a) for i, a in enumerate(automaton.atoms) if not seen >> i & 1]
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
