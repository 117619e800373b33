"""The product planner's rules on hand-made homes: ordered and constrained commands plan in
about the states of their final-state twins, the pruning follows the automaton's state (a
thing placed for good is left alone), a thing stacked on a goal's thing is still moved, and
nothing is pruned for an automaton that counts repeated states."""

from __future__ import annotations

from pathlib import Path

import pytest

from taskdecomp.abstraction.game import build_game
from taskdecomp.ltl import make_spec
from taskdecomp.ltl.automaton import TaskAutomaton
from taskdecomp.ltl.formula import Atom
from taskdecomp.ltl.task_spec import resolve_task, spec_of_tasks
from taskdecomp.planner.grounded import SKIPPED_VERBS, GroundedGame, optimal_plan
from taskdecomp.planner.product import ProductRules, stutter_invariant
from taskdecomp.planner.temporal import product_plan
from taskdecomp.scene import load_scene, parse_scene

APARTMENT = load_scene(Path(__file__).parents[2] / "bench" / "scenes" / "apartment.yaml")


def _states(scene, words: str) -> tuple[int, int | None]:
    """(states generated, plan length) of the planner `plan` uses for ``words``."""
    task, spec = resolve_task(scene, words, None)
    spec = spec or spec_of_tasks(scene, [task])
    if spec.reach is not None:
        result = optimal_plan(GroundedGame(build_game(scene, spec.reach)))
    else:
        result = product_plan(build_game(scene, spec.objectives), spec)
    return result.states_explored, result.length


@pytest.mark.parametrize(
    ("twin", "variant"),
    [
        ("put the mug in the dishwasher and put the book on the shelf",
         "first put the mug in the dishwasher, then put the book on the shelf"),
        ("put the book on the shelf and put the mug in the dishwasher",
         "first put the book on the shelf, then put the mug in the dishwasher, without opening "
         "the fridge"),
        ("put the book on the shelf", "put the book on the shelf and don't touch the remote"),
    ],
)  # fmt: skip
def test_ordered_and_constrained_commands_plan_within_twice_their_twins_states(twin, variant):
    twin_states, twin_length = _states(APARTMENT, twin)
    states, length = _states(APARTMENT, variant)
    # the order and these constraints cost nothing here: the twin's plan keeps them
    assert length == twin_length is not None
    assert states <= 2 * twin_states


def _rules(scene, text: str):
    spec = make_spec(scene, text)
    grounded = GroundedGame(build_game(scene, spec.objectives), skipped=SKIPPED_VERBS, prune=False)
    return spec, grounded, ProductRules(grounded, spec.automaton)


def _commands(rules: ProductRules, q: int, stacks) -> set[str]:
    return {a.command for actions in rules.kept(q, stacks).values() for a in actions}


def test_a_thing_placed_for_good_is_left_alone_in_the_later_automaton_states():
    spec, grounded, rules = _rules(
        APARTMENT, "F(in(mug, dishwasher) & F(on(book, shelf) & at(living room)))"
    )
    automaton, stacks = spec.automaton, grounded.stacks
    before = automaton.start(0)
    after = automaton.step(before, 1 << automaton.atoms.index(Atom("in", ("mug", "dishwasher"))))
    assert after != before and after not in automaton.accepting
    # the mug in the dishwasher, as after the first placement
    i = stacks.index
    placed = list(stacks.start)
    placed[i["table"]] = ()
    placed[i["dishwasher"]] = ("mug",)
    assert "take mug from table" in _commands(rules, before, stacks.start)
    assert "take mug from dishwasher" in _commands(rules, before, tuple(placed))
    assert "take mug from dishwasher" not in _commands(rules, after, tuple(placed))
    # the book is wanted in both; the distractors in neither
    for q in (before, after):
        kept = _commands(rules, q, tuple(placed))
        assert "take book from desk" in kept and "take remote from sofa" not in kept
        assert "put book on shelf" in kept and "put book on sofa" not in kept
    # the dishwasher stays openable only while the mug is still to go in
    assert "open dishwasher" in _commands(rules, before, stacks.start)
    assert "open dishwasher" not in _commands(rules, after, tuple(placed))


def test_the_bound_is_the_remaining_placements_quest_heuristic_in_each_automaton_state():
    spec, grounded, rules = _rules(
        APARTMENT, "F(in(mug, dishwasher) & F(on(book, shelf) & at(living room)))"
    )
    both = make_spec(APARTMENT, "F(in(mug, dishwasher) & on(book, shelf) & at(living room))")
    quest = GroundedGame(build_game(APARTMENT, both.reach))
    start = spec.automaton.start(0)
    # before the mug: the two placements and the room, as the "and" form's quest
    assert rules.bound(grounded.start, start) == quest.heuristic(quest.start) > 2


SHELVES = """
name: shelves
map: |
  #######
  #@..S.#
  #.....#
  #T...B#
  #######
rooms:
  room: [1, 1]
objects:
  S: {name: sofa, kind: support}
  T: {name: table, kind: support}
  B: {name: box, kind: container, state: closed}
  book: {kind: movable, on: sofa}
  remote: {kind: movable, on: sofa}
  cup: {kind: movable, on: table}
agent: {direction: east}
"""


def test_a_thing_stacked_on_a_goals_thing_is_moved_off_it():
    scene = parse_scene(SHELVES)
    spec = make_spec(scene, "F(in(book, box) & F(on(cup, sofa)))")
    result = product_plan(build_game(scene, spec.objectives), spec)
    assert result.plan is not None and "take remote from sofa" in result.plan
    assert result.plan.index("take remote from sofa") < result.plan.index("take book from sofa")
    assert "take cup from table" in result.plan


def test_an_automaton_that_counts_repeated_states_prunes_nothing():
    counting = TaskAutomaton(
        atoms=(Atom("at", ("room",)),),
        delta=((1, 1), (2, 2), (2, 2)),  # accepts a trace of two states or more
        accepting=frozenset({2}),
        dead=None,
        distance=(2, 1, 0),
    )
    assert not stutter_invariant(counting)
    assert stutter_invariant(make_spec(APARTMENT, "F(on(book, shelf)) & G !at(kitchen)").automaton)
    scene = parse_scene(SHELVES)
    grounded = GroundedGame(build_game(scene, []), skipped=SKIPPED_VERBS, prune=False)
    rules = ProductRules(grounded, counting)
    assert not rules.prunes
    kept = {a.command for actions in rules.kept(1, grounded.stacks.start).values() for a in actions}
    assert kept == {a.command for a in grounded.actions}
