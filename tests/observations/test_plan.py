"""The observations of the sub-task's kind and of the way to its target (ours)."""

from __future__ import annotations

import copy

import numpy as np
import pytest
from gymnasium import spaces
from gymnasium.utils.env_checker import check_env

from taskdecomp.observations.plan import KINDS
from taskdecomp.reward import make_reward_env
from taskdecomp.reward.navigation import target_cell
from taskdecomp.reward.rules import ACTION_OF_VERB
from taskdecomp.reward.wrapper import RewardError, core_of
from taskdecomp.scene import parse_scene
from taskdecomp.scene.generate import generate_house
from taskdecomp.simulator import HomeActions as A
from taskdecomp.simulator.navigation import path_to_face
from taskdecomp.train.config import ConfigError, TrainConfig
from taskdecomp.train.envs import PolicyObservation
from taskdecomp.train.network import MiniGridCNN

SOUTH = 1


def observed(scene, **kwargs):
    return make_reward_env(scene, "dense", observe_kind=True, observe_route=True, **kwargs)


def follower(obs, step: int) -> int:
    """An agent that reads only ``kind`` and ``route``: the manipulation when it may be done,
    else a move the route shows, else a turn (or, to find a floor for a drop, a step)."""
    kind, route = obs["kind"], obs["route"]
    if not kind[: len(KINDS)].any():  # all done: walk into the task's room
        return A.forward if route[0] else A.right
    verb = KINDS[int(np.argmax(kind[: len(KINDS)]))]
    if kind[-1]:
        return ACTION_OF_VERB[verb]
    if verb == "drop" and not route[:4].any():  # anywhere: look for a floor
        return A.forward if step % 3 == 0 else A.right
    if route[0]:
        return A.forward
    return A.left if route[3] and not route[1] else A.right


def run_episode(env, agent, seed: int) -> tuple[dict, int]:
    """One episode of ``agent(obs, step)`` from ``env.reset(seed=seed)``, at most 400
    steps: its last info and its steps."""
    obs, _ = env.reset(seed=seed)
    for step in range(400):
        obs, _, terminated, truncated, info = env.step(agent(obs, step))
        if terminated or truncated:
            break
    return info, step + 1


@pytest.mark.filterwarnings("ignore:.*is different from the unwrapped version")
def test_kind_is_the_current_verb_and_says_when_the_target_is_ahead():
    env = observed("medium")
    check_env(env, skip_render_check=True)
    obs, _ = env.reset(seed=0)
    core = core_of(env)
    scene_env = core.scene_env
    for sub in core.subtasks[:3]:
        assert obs["kind"][KINDS.index(sub.verb)] == 1 and obs["kind"].sum() <= 2
        for action in path_to_face(scene_env, target_cell(scene_env, sub)):
            assert obs["kind"][-1] == 0
            obs, *_ = env.step(action)
        assert obs["kind"][-1] == 1  # facing the door, the fridge, the apple's fridge
        obs, *_ = env.step(ACTION_OF_VERB[sub.verb])
    assert obs["kind"][KINDS.index("put")] == 1


def test_kind_says_where_a_drop_may_be_done():
    env = observed(parse_scene(generate_house(4, 3, 1, 1)), keep_paths=True)
    obs, _ = env.reset(seed=0)
    core = core_of(env)
    scene_env = core.scene_env
    assert [sub.verb for sub in core.subtasks[:2]] == ["take", "drop"]
    for action in path_to_face(scene_env, target_cell(scene_env, core.subtasks[0])):
        obs, *_ = env.step(action)
    obs, *_ = env.step(A.pickup)
    seen = set()
    for step in range(40):  # look around on the way: each drop done where, and only where, said
        ready = bool(obs["kind"][-1])
        trial = copy.deepcopy(env)
        trial.step(A.drop)
        assert (core_of(trial).done == 2) == ready, (step, scene_env.agent_pos)
        seen.add(ready)
        obs, *_ = env.step(A.forward if step % 4 == 0 else A.right)
    assert seen == {True, False} and core.done == 1


def houses():
    yield "hard"
    yield parse_scene(generate_house(4, 3, 1, 1))
    yield parse_scene(generate_house(3, 2, 1, 4, objectives=2))  # a formula's final room


@pytest.mark.parametrize("scene", list(houses()), ids=["hard", "four-rooms", "two-objectives"])
def test_an_agent_that_follows_the_route_carries_out_the_task(scene):
    env = observed(scene, keep_paths=True)
    for seed in range(3):
        info, _ = run_episode(env, follower, seed)
        assert info["success"], (seed, info["subtasks_done"], info["subtasks_total"])


