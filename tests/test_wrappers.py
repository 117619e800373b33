"""Plain Stable-Baselines3 on every registered id, through `taskdecomp.wrappers.BoxObservation`."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.env_checker import check_env

import taskdecomp  # noqa: F401  (registers the ids)
from taskdecomp.wrappers import MISSION_BYTES, BoxObservation

IDS = sorted(i for i in gym.registry if i.startswith("taskdecomp/"))


def test_every_bundled_scene_and_reward_is_registered():
    assert len(IDS) == 14  # 3 scenes x (bare, sparse, dense, potential) + Scene and SceneReward
    assert {"taskdecomp/Scene-v0", "taskdecomp/SceneReward-v0", "taskdecomp/Hard-Dense-v0"} <= set(
        IDS
    )


def test_the_observation_is_boxes_only_and_in_its_space():
    env = BoxObservation(
        gym.make(
            "taskdecomp/Hard-Dense-v0", observe_subtask=True, observe_route=True, observe_kind=True
        ),
        mission=True,
    )
    assert all(isinstance(s, gym.spaces.Box) for s in env.observation_space.spaces.values())
    assert sorted(env.observation_space.spaces) == [
        "direction",
        "image",
        "kind",
        "mission",
        "route",
        "subtask",
    ]
    obs, info = env.reset(seed=3)
    assert obs in env.observation_space
    raw = env.unwrapped.gen_obs()
    assert obs["direction"].argmax() == raw["direction"] and obs["direction"].sum() == 1
    assert obs["subtask"].argmax() == info["subtask_index"]
    assert np.array_equal(np.round(obs["image"] * env.scale).astype(np.uint8), raw["image"])
    text = bytes(obs["mission"][obs["mission"] > 0]).decode()
    assert text == raw["mission"] and len(obs["mission"]) == MISSION_BYTES
    for _ in range(50):
        obs, *_ = env.step(env.action_space.sample())
        assert obs in env.observation_space
    check_env(env, warn=False)  # SB3's own checks of spaces, reset and step


def test_the_mission_is_left_out_by_default_and_a_text_space_refused():
    env = BoxObservation(gym.make("taskdecomp/Medium-v0"))
    assert sorted(env.observation_space.spaces) == ["direction", "image"]
    with pytest.raises(TypeError, match="Dict observation"):
        BoxObservation(gym.make("CartPole-v1"))


@pytest.mark.slow
@pytest.mark.parametrize("env_id", IDS)
def test_plain_sb3_ppo_trains_for_2048_steps(env_id):
    torch.set_num_threads(1)  # two threads on two busy cores are ten times slower
    env = BoxObservation(gym.make(env_id))
    model = PPO(
        "MultiInputPolicy", env, n_steps=256, batch_size=64, n_epochs=1, seed=1, device="cpu"
    )
    model.learn(2048)
    assert model.num_timesteps == 2048
    action, _ = model.predict(env.reset(seed=1)[0], deterministic=True)
    assert env.action_space.contains(int(action))
