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


@pytest.mark.parametrize(
    ("name", "text"),
    [
        ("hard", None),
        ("medium", "F(on(apple, table) & at(living room)) & G(open(door) -> G open(door))"),
    ],
)
def test_the_image_stays_minigrids_through_the_shields_undo(name, text):
    """The shield undoes a manipulation (Algorithm 1) or a step that breaks the spec's
    constraint behind the env's back: the next observation still sees the undone cell."""
    from taskdecomp.ltl import make_spec
    from taskdecomp.planner.cache import cached_subtasks
    from taskdecomp.planner.plan import make_plan
    from taskdecomp.reward.wrapper import SubTaskReward
    from taskdecomp.task import default_task

    scene = load_scene(name)
    spec = make_spec(scene, text) if text else None
    subtasks = (
        make_plan(scene, [], spec=spec).subtasks
        if spec
        else cached_subtasks(scene, (default_task(scene),))
    )
    env = SubTaskReward(SceneEnv(scene, spec=spec, max_steps=300), subtasks, "dense", shield=True)
    rng = np.random.default_rng(1)
    undone = 0
    for episode in range(8):
        env.reset(seed=episode)
        scene_env = env.unwrapped
        for action in rng.choice(6, size=300, p=[0.15, 0.15, 0.3, 0.14, 0.13, 0.13]):
            before = scene_env.front_key()
            _, _, terminated, truncated, _ = env.step(action)
            undone += action >= 3 and scene_env.front_key() == before
            # the wrapper hands back its last image when it undoes; the env's next one is new
            assert np.array_equal(
                scene_env.gen_obs()["image"], MiniGridEnv.gen_obs(scene_env)["image"]
            )
            if terminated or truncated:
                break
    assert undone > 50
