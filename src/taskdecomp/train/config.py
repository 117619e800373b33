"""A training run's settings: a preset (:mod:`taskdecomp.train.presets`) and settings over it.

Holds:
    TrainConfig -- every setting of one run, each described in a line (the --help), its
        field defaults the base (the paper's Table A2 with rl-starter-files' defaults) that
        presets are written over. ``TrainConfig(**settings)`` is the recommended preset with
        ``settings`` over it, ``TrainConfig(preset="paper", ...)`` the paper's. A run is
        identified by ``identity()``: its preset, the settings it gives over it (resolved:
        the shield the reward takes) and a digest of the scene file; ``run_name`` is
        ``scene__label__seedN__<hash of the identity>``, at most 48 characters.
    ALGORITHMS -- the backends' names (:mod:`taskdecomp.train.backends`).
    OPTIMAL_MEASURES -- what a near-optimal stop bounds: the longest greedy episode, or the mean.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from taskdecomp.files import safe_slug
from taskdecomp.reward_names import REWARDS
from taskdecomp.train.checks import ALGORITHMS, OPTIMAL_MEASURES
from taskdecomp.train.presets import DEFAULT_PRESET, PRESETS, SCHEMA, resolve_settings
from taskdecomp.train.run_names import (
    MAX_RUN_NAME,
    label_parts,
    reward_label,
    run_label,
    task_label,
)
from taskdecomp.train.settings import (
    NONNEGATIVE,
    POSITIVE,
    SEEDS,
    ConfigError,
    Range,
    _doc,
    check_value,
    read_run_config,
)

__all__ = [
    "ALGORITHMS",
    "OPTIMAL_MEASURES",
    "ConfigError",
    "Range",
    "TrainConfig",
    "check_value",
    "read_run_config",
]


@dataclass(frozen=True, init=False)
class TrainConfig:
    """One training run: a preset and settings over it (the field defaults: Table A2, the
    rest rl-starter-files' defaults)."""

    preset: str = _doc(
        "the named settings the others go over (presets: "
        + ", ".join(PRESETS)
        + "; home is the newest home-vN)",
        default=DEFAULT_PRESET,
    )
    scene: str = _doc("a bundled scene or a scene file", default="medium")
    task: str | None = _doc(
        'the task in words, e.g. "put the apple on the table" (default: the scene\'s)',
        default=None,
    )
    spec: str | None = _doc(
        'a task with time, an LTLf formula, e.g. "F(on(key, table) & F on(apple, table))"',
        default=None,
    )
    reward: str = _doc("sparse, dense or potential", default="dense")
    shield: bool | None = _doc(
        "block out-of-order manipulation (default: the reward's)", default=None
    )
    seed: int = _doc(
        "seed of the policy and the envs (sub-tasks: planned with seed 1)", SEEDS, default=1
    )
    planner: str = _doc(
        "optimal (A*, proven shortest) or q-learning (Table A1's, the paper's) for the sub-tasks",
        default="optimal",
    )
    frames: int = _doc("frames to train (Table A2: 614,400)", Range(1, 10**10), default=614_400)
    algorithm: str = _doc(
        "recurrent-ppo (PPO + LSTM, truncated BPTT over recurrence steps, as torch-ac), "
        "recurrent-ppo-segment (sb3-contrib's RecurrentPPO: whole rollout segments; the "
        "published studies') or ppo (no memory)",
        default="recurrent-ppo",
    )
    rollout_workers: int = _doc(
        "processes collecting the rollouts of recurrent-ppo, each stepping a group of the envs "
        "with a copy of the policy (1: all in this one; a run's log depends on the number)",
        Range(1, 64),
        default=1,
    )
    recurrence: int = _doc(
        "steps of backpropagation through time of recurrent-ppo (torch-ac's, the paper's: 8); "
        "divides frames_per_proc and batch_size",
        Range(1, 10**6),
        default=8,
    )
    observe_subtask: bool = _doc("add the sub-task index to the observation", default=False)
    observe_target: bool = _doc("add where the sub-task's target is (ours)", default=False)
    observe_kind: bool = _doc(
        "add the sub-task's verb and whether its target is ahead (ours)", default=False
    )
    observe_route: bool = _doc("add the moves toward the sub-task's target (ours)", default=False)
    route_drops: bool = _doc(
        "observe_route also routes a drop, into the next sub-task's target's room (ours)",
        default=False,
    )
    observe_identity: bool = _doc(
        "add the kind and colour of the sub-task's thing and its target (ours; --any-command's)",
        default=False,
    )
    keep_paths: bool = _doc(
        "the shield also blocks a drop that cuts the agent off from a cell (ours)", default=False
    )
    plan_starts: float = _doc(
        "part of the episodes started along the plan (ours)", Range(0, 1), default=0.0
    )
    navigation: bool = _doc(
        "add the navigation potential (distance to the sub-task's target; ours)", default=False
    )
    idle_penalty: float = _doc(
        "subtract this for a step that changes nothing (a wall bump, a blocked manipulation; ours)",
        NONNEGATIVE,
        default=0.0,
    )
    procs: int = _doc("parallel environments (Table A2: 16)", Range(1, 1024), default=16)
    frames_per_proc: int = _doc(
        "frames per environment per update (Table A2: 128)", Range(1, 2**16), default=128
    )
    learning_rate: float = _doc("Adam's learning rate", Range(0, 1, low_open=True), default=0.001)
    anneal_lr: bool = _doc(
        "anneal the learning rate linearly to 0 over the frames (PPO's recipe; Table A2: constant)",
        default=False,
    )
    solved_learning_rate: float | None = _doc(
        "Adam's learning rate once success has held for solved_hold's or stop_when_solved's "
        "updates, for a run trained on past the hold (ours; default: learning_rate throughout)",
        Range(0, 1, low_open=True),
        default=None,
    )
    solved_hold: int = _doc(
        "updates success >= 0.9 holds before solved_learning_rate or solved_guard takes over "
        "in a run trained to its frames (0: stop_when_solved's, with stop_when_optimal to "
        "train on past it)",
        NONNEGATIVE,
        default=0,
    )
    solved_guard: float = _doc(
        "after solved_hold, undo an update whose next rollout has this factor more frames per "
        "ended episode than the last 10 rollouts that passed, or success under 0.9 (ours; 0: "
        "never)",
        NONNEGATIVE,
        default=0.0,
    )
    guard_forget: bool = _doc(
        "when the solved guard puts a policy back, clear the LSTM's memory of the episodes "
        "in progress, written by the policy undone (ours)",
        default=False,
    )
    discount: float = _doc("gamma", Range(0, 1, low_open=True), default=0.99)
    gae_lambda: float = _doc("GAE's lambda", Range(0, 1), default=0.95)
    entropy_coef: float = _doc("entropy bonus", Range(0, 10), default=0.01)
    value_loss_coef: float = _doc("value loss weight", Range(0, 100), default=0.5)
    max_grad_norm: float = _doc("gradient clipping", Range(0, None, low_open=True), default=0.5)
    clip_eps: float = _doc("PPO's clip range", Range(0, 1, True, True), default=0.2)
    target_kl: float | None = _doc(
        "end an update's epochs once the KL to the old policy passes 1.5x this (SB3's; "
        "default: none, as Table A2)",
        Range(0, None, low_open=True),
        default=None,
    )
    epochs: int = _doc("PPO epochs per update", Range(1, 1000), default=4)
    batch_size: int = _doc("minibatch size in frames (2 or more)", Range(2, None), default=256)
    adam_eps: float = _doc("Adam's epsilon", Range(0, 1, True), default=1e-8)
    memory_size: int = _doc("LSTM hidden units (rl-starter-files: 64)", Range(1, 4096), default=64)
    separate_critic: bool = _doc(
        "the critic its own convolutions and LSTM, trained by the value loss (ours; by "
        "default the critic is a head on the policy's LSTM, its gradient stopped there)",
        default=False,
    )
    max_steps: int = _doc(
        "episode limit in steps (the seed code's 1000)", Range(1, 10**7), default=1000
    )
    save_interval: int = _doc("updates between checkpoints (Table A2: 10)", POSITIVE, default=10)
    stop_when_solved: int = _doc(
        "stop after success >= 0.9 held this many updates (0: never)", NONNEGATIVE, default=0
    )
    stop_when_optimal: float = _doc(
        "stop only at a greedy check that succeeds from every start within this factor of "
        "verify's optimum (and after stop_when_solved's hold, if set); needs eval_interval "
        "(0: no such rule)",
        NONNEGATIVE,
        default=0.0,
    )
    optimal_measure: str = _doc(
        "what stop_when_optimal bounds: longest (every start within the factor) or mean (the "
        "mean over the starts, as the table's greedy length / optimum)",
        default="longest",
    )
    verify_budget: int = _doc(
        "states per start direction verify's search may take before training (past it the "
        "run trains anyway, saying so, unless strict_verify)",
        Range(1, 10**8),
        default=200_000,
    )
    strict_verify: bool = _doc(
        "refuse to train when verify cannot prove a solution within verify_budget",
        default=False,
    )
    torch_threads: int = _doc("torch CPU threads (0: torch's default)", Range(0, 256), default=1)
    update_threads: int = _doc(
        "torch CPU threads of recurrent-ppo's update alone (0: torch_threads)",
        Range(0, 256),
        default=0,
    )
    eval_interval: int = _doc(
        "updates between greedy checks from every start direction during training, kept in "
        "eval.csv; the best policy is saved as best_model.zip (0: none)",
        NONNEGATIVE,
        default=0,
    )
    eval_episodes: int = _doc(
        "episodes of each evaluation (greedy, sampled) after training", Range(0, 10**5), default=20
    )
    keep_best: bool = _doc(
        "the run's policy (model.zip) is the best of its greedy checks if one succeeded from "
        "some start, the last update's last_model.zip (ours; needs eval_interval; default: "
        "the last update's)",
        default=False,
    )

    def __init__(self, preset: str = DEFAULT_PRESET, **settings: Any) -> None:
        name, values = resolve_settings(_base(type(self)), preset, settings)  # type: ignore[arg-type]
        object.__setattr__(self, "preset", name)
        for key, value in values.items():
            object.__setattr__(self, key, value)

    @property
    def frames_per_update(self) -> int:
        return self.procs * self.frames_per_proc

    @property
    def shield_on(self) -> bool:
        return REWARDS[self.reward] if self.shield is None else self.shield

    @property
    def reward_label(self) -> str:
        """The variant's readable label ('dense-nav-slr0.0001'; :func:`run_names.reward_label`)."""
        return reward_label(self)

    @property
    def task_label(self) -> str:
        """'' for the scene's task, else its words or a spec's hash (`run_names.task_label`)."""
        return task_label(self)

    def scene_task_spec(self):
        """The loaded scene, the Task and the TaskSpec of this run (None without ``spec`` or
        words with order or constraints); with a spec the Task is its last placement."""
        from taskdecomp.ltl import resolve_task
        from taskdecomp.scene import load_scene

        scene = load_scene(self.scene)
        task, spec = resolve_task(scene, self.task, self.spec)
        return scene, task, spec

    @property
    def scene_label(self) -> str:
        return Path(self.scene).stem if self.scene.endswith((".yaml", ".yml")) else self.scene

    def addon_values(self) -> dict:
        """The reward add-ons' settings (:data:`taskdecomp.reward.addons.ADDONS`) of this run."""
        from taskdecomp.reward.addons import ADDONS

        return {name: getattr(self, name) for name in ADDONS}

    def resolved(self) -> dict:
        """Every setting but the preset, resolved: the shield the reward takes, no recurrence
        for the algorithms that take no chunk length."""
        data = self.to_dict()
        del data["preset"]
        data["shield"] = self.shield_on
        if self.algorithm != "recurrent-ppo":
            data["recurrence"] = None
        return data

    def overrides(self) -> dict:
        """The settings of this run that differ from its preset's (resolved)."""
        preset, data = type(self)(preset=self.preset).resolved(), self.resolved()
        if data["recurrence"] is None:  # an algorithm that takes none: not an override
            data["recurrence"] = preset["recurrence"]
        return {k: v for k, v in data.items() if preset[k] != v}

    def settings_identity(self) -> dict:
        """Every setting resolved and the scene file's sha256, the preset left out: what
        makes two runs the same variant in a report, whichever preset spells it."""
        from taskdecomp.scene.loader import scene_text

        data = self.resolved()
        data["scene_sha256"] = hashlib.sha256(scene_text(self.scene).encode()).hexdigest()
        return data

    def identity(self) -> dict:
        """The schema version, the preset, the overrides, and the sha256 of the scene file's
        text (two files of one stem, or one file edited, are different runs). Two configs
        are the same run exactly when their identities are equal; a setting added with a
        default is no override, so no published run's identity changes with it."""
        return {
            "schema": SCHEMA,
            "preset": self.preset,
            "overrides": self.overrides(),
            "scene_sha256": self.settings_identity()["scene_sha256"],
        }

    @property
    def run_id(self) -> str:
        """8 hex digits of the identity's hash."""
        text = json.dumps(self.identity(), sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:8]

    @property
    def label(self) -> str:
        """The preset and its overrides, short ('home-v1', 'paper-sparse-q-stop50'; scene,
        task and seed are the run name's own parts)."""
        return run_label(self.preset, self.overrides())

    @property
    def run_name(self) -> str:
        """scene[-task]__label__seedN__hash in MAX_RUN_NAME characters: the label's last
        parts left out where it is too long (the hash tells the runs apart)."""
        tail = f"__seed{self.seed}__{self.run_id}"
        head = f"{safe_slug(self.scene_label)}{self.task_label}__"
        room = MAX_RUN_NAME - len(tail) - len(head)
        parts = label_parts(self.preset, self.overrides())
        while len(parts) > 1 and len("-".join(parts)) > room:
            parts.pop()
        return (head + "-".join(parts))[: MAX_RUN_NAME - len(tail)].rstrip("-_") + tail

    def check(self) -> TrainConfig:
        """Raise ConfigError for a setting no run can use; return self."""
        from taskdecomp.train.checks import check_config

        check_config(self)
        return self

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, data: dict, where: str = "config") -> TrainConfig:
        """A config.json's settings; one written before presets (no ``preset``) is over the
        paper's, as every setting's default then was (the runs of a grid naming another
        preset are migrated to it: :mod:`taskdecomp.experiments.migrate`)."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise ConfigError(
                f"{where}: unknown setting(s) {', '.join(unknown)}; "
                f"known: {', '.join(sorted(names))}"
            )
        return cls(**{"preset": "paper", **data})


@functools.cache
def _base(cls: Any) -> dict[str, Any]:
    """Every setting's field default: the base the presets are written over."""
    return {f.name: f.default for f in dataclasses.fields(cls) if f.name != "preset"}
