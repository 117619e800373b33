"""Rewards from sub-tasks: the sub-task rules, Algorithm 1's dense reward, sparse and
potential-based variants and the shield in one core wrapper, and the add-ons (the navigation
potential, the ways kept open, the observations of the plan) as wrappers over it, the
research variants no preset uses registered apart (:mod:`taskdecomp.reward.research`).

The add-ons' table is read by every command's flags, so importing this package imports
only it; the wrappers are imported when first named here or when they wrap.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from taskdecomp.reward import research  # registers the research variants after the add-ons
from taskdecomp.reward.addons import ADDONS, AddOn, apply_addons, register_addon
from taskdecomp.reward.errors import RewardError

if TYPE_CHECKING:
    from taskdecomp.registry import reward_env_id
    from taskdecomp.reward.idle import IdlePenalty
    from taskdecomp.reward.navigation import NAVIGATION_WEIGHT, NavigationShaping
    from taskdecomp.reward.paths import KeepPaths
    from taskdecomp.reward.registration import make_reward_env
    from taskdecomp.reward.rules import completes, potential, subtask_reward, time_factor
    from taskdecomp.reward.wrapper import REWARDS, SubTaskReward, core_of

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
    "research",
]

_LAZY = {
    "reward_env_id": "taskdecomp.registry",
    "IdlePenalty": "taskdecomp.reward.idle",
    "NAVIGATION_WEIGHT": "taskdecomp.reward.navigation",
    "NavigationShaping": "taskdecomp.reward.navigation",
    "KeepPaths": "taskdecomp.reward.paths",
    "make_reward_env": "taskdecomp.reward.registration",
    "completes": "taskdecomp.reward.rules",
    "potential": "taskdecomp.reward.rules",
    "subtask_reward": "taskdecomp.reward.rules",
    "time_factor": "taskdecomp.reward.rules",
    "REWARDS": "taskdecomp.reward.wrapper",
    "SubTaskReward": "taskdecomp.reward.wrapper",
    "core_of": "taskdecomp.reward.wrapper",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'taskdecomp.reward' has no attribute {name!r}")
