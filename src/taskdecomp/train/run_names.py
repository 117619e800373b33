"""The readable parts of a run's name, and the variant's description in a report's table.

Holds:
    run_label, label_parts -- the preset and its overrides, short: a run name's (and
        TensorBoard's) part, whole or in its parts.
    MAX_RUN_NAME -- the longest run name (a run's folder).
    reward_label -- the reward, its add-ons and the training settings off the paper's, in
        full: the variant column of a report's table.
    task_label -- the task's words or a spec's hash, '' for the scene's task.
"""

from __future__ import annotations

import hashlib
from typing import TYPE_CHECKING

from taskdecomp.reward.addons import ADDONS, addon_label
from taskdecomp.reward_names import REWARDS
from taskdecomp.train.settings import RENAMED

if TYPE_CHECKING:
    from taskdecomp.train.config import TrainConfig

__all__ = ["MAX_RUN_NAME", "label_parts", "reward_label", "run_label", "task_label"]

MAX_RUN_NAME = 48
#: a setting's short name in a run label (a reward add-on's is its own label); another
#: setting's is its words' initials
SHORT = {
    "solved_hold": "hold",
    "solved_guard": "guard",
    "guard_forget": "forget",
    "keep_best": "best",
    "eval_interval": "eval",
    "stop_when_solved": "stop",
    "stop_when_optimal": "opt",
    "frames": "f",
    "learning_rate": "lr",
    "solved_learning_rate": "slr",
    "separate_critic": "sep",
    "anneal_lr": "anneal",
    "target_kl": "kl",
}
#: settings named apart in a run name (scene, task, seed), and those of how long or how a
#: run is measured or computed, not what it trains: in its identity, not its label
_IN_NAME = ("scene", "task", "spec", "seed", "frames", "eval_episodes", "save_interval",
            "torch_threads", "update_threads", "verify_budget", "strict_verify")  # fmt: skip
_VALUE_ALONE = {
    "reward": lambda v: v,
    "algorithm": lambda v: {"recurrent-ppo-segment": "segment"}.get(v, v),
    "planner": lambda v: {"q-learning": "q"}.get(v, v),
    "optimal_measure": lambda v: v,
    "shield": lambda v: "shield" if v else "noshield",
}


#: the settings' order when the published runs were named (TrainConfig's fields then): a
#: label lists its parts in it, so no published name changes; a setting not in it follows
#: them, in TrainConfig.settings() order
PUBLISHED_ORDER = (
    "preset", "scene", "task", "spec", "reward", "shield", "seed", "planner", "frames",
    "algorithm", "rollout_workers", "recurrence", "observe_subtask", "observe_target",
    "observe_kind", "observe_route", "route_drops", "keep_paths", "plan_starts", "navigation",
    "idle_penalty", "n_envs", "n_steps", "learning_rate", "anneal_lr", "solved_learning_rate",
    "solved_hold", "solved_guard", "guard_forget", "gamma", "gae_lambda", "ent_coef",
    "vf_coef", "max_grad_norm", "clip_range", "target_kl", "n_epochs", "batch_size",
    "adam_eps", "lstm_hidden_size", "separate_critic", "max_steps", "save_interval",
    "stop_when_solved", "stop_when_optimal", "optimal_measure", "verify_budget",
    "strict_verify", "torch_threads", "update_threads", "eval_interval", "eval_episodes",
    "keep_best",
)  # fmt: skip
_RANK = {name: rank for rank, name in enumerate(PUBLISHED_ORDER)}
_FIRST_NAME = {now: first for first, now in RENAMED.items()}


def _part(name: str, value) -> str:
    if name in _VALUE_ALONE:
        return _VALUE_ALONE[name](value)
    if name in ADDONS:  # the add-on's own label: '-nav', 'nonav', '-idle0.1'
        addon = ADDONS[name]
        if isinstance(addon.off, bool):
            return addon.label(True).lstrip("-") if value else "no" + addon.label(True).lstrip("-")
        return addon.label(value).lstrip("-")
    # a renamed setting by its first name's initials: a run's folder keeps its name
    short = SHORT.get(name) or "".join(word[0] for word in _FIRST_NAME.get(name, name).split("_"))
    if isinstance(value, bool):
        return short if value else f"no{short}"
    if value is None:
        return f"no{short}"
    return f"{short}{value:g}" if isinstance(value, float) else f"{short}{value}"


def label_parts(preset: str, overrides: dict) -> list[str]:
    """The preset, then a part per override in PUBLISHED_ORDER, the reward and the
    algorithm by their names ('paper', 'q', 'segment', 'stop50')."""
    reward = overrides.get("reward")
    names = sorted(overrides, key=lambda name: _RANK.get(name, len(_RANK)))  # stable: then as given
    parts = [
        _part(name, overrides[name])
        for name in names
        if name not in _IN_NAME
        and not (name == "shield" and reward is not None and overrides[name] == REWARDS[reward])
    ]
    return [preset, *parts]


def run_label(preset: str, overrides: dict) -> str:
    """'home-v1' for the preset as it is, 'paper-q-segment-stop50', 'home-v1-nonav'."""
    return "-".join(label_parts(preset, overrides))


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