def test_the_route_is_drawn_again_once_a_thing_is_put_in_the_way():
    # medium without the shield: the apple taken from the fridge, then put down on the one
    # cell between the agent and the door to the table's room
    env = observed("medium", shield=False)
    obs, _ = env.reset(seed=0)
    core = core_of(env)
    scene_env = core.scene_env
    for sub in core.subtasks[:3]:
        for action in path_to_face(scene_env, target_cell(scene_env, sub)):
            obs, *_ = env.step(action)
        obs, *_ = env.step(ACTION_OF_VERB[sub.verb])
    assert tuple(scene_env.agent_pos) == (4, 2) and core.subtasks[core.done].verb == "put"
    while scene_env.agent_dir != SOUTH:
        obs, *_ = env.step(A.right)
    assert list(obs["route"]) == [1, 0, 0, 0, 0]  # ahead, to the door
    obs, *_ = env.step(A.drop)  # the apple on (4, 3): the table out of reach
    assert scene_env.carrying is None and not obs["route"].any()
    obs, *_ = env.step(A.pickup)
    assert list(obs["route"]) == [1, 0, 0, 0, 0]


def test_the_network_reads_the_kind_and_the_route():
    env = PolicyObservation(observed("medium", observe_target=True))
    space = env.observation_space
    assert sorted(space.spaces) == ["image", "kind", "route", "target"]
    image = space["image"].shape
    channels_first = {**space.spaces, "image": spaces.Box(0, 255, (image[2], image[0], image[1]))}
    cnn = MiniGridCNN(spaces.Dict(channels_first))  # SB3 gives the image channels first
    assert cnn.vectors == ["target", "kind", "route"] and cnn.features_dim == 64 + 3 + 7 + 5


def test_a_routed_drop_leads_into_the_next_targets_room_and_shortens_the_episode():
    scene = parse_scene(generate_house(4, 3, 1, 1))
    plain = observed(scene, keep_paths=True)
    routed = observed(scene, keep_paths=True, route_drops=True)
    obs, _ = routed.reset(seed=0)
    core, scene_env = core_of(routed), core_of(routed).scene_env
    for action in [*path_to_face(scene_env, target_cell(scene_env, core.subtasks[0])), A.pickup]:
        obs, *_ = routed.step(action)
    after = next(s for s in core.subtasks[core.done + 1 :] if target_cell(scene_env, s))
    room = scene.room_of(target_cell(scene_env, after))
    assert core.subtasks[core.done].verb == "drop" and room != scene.room_of(scene_env.agent_pos)
    assert obs["route"][:4].any() and not obs["route"][4]
    for _ in range(60):  # along the drop's route, into the room of the next take's target
        if obs["route"][4]:
            break
        assert not obs["kind"][-1]  # no drop on the way
        obs, *_ = routed.step(follower(obs, 0))
    assert obs["route"][4] and scene.room_of(scene_env.agent_pos) == room
    for seed in range(3):  # carried there, the thing is not fetched back from afar
        plain_info, steps_plain = run_episode(plain, follower, seed)
        routed_info, steps_routed = run_episode(routed, follower, seed)
        assert plain_info["success"] and routed_info["success"], seed
        assert steps_routed < steps_plain, seed


def test_route_drops_needs_the_route():
    with pytest.raises(RewardError, match="route_drops works on observe_route"):
        make_reward_env("medium", "dense", route_drops=True)
    with pytest.raises(ConfigError, match="route_drops works on observe_route"):
        TrainConfig(preset="paper", route_drops=True).check()


def test_a_route_pickled_before_the_drops_were_routed_reads_as_without():
    # a run's checkpoint pickles its envs: one of an earlier version has no ``drops``
    import pickle

    from taskdecomp.observations.plan import ObserveRoute

    env = observed(parse_scene(generate_house(4, 3, 1, 1)), keep_paths=True)
    env.reset(seed=0)
    core = core_of(env)
    for action in [
        *path_to_face(core.scene_env, target_cell(core.scene_env, core.subtasks[0])),
        A.pickup,
    ]:
        env.step(action)
    assert core.subtasks[core.done].verb == "drop"  # where the drops are read
    inner = env
    while not isinstance(inner, ObserveRoute):
        inner = inner.env
    del inner.__dict__["drops"]
    old = pickle.loads(pickle.dumps(env))
    assert [list(old.step(A.left)[0]["route"]) for _ in range(4)] == [
        list(env.step(A.left)[0]["route"]) for _ in range(4)
    ]
