"""The executor's parts: the reward core following a new plan mid-episode, the observation
read without a step, the budget, a change of the world undone, the world read back."""

from __future__ import annotations

import random

import numpy as np
import pytest

from taskdecomp.executor import budget_of
from taskdecomp.executor.api import prepare
from taskdecomp.executor.world import perturb, scene_now
from taskdecomp.observations.plan import observation_now
from taskdecomp.planner.subtasks import SubTask
from taskdecomp.reward.wrapper import RewardError, core_of
from taskdecomp.scene import load_scene
from taskdecomp.train.presets import preset_config


@pytest.fixture
def medium():
    ready = prepare(preset_config(scene="medium"), load_scene("medium"),
                    "put the apple on the table")  # fmt: skip
    yield ready
    ready.env.close()


def test_the_budget_is_twice_the_optimum_and_at_least_twenty_steps_over_it():
    assert [budget_of(n) for n in (0, 1, 19, 20, 21, 60)] == [20, 21, 39, 40, 42, 120]


def test_the_observation_without_a_step_is_the_one_a_reset_gives(medium):
    first, _ = medium.env.reset(seed=0)
    now = observation_now(medium.env)
    assert set(now) == set(first)
    for key in first:
        assert np.array_equal(np.asarray(now[key]), np.asarray(first[key])), key


def test_the_reward_core_follows_a_new_plan_from_where_it_is(medium):
    core = core_of(medium.env)
    subtasks = core.subtasks
    assert [s.text for s in subtasks][:2] == ["open door", "open fridge"]
    core.replan(subtasks[1:])
    assert core.subtasks == subtasks[1:] and core.done == 0
    _, _, _, _, info = medium.env.step(0)  # a turn: the new plan's first sub-task is due
    assert info["subtask"] == "open fridge" and core.done == 0
    core.replan(())  # nothing left but the goal's room
    assert core.done == len(core.subtasks)
    with pytest.raises(RewardError, match="'pear' is not an object"):
        core.replan((SubTask("take", "pear"),))
    assert core.subtasks == subtasks[1:]  # a refused plan leaves the one followed


def test_a_change_after_which_no_plan_exists_is_undone(medium):
    env = medium.env.unwrapped
    before = env.dfa_state()
    assert perturb(env, random.Random(0), keeps=lambda: False) is None
    assert env.dfa_state() == before  # every change tried was undone
    text = perturb(env, random.Random(0), kind="door")
    assert text == "the door was closed and is now open"
    assert env.dfa_state() != before


def test_the_scene_read_back_is_the_file_at_the_start(medium):
    env = medium.env.unwrapped
    scene, carried = scene_now(env)
    assert carried is None
    file = load_scene("medium")
    assert {o.name: (o.holder, o.state) for o in scene.objects} == {
        o.name: (o.holder, o.state) for o in file.objects
    }
    assert scene.agent_cell == file.agent_cell
