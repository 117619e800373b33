"""Research variants of PPO the studies tried and no preset uses: each a setting and what it
does to Stable-Baselines3's arguments, kept here apart from the core (as CleanRL keeps its
variants in files of their own). Still runnable (a flag each, listed under 'research
variants' in ``train --help``) and reproducible (a run that used one keeps its name).

Holds:
    VARIANTS -- anneal_lr, target_kl, separate_critic.
    apply_research -- SB3's keyword arguments of a run with its variants applied.

The reward's research variants (the idle penalty, the target's compass, the plan starts)
are add-ons: :mod:`taskdecomp.reward.research`.
"""

from __future__ import annotations

from typing import Any

from taskdecomp.train.settings import Range, Setting, register_setting

__all__ = ["VARIANTS", "apply_research"]

GROUP = "research variant"

VARIANTS = (
    Setting(
        "anneal_lr",
        "bool",
        False,
        "anneal the learning rate linearly to 0 over the frames (PPO's recipe; Table A2: constant)",
        None,
        GROUP,
    ),
    Setting(
        "target_kl",
        "float | None",
        None,
        "end an update's epochs once the KL to the old policy passes 1.5x this (SB3's; "
        "default: none, as Table A2)",
        Range(0, None, low_open=True),
        GROUP,
    ),
    Setting(
        "separate_critic",
        "bool",
        False,
        "the critic its own convolutions and LSTM, trained by the value loss (ours; by "
        "default the critic is a head on the policy's LSTM, its gradient stopped there)",
        None,
        GROUP,
    ),
)
register_setting(*VARIANTS)


def apply_research(config, hyperparameters: dict[str, Any], recurrent: bool) -> dict[str, Any]:
    """``hyperparameters`` (SB3's keywords of the core settings) with the run's variants."""
    from stable_baselines3.common.utils import LinearSchedule

    result = {**hyperparameters, "target_kl": config.target_kl}
    if config.anneal_lr:
        # SB3's progress runs over config.frames across resumes (reset_num_timesteps=False)
        result["learning_rate"] = LinearSchedule(config.learning_rate, 0.0, 1.0)
    if config.separate_critic:
        kwargs = {**result["policy_kwargs"], "share_features_extractor": False}
        if recurrent:
            kwargs.update(shared_lstm=False, enable_critic_lstm=True)
        result["policy_kwargs"] = kwargs
    return result
