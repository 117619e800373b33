"""Rewards from sub-tasks: the sub-task rules, Algorithm 1's dense reward, sparse and
potential-based variants, the navigation potential, and the shield, as one Gymnasium wrapper."""

from taskdecomp.registry import reward_env_id
from taskdecomp.reward.registration import cached_subtasks, make_reward_env
from taskdecomp.reward.rules import completes, potential, subtask_reward, time_factor
from taskdecomp.reward.wrapper import NAVIGATION_WEIGHT, REWARDS, RewardError, SubTaskReward

__all__ = [
    "NAVIGATION_WEIGHT",
    "REWARDS",
    "RewardError",
    "SubTaskReward",
    "cached_subtasks",
    "completes",
    "make_reward_env",
    "potential",
    "reward_env_id",
    "subtask_reward",
    "time_factor",
]
