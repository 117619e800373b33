"""The grounding of a text game: the same fixpoint as matching every rule on each round's
facts, kept per home (every task on it shares it), read back the same, a damaged entry
grounded again."""

from __future__ import annotations

import pickle

import pytest
from textworld.generator.inform7 import Inform7Game
from textworld.logic import State

from taskdecomp.abstraction.game import build_game
from taskdecomp.planner.grounded import SKIPPED_VERBS, GroundedGame, optimal_plan
from taskdecomp.planner.grounding import ground
from taskdecomp.scene import load_scene
from taskdecomp.task import make_task

HOME = "tests/data/homes/apartment.yaml"


def _game(tasks=None):
    scene = load_scene(HOME)
    if tasks is None:
        tasks = [make_task(scene, **objective) for objective in scene.objectives]
    return build_game(scene, tasks)


def _rounds(text_game) -> tuple[list[str], list[tuple[str, list[str], list[str]]]]:
    """The plain fixpoint: every rule matched on each round's facts until nothing is new."""
    game = text_game.game
    rules = [r for r in game.kb.rules.values() if r.name.split("/")[0] not in SKIPPED_VERBS]
    relaxed = State(game.kb.logic, list(game.world.state.facts))
    actions: dict = {}
    while new := [a for a in relaxed.all_applicable_actions(rules, game.kb.types.constants_mapping)
                  if str(a) not in actions]:  # fmt: skip
        for action in new:
            actions[str(action)] = action
            relaxed.add_facts(action.postconditions)
    ordered = sorted(actions.values(), key=str)
    commands = Inform7Game(game).gen_commands_from_actions(ordered)
    return sorted(map(str, relaxed.facts)), sorted(
        (c, sorted(map(str, a.preconditions)), sorted(map(str, a.postconditions)))
        for c, a in zip(commands, ordered, strict=True)
    )


def _named(found) -> tuple[list[str], list[tuple[str, list[str], list[str]]]]:
    facts, actions = found
    return [str(f) for f in facts], sorted(
        (c, sorted(str(facts[i]) for i in pre), sorted(str(facts[i]) for i in post))
        for c, pre, post in actions
    )


def _entries(cache):
    return sorted((cache / "grounded").glob("*.pickle"))


def test_the_grounding_is_the_plain_fixpoint_and_is_kept_for_every_task(tmp_path, monkeypatch):
    monkeypatch.setenv("TASKDECOMP_CACHE", str(tmp_path))
    game = _game()
    found = ground(game, SKIPPED_VERBS)
    assert _named(found) == _rounds(game)
    (entry,) = _entries(tmp_path)
    header, _, payload = entry.read_bytes().partition(b"\n")  # the checked loader's header
    assert header.split()[1] == entry.stem.encode()
    kept = pickle.loads(payload)
    assert _named(kept) == _named(found)
    # another task on the same home reads the same entry: its facts are found in it
    scene = game.scene
    other = _game([make_task(scene, object="mug", support="bed", room="bedroom")])
    again = optimal_plan(GroundedGame(other))
    assert _entries(tmp_path) == [entry]
    monkeypatch.setenv("TASKDECOMP_CACHE", str(tmp_path / "empty"))
    fresh = optimal_plan(GroundedGame(other))  # grounded again, in an empty cache
    assert again.plan == fresh.plan and again.states_explored == fresh.states_explored
    assert again.plan is not None and again.plan[-1] == "put mug on bed"


@pytest.mark.parametrize("damage", [b"not a pickle", pickle.dumps(([1], [("go", (0,), (9,))]))])
@pytest.mark.parametrize("headed", [False, True])  # True: a sound header, a payload of no grounding
def test_a_damaged_grounding_is_grounded_again_and_replaced(tmp_path, monkeypatch, damage, headed):
    from taskdecomp.cachefile import write_entry

    monkeypatch.setenv("TASKDECOMP_CACHE", str(tmp_path))
    game = _game()
    found = _named(ground(game, SKIPPED_VERBS))
    (entry,) = _entries(tmp_path)
    entry.write_bytes(damage)
    if headed:
        write_entry(entry, entry.stem, damage)
    written = entry.read_bytes()
    assert _named(ground(game, SKIPPED_VERBS)) == found
    assert entry.read_bytes() != written
