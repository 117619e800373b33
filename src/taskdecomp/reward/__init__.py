"""Rewards from sub-tasks: the sub-task rules, Algorithm 1's dense reward, sparse and
potential-based variants and the shield in one core wrapper, and the add-ons (the navigation
potential, the idle penalty, the sub-task observation) as wrappers over it."""

from taskdecomp.registry import reward_env_id
from taskdecomp.reward.addons import ADDONS, AddOn, apply_addons, register_addon
from taskdecomp.reward.idle import IdlePenalty
from taskdecomp.reward.navigation import NAVIGATION_WEIGHT, NavigationShaping
from taskdecomp.reward.paths import KeepPaths
from taskdecomp.reward.registration import make_reward_env
from taskdecomp.reward.rules import completes, potential, subtask_reward, time_factor
from taskdecomp.reward.wrapper import REWARDS, RewardError, SubTaskReward, core_of

__all__ = [
    "ADDONS",
    "NAVIGATION_WEIGHT",
    "REWARDS",
    "AddOn",
    "IdlePenalty",
    "KeepPaths",
    "NavigationShaping",
    "RewardError",
    "SubTaskReward",
    "apply_addons",
    "completes",
    "core_of",
    "make_reward_env",
    "potential",
    "register_addon",
    "reward_env_id",
    "subtask_reward",
    "time_factor",
]
