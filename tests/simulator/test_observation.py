"""The scene env's observation image equals MiniGrid's own gen_obs on every step of random
rollouts: every bundled scene, a generated house, every direction, doors and containers
opened and closed, things carried."""

from __future__ import annotations

import numpy as np
import pytest
from minigrid.minigrid_env import MiniGridEnv

from taskdecomp.scene import load_scene, parse_scene
from taskdecomp.scene.generate import generate_house
from taskdecomp.simulator import SceneEnv


def _scenes():
    yield from (load_scene(name) for name in ("easy", "medium", "hard"))
    yield parse_scene(generate_house(rooms=4, movables=3, locked=1, objectives=1, seed=3))


@pytest.mark.parametrize("scene", list(_scenes()), ids=lambda s: s.name)
def test_the_image_is_minigrids(scene):
    env = SceneEnv(scene=scene, max_steps=400)
    rng = np.random.default_rng(0)
    steps = 0
    for episode in range(6):
        env.reset(seed=episode)
        for _ in range(400):
            # mostly moves and manipulations, so doors open and things get carried
            action = int(rng.choice(6, p=[0.2, 0.2, 0.3, 0.1, 0.1, 0.1]))
            obs, _, terminated, truncated, _ = env.step(action)
            expected = MiniGridEnv.gen_obs(env)["image"]
            assert np.array_equal(obs["image"], expected), (episode, steps)
            assert obs["image"].dtype == expected.dtype == np.uint8
            steps += 1
            if terminated or truncated:
                break
    assert steps > 500
