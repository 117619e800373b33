"""The reward's research variants the studies tried and no preset uses, registered apart
from the add-ons the presets use (as CleanRL keeps its variants in files of their own):
still runnable (a keyword of ``make_reward_env``, a flag of ``train`` listed under 'research
variants') and reproducible (a run that used one keeps its name and its stack).

Holds:
    VARIANTS -- the idle penalty (:mod:`taskdecomp.reward.idle`), the target's compass
        (``ObserveTarget``, :mod:`taskdecomp.observations.plan`) and the plan starts
        (:mod:`taskdecomp.curriculum.plan_starts`).

The training's research variants (an annealed learning rate, a target KL, a separate
critic) are :mod:`taskdecomp.train.research`.
"""

from __future__ import annotations

from typing import Any

from taskdecomp.reward.addons import AddOn, flag_addon, register_addon
from taskdecomp.reward.errors import RewardError

__all__ = ["VARIANTS"]


def _nonnegative(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not value >= 0:
        raise RewardError(f"{name} must be at least 0, got {value!r}")
    return float(value)


def _fraction(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not 0 <= value <= 1:
        raise RewardError(f"{name} must be in [0, 1], got {value!r}")
    return float(value)


def _idle_penalty(env, value: float):
    from taskdecomp.reward.idle import IdlePenalty

    return IdlePenalty(env, value)


def _observe_target(env):
    from taskdecomp.observations.plan import ObserveTarget  # it imports reward's navigation

    return ObserveTarget(env)


def _plan_starts(env, value: float):
    from taskdecomp.curriculum.plan_starts import PlanStarts

    return PlanStarts(env, value)


VARIANTS = (
    AddOn(
        "idle_penalty",
        off=0.0,
        check=_nonnegative,
        label=lambda value: f"-idle{value:g}",
        wrap=_idle_penalty,
        kind="shaping",
        help="subtract this for a step that changes nothing (a wall bump, a blocked "
        "manipulation; ours)",
        research=True,
    ),
    flag_addon(
        "observe_target",
        "-target",
        _observe_target,
        "observation",
        "add where the sub-task's target is (ours)",
        research=True,
    ),
    AddOn(
        "plan_starts",
        off=0.0,
        check=_fraction,
        label=lambda value: f"-starts{value:g}",
        wrap=_plan_starts,
        kind="start states",
        help="part of the episodes started along the plan (ours)",
        research=True,
    ),
)
for _variant in VARIANTS:
    register_addon(_variant)
