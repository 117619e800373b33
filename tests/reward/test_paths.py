"""Keep the ways open: a drop that would cut the agent off is blocked as the shield blocks,
every other drop goes through."""

from __future__ import annotations

import pytest

from taskdecomp.planner import SubTask
from taskdecomp.reward import KeepPaths, core_of, make_reward_env
from taskdecomp.reward.paths import cuts_off
from taskdecomp.simulator import HomeActions as A
from two_rooms import two_rooms

EAST, SOUTH, WEST, NORTH = range(4)
# the house of tests/two_rooms.py, its door open
SUBTASKS = (SubTask("take", "key"), SubTask("drop", "key"), SubTask("take", "apple"),
            SubTask("put", "apple", "table"))  # fmt: skip
LEFT = SUBTASKS[1:]  # the key in hand


def _env(keep_paths: bool):
    env = make_reward_env(two_rooms(), reward="dense", subtasks=SUBTASKS,
                          keep_paths=keep_paths)  # fmt: skip
    env.reset(seed=0)
    return env


def _holding_the_key_at(env, cell, direction):
    scene_env = core_of(env).scene_env
    scene_env.agent_dir = SOUTH
    assert env.step(A.pickup)[4]["subtasks_done"] == 1  # the key from the table below
    scene_env.agent_pos, scene_env.agent_dir = cell, direction
    return scene_env


@pytest.mark.parametrize("keep", [True, False])
def test_a_drop_in_front_of_the_only_door_is_blocked_and_others_are_not(keep):
    env = _env(keep)
    scene_env = _holding_the_key_at(env, (4, 2), EAST)  # ahead: (5, 2), before the door
    assert cuts_off(scene_env, A.drop, LEFT) and not cuts_off(scene_env, A.pickup, LEFT)
    steps = scene_env.step_count
    *_, info = env.step(A.drop)
    assert scene_env.step_count == steps + 1
    if keep:  # blocked: still carried, the sub-task not done
        assert scene_env.carrying is not None and info["subtasks_done"] == 1
    else:
        assert scene_env.carrying is None and info["subtasks_done"] == 2
    env = _env(keep)
    scene_env = _holding_the_key_at(env, (4, 2), NORTH)  # ahead: (4, 1), the room stays whole
    assert not cuts_off(scene_env, A.drop, LEFT)
    *_, info = env.step(A.drop)
    assert scene_env.carrying is None and info["subtasks_done"] == 2


def test_a_corner_may_be_filled_and_either_side_of_the_door_may_not():
    env = _env(True)
    scene_env = _holding_the_key_at(env, (1, 2), NORTH)
    assert not cuts_off(scene_env, A.drop, LEFT)  # (1, 1), a corner: the only cell it takes away
    scene_env.agent_dir = SOUTH
    assert not cuts_off(scene_env, A.drop, LEFT)  # (1, 3), the other corner
    scene_env.agent_pos, scene_env.agent_dir = (7, 1), SOUTH
    assert cuts_off(
        scene_env, A.drop, LEFT
    )  # (7, 2), the door's kitchen side: the living room lost
    scene_env.agent_pos, scene_env.agent_dir = (8, 1), SOUTH
    assert not cuts_off(scene_env, A.drop, LEFT)  # (8, 2): walked around
    scene_env.agent_pos, scene_env.agent_dir = (7, 2), WEST
    assert not cuts_off(scene_env, A.drop, LEFT)  # ahead is the door itself: no drop there
    scene_env.agent_pos, scene_env.agent_dir = (4, 2), EAST
    assert cuts_off(scene_env, A.drop, LEFT) and not cuts_off(scene_env, A.drop, LEFT[2:])
    # with the apple taken already, only the table is left to reach: the kitchen may go


@pytest.mark.parametrize("scene", ["hard", "house"])
def test_verifys_shortest_solutions_go_through(scene, tmp_path):
    from taskdecomp.problem import resolve
    from taskdecomp.scene.generate import generate_house
    from taskdecomp.train.config import TrainConfig
    from taskdecomp.verify import SceneDFA, solve

    if scene == "house":  # a four-room house whose optimum drops the key hemmed in
        text = generate_house(rooms=4, movables=3, locked=1, objectives=1, seed=1)
        (tmp_path / "house.yaml").write_text(text)
        scene = str(tmp_path / "house.yaml")
    problem = resolve(TrainConfig(preset="paper", scene=scene))
    env = make_reward_env(problem.scene, task=problem.task, subtasks=problem.subtasks,
                          reward="dense", keep_paths=True)  # fmt: skip
    dfa = SceneDFA(problem.scene, problem.task)
    for start in dfa.start_states():
        env.reset(seed=0)
        env.unwrapped.agent_dir = start.direction
        for action in solve(dfa, start, problem.subtasks).actions:
            *_, terminated, _, info = env.step(action)
        assert terminated and info["success"]


def test_the_add_on_sits_on_the_core_and_names_the_run():
    from taskdecomp.train.config import TrainConfig

    env = _env(True)
    assert isinstance(env, KeepPaths) and len(core_of(env).blockers) == 1
    assert (
        TrainConfig(preset="paper", keep_paths=True, navigation=True).reward_label
        == "dense-nav-paths"
    )
    assert "keep_paths" not in TrainConfig(preset="paper").overrides()


def test_the_rule_survives_a_copy_and_a_run_with_it_checkpoints(tmp_path):
    import pickle

    from taskdecomp.train.config import TrainConfig
    from taskdecomp.train.trainer import train

    env = make_reward_env("medium", reward="dense", keep_paths=True)
    env.reset(seed=0)
    copy = pickle.loads(pickle.dumps(env))  # as a rollout worker receives it
    (rule,) = core_of(copy).blockers
    assert rule.core is core_of(copy)  # the copy's rule reads the copy's progress
    config = TrainConfig(preset="paper", scene="medium", keep_paths=True, n_envs=4, n_steps=64,
                         batch_size=64, frames=2 * 256, save_interval=1, eval_episodes=0)  # fmt: skip
    train(config, tmp_path / "run", progress=False)
    assert list((tmp_path / "run" / "checkpoints").glob("update*.json"))
