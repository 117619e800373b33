"""verify's bound and search against a plain exhaustive search, on small random homes.

For each home of :func:`exhaustive.homes` (stacks, keys in containers behind locked doors,
two locks in a chain, furniture over two cells, things on the floor in the way, one or two
objectives), every state reachable from the start by any action is listed with its exact
distance to the goal (a breadth-first search back from the goal states over that graph,
nothing pruned: closing doors and containers included). Then:

- the goal alone's bound (:class:`~taskdecomp.verify.bound.Bound`) is at most that distance in
  every state from which the goal can be reached: it is admissible, so "at least N" is true;
- ``solve`` finds a solution exactly as long as the distance from the start, which replays to
  the goal, or none where none exists ("proven");
- given a longer solution, ``solve`` still returns one of the optimum's length (the early end
  at a known solution claims nothing shorter is left);
- cut at half the states it needed, ``solve``'s least estimate left is at most the optimum.

The quick run checks ``QUICK_EXAMPLES`` homes, ``-m slow`` ``SLOW_EXAMPLES`` more.
"""

from __future__ import annotations

import pytest
from hypothesis import event, given, note, settings

from properties import QUICK, SLOW
from taskdecomp.ltl import spec_of_tasks
from taskdecomp.simulator.env import HomeActions
from taskdecomp.task import make_task
from taskdecomp.verify import SceneDFA, Solution, solve
from taskdecomp.verify.bound import Bound
from taskdecomp.verify.jobs import jobs_of
from verify.exhaustive import explore, homes, load, optimal_paths

#: the exhaustive search of every reachable state stops here; past it, the breadth-first
#: search of the states on the shortest solutions stops at PATHS_LIMIT, and a home past that
#: is counted, not checked
LIMIT, PATHS_LIMIT = 20_000, 100_000
#: a home costs about half a second of CPU (the 150 slow ones: 69 s; 1,500 had run past 9
#: minutes): the slow run fits the suite
QUICK_EXAMPLES, SLOW_EXAMPLES = 60, 150


def check_against_exhaustive_search(text: str) -> None:
    note(text)
    scene = load(text)
    tasks = [make_task(scene, **objective) for objective in scene.objectives]
    dfa = SceneDFA(scene, tasks[-1], spec_of_tasks(scene, tasks) if len(tasks) > 1 else None)
    (start,) = dfa.start_states()
    found = explore(dfa, start, LIMIT)
    if found is None:  # too many states: those on the shortest solutions
        found = optimal_paths(dfa, start, PATHS_LIMIT)
        if found is None:
            event("past the exhaustive search's limit")
            return
        event("the states on the shortest solutions only")
    states, distance = found
    bound = Bound(dfa, None)
    for state, exact in zip(states, distance, strict=True):
        if exact is not None:
            assert bound(state, 0) <= exact, (state, exact)
    optimum = distance[states.index(start)]
    result = solve(dfa, start, None, budget=PATHS_LIMIT)
    if optimum is None:
        event("no solution")
        assert not isinstance(result, Solution) and not result.exhausted_budget
        return
    assert isinstance(result, Solution), result.reason
    assert result.length == optimum
    moved = _replay(dfa, start, result.actions)
    longer = Solution((HomeActions.left, HomeActions.right, *result.actions), (), 0)
    assert solve(dfa, start, None, known=longer).length == optimum
    cut = solve(dfa, start, None, budget=max(1, result.states_explored // 2))
    if not isinstance(cut, Solution):
        assert cut.lower is not None and cut.lower <= optimum
    _kinds(dfa, start, bound, moved, tasks)


def _replay(dfa, state, actions) -> set[str]:
    """Play ``actions`` from ``state``: each changes the state, the last reaches the goal;
    the names of the movables taken on the way."""
    taken = set()
    for action in actions:
        after = dfa.step(state, action)
        assert after != state, f"{action.name} changes nothing"
        if after.carrying != -1 and state.carrying == -1:
            taken.add(dfa.movables[after.carrying].name)
        state = after
    assert dfa.is_goal(state)
    return taken


def _kinds(dfa, start, bound, moved: set[str], tasks) -> None:
    """The kinds of home the check covered, for Hypothesis's statistics."""
    places = [(dfa.movable_index[t.object], dfa.holder_index[t.support]) for t in tasks]
    jobs = jobs_of(bound, start, [(m, h) for m, h in places if m not in start.held[h]])
    keys = jobs[len(places) :]
    if any(job.needs for job in keys):
        event("two locks in a chain: a key behind another locked door")
    for job in keys:
        holder = next((h for h, items in enumerate(start.held) if job.movable in items), None)
        if holder is not None and holder in dfa.container_switch and job.needs:
            event("a key in a container behind a locked door")
    goals = {t.object for t in tasks}
    if moved - goals - {key.name for key in dfa.scene.keys}:
        event("the optimum moves a thing no objective names (on top, or in the way)")
    if any(len(items) > 1 for items in start.held):
        event("a stack")
    if len(tasks) > 1:
        event("two objectives")


@settings(QUICK, max_examples=QUICK_EXAMPLES)
@given(homes(max_objectives=2))
def test_the_bound_and_the_search_agree_with_an_exhaustive_search(text):
    check_against_exhaustive_search(text)


@pytest.mark.slow
@settings(SLOW, max_examples=SLOW_EXAMPLES)
@given(homes(max_objectives=2))
def test_the_bound_and_the_search_agree_with_an_exhaustive_search_on_many_homes(text):
    check_against_exhaustive_search(text)
