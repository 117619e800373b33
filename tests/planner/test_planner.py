"""The planner on real games built from the bundled scenes: Q-learning, exact search, merge."""

from __future__ import annotations

from pathlib import Path

import pytest

from taskdecomp.abstraction.facts import facts_of_state
from taskdecomp.abstraction.game import build_game
from taskdecomp.abstraction.realize import realize
from taskdecomp.planner import (
    ImpossibleTaskError,
    QLearningConfig,
    SubTask,
    TextWorldModel,
    make_plan,
    merge,
    q_learning,
    shortest_plan,
)
from taskdecomp.planner import qlearning as qlearning_module
from taskdecomp.scene import load_scene, parse_scene
from taskdecomp.scene.generate import row_of_rooms
from taskdecomp.simulator import make_env
from taskdecomp.task import TaskError, default_task, make_task

SCENES = ["easy", "medium", "hard"]


def model_of(name: str) -> TextWorldModel:
    scene = load_scene(name)
    return TextWorldModel(build_game(scene, [default_task(scene)]))


@pytest.mark.parametrize("name", SCENES)
def test_q_learning_finds_a_plan_as_short_as_the_exact_search(name):
    model = model_of(name)
    learned = q_learning(model, QLearningConfig(), seed=1)
    exact = shortest_plan(model)
    assert learned.plan is not None
    assert len(learned.plan) == len(exact.plan)
    assert len(learned.moves) == 750 and sum(learned.won) >= 0.9 * 750


def test_exact_search_lengths_by_hand():
    # easy: take, put. medium: open door, go east, open fridge, take, go west, put.
    # hard: medium's six plus take key, unlock, and the key put down somewhere.
    assert [len(shortest_plan(model_of(n)).plan) for n in SCENES] == [2, 6, 9]


def test_medium_gives_the_papers_plan_and_sub_tasks():
    scene = load_scene("medium")
    plan = make_plan(scene, [default_task(scene)])
    assert plan.commands == (
        "open door",
        "go east",
        "open fridge",
        "take apple from fridge",
        "go west",
        "put apple on table",
    )
    assert [s.text for s in plan.subtasks] == [
        "open door",
        "open fridge",
        "take apple from fridge",
        "put apple on table",
    ]
    assert plan.optimal


def test_easy_sub_tasks():
    scene = load_scene("easy")
    assert [s.text for s in make_plan(scene, [default_task(scene)]).subtasks] == [
        "take apple",
        "put apple on table",
    ]


def test_same_seed_same_learning_and_another_seed_differs():
    model = model_of("medium")
    first, second = q_learning(model, seed=3), q_learning(model, seed=3)
    assert first.moves == second.moves and first.plan == second.plan
    assert q_learning(model, seed=4).moves != first.moves


def test_exploration_follows_table_a1():
    config = QLearningConfig()
    assert config.exploration(0) == 1.0
    assert config.exploration(749) == pytest.approx(0.05, abs=1e-3)
    assert config.exploration(2000) == 0.05


def test_merge_drops_navigation_and_folds_unlock_into_open():
    scene = load_scene("hard")
    commands = ["take key", "unlock door with key", "drop key", "open door", "go east"]
    # the door opens where it is unlocked, with the key still in hand
    assert merge(scene, commands) == (
        SubTask("take", "key"),
        SubTask("open", "door", key="key"),
        SubTask("drop", "key"),
    )


def test_several_objectives_are_planned_together():
    scene = load_scene(Path(__file__).parents[1] / "data" / "medium_with_pear.yaml")
    tasks = [
        make_task(scene, "apple", "table", "living room"),
        make_task(scene, "pear", "fridge", "kitchen"),
    ]
    plan = make_plan(scene, tasks, learn=False)
    texts = [s.text for s in plan.subtasks]
    assert "insert pear into fridge" in texts and "put apple on table" in texts
    model = TextWorldModel(build_game(scene, tasks))
    facts = model.start
    for command in plan.commands:
        facts = model.step(facts, command)
    named = model.named_facts(facts)
    assert {("on", "apple", "table"), ("in", "pear", "fridge"), ("at", "P", "kitchen")} <= named


LOCKED_IN = (Path(__file__).parents[1] / "data" / "key_locked_in_kitchen.yaml").read_text()


def no_learning(*args, **kwargs):
    raise AssertionError("Q-learning ran on an impossible task")


def test_a_key_locked_inside_the_room_it_opens_is_refused_before_learning(monkeypatch):
    monkeypatch.setattr(
        qlearning_module, "q_learning", no_learning
    )  # make_plan imports it when it runs
    scene = parse_scene(LOCKED_IN)
    with pytest.raises(ImpossibleTaskError) as caught:
        make_plan(scene, [make_task(scene, "apple", "table", "living room")])
    message = str(caught.value)
    assert "on(apple, table)" in message and "door 'door' is never unlocked" in message
    assert "key is only ever in: kitchen" in message


UNREACHABLE_TABLE = """\
map: |
  #######
  #@.A#T#
  #...#.#
  #...L.#
  #...#K#
  #######
rooms: {living room: [1, 1], kitchen: [5, 2]}
objects:
  A: {name: apple, kind: movable}
  T: {name: table, kind: support}
  L: {name: door, kind: door, state: locked}
  K: {name: key, kind: key}
"""


def test_a_support_in_an_unreachable_room_is_refused(monkeypatch):
    monkeypatch.setattr(
        qlearning_module, "q_learning", no_learning
    )  # make_plan imports it when it runs
    scene = parse_scene(UNREACHABLE_TABLE)
    with pytest.raises(ImpossibleTaskError, match="the player never reaches: kitchen"):
        make_plan(scene, [make_task(scene, "apple", "table", "kitchen")])


def test_an_absent_object_is_refused_with_the_choices():
    scene = load_scene("medium")
    with pytest.raises(TaskError, match="choose one of: apple"):
        make_task(scene, "banana", "table", "living room")


@pytest.mark.parametrize("name", SCENES)
@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_simulator_facts_agree_with_the_game_along_a_scripted_solution(name, seed):
    scene = load_scene(name)
    model = model_of(name)
    env = make_env(scene)
    env.reset(seed=seed)
    facts = model.start
    assert facts_of_state(scene, env.dfa_state()) == model.named_facts(facts)
    for command in shortest_plan(model).plan:
        realize(env, command)
        facts = model.step(facts, command)
        assert facts_of_state(scene, env.dfa_state()) == model.named_facts(facts), command
    assert env.goal_reached()


def test_generated_rows_of_rooms_plan_to_the_last_room_and_back():
    for rooms in (2, 4):
        scene = parse_scene(row_of_rooms(rooms))
        plan = make_plan(scene, [default_task(scene)], learn=False)
        # open each door, go east through it and west back; open the fridge, take, put
        assert len(plan.shortest) == 3 * (rooms - 1) + 3
