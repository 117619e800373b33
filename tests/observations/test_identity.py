"""The observation of the identity of the current sub-task's things (ours; --any-command's)."""

from __future__ import annotations

from minigrid.core.constants import COLOR_TO_IDX, OBJECT_TO_IDX

from taskdecomp.observations.identity import IDENTITY_TYPES, ObserveIdentity
from taskdecomp.reward import make_reward_env
from taskdecomp.reward.wrapper import core_of


def test_observe_identity_gives_the_type_and_colour_of_the_sub_tasks_things():
    env = make_reward_env("medium", reward="dense", observe_identity=True)
    assert isinstance(env, ObserveIdentity)
    obs, info = env.reset(seed=1)
    first = core_of(env).subtasks[0]
    assert info["subtask"] == first.text and first.target is None  # open door
    door = env.unwrapped.objects[first.object]
    code = obs["identity"]
    part = len(IDENTITY_TYPES) + len(COLOR_TO_IDX)
    assert code[IDENTITY_TYPES.index(OBJECT_TO_IDX["door"])] == 1
    assert code[len(IDENTITY_TYPES) + COLOR_TO_IDX[door.color]] == 1
    assert code.sum() == 2 and not code[part:].any()  # no target: the second part is 0
