"""The readable parts of a run's name: the variant and the task.

Holds:
    reward_label -- the reward, its add-ons and the training settings off the paper's.
    task_label -- the task's words or a spec's hash, '' for the scene's task.
"""

from __future__ import annotations

import hashlib
from typing import TYPE_CHECKING

from taskdecomp.reward_names import REWARDS

if TYPE_CHECKING:
    from taskdecomp.train.config import TrainConfig

__all__ = ["reward_label", "task_label"]


def reward_label(config: TrainConfig) -> str:
    """'dense', or 'dense-noshield' / 'sparse-shield' when the shield is not the reward's
    default; '-nav' adds the navigation potential, '-idle0.1' the idle penalty, '-subtask'
    and '-target' the observations, '-ppo' the algorithm without memory, '-segment'
    sb3-contrib's whole-segment RecurrentPPO, '-rec4' another recurrence, '-sep' the
    critic's own network, '-anneal' the annealed learning rate, '-slr0.0001' the learning
    rate once solved ('-hold50' after a hold of its own), '-guard1.5' the solved guard
    ('-forget': clearing the memory a policy it undoes wrote), '-kl0.02' a target KL,
    '-opt1.1' the stop at a near-optimal greedy policy (every start within 1.1x) and
    '-optmean1.1' the stop when the mean over the starts is, '-best' the best greedy check
    kept as the run's policy."""
    label = config.reward
    if config.shield is not None and config.shield != REWARDS[config.reward]:
        label += "-shield" if config.shield else "-noshield"
    from taskdecomp.reward.addons import addon_label

    label += addon_label(config.addon_values())
    if config.algorithm != "recurrent-ppo":
        label += (
            "-segment" if config.algorithm == "recurrent-ppo-segment" else f"-{config.algorithm}"
        )
    elif config.recurrence != 8:
        label += f"-rec{config.recurrence}"
    if config.rollout_workers != 1:
        label += f"-w{config.rollout_workers}"
    if config.separate_critic:
        label += "-sep"
    if config.anneal_lr:
        label += "-anneal"
    if config.solved_learning_rate is not None:
        label += f"-slr{config.solved_learning_rate:g}"
    if config.solved_hold:
        label += f"-hold{config.solved_hold}"
    if config.solved_guard:
        label += f"-guard{config.solved_guard:g}" + ("-forget" if config.guard_forget else "")
    if config.target_kl is not None:
        label += f"-kl{config.target_kl:g}"
    if config.stop_when_optimal:
        measure = "" if config.optimal_measure == "longest" else config.optimal_measure
        label += f"-opt{measure}{config.stop_when_optimal:g}"
    if config.keep_best:
        label += "-best"
    return label


def task_label(config: TrainConfig) -> str:
    """'' for the scene's task, else '-' and the task's words joined ('-apple-fridge');
    a spec: '-spec' and 8 hex digits of its text's hash."""
    if config.spec is not None:
        return "-spec" + hashlib.sha256(config.spec.encode()).hexdigest()[:8]
    if config.task is None:
        return ""
    words = [w for w in config.task.lower().split() if w.isalnum() and w not in ("the", "a", "an")]
    return "-" + "-".join(words[1:5])
