"""A training run's settings: a preset (:mod:`taskdecomp.train.presets`) and settings over it.

Holds:
    TrainConfig -- every setting of one run: its core (the problem and PPO, a field each in
        Stable-Baselines3's words, described in a line: the --help), and the settings its
        components register (the reward's add-ons, :mod:`taskdecomp.reward.addons`; what acts
        once solved and how a run is carried out, :mod:`taskdecomp.train.components`; the
        research variants, :mod:`taskdecomp.train.research`), each a flag, a grid key and a
        config.json key like a field. The defaults are the base (the paper's Table A2 with
        rl-starter-files' defaults, every component off) that presets are written over.
        ``TrainConfig(**settings)`` is the recommended preset with ``settings`` over it,
        ``TrainConfig(preset="paper", ...)`` the paper's. A run is identified by
        ``identity()``: its preset, the settings it gives over it (resolved: the shield the
        reward takes) and a digest of the scene file; ``run_name`` is
        ``scene__label__seedN__<hash of the identity>``, at most 48 characters.
    SB3_ARGUMENTS -- the core settings handed to SB3's PPO under their own names.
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
from typing import TYPE_CHECKING, Any

from taskdecomp.files import safe_slug
from taskdecomp.reward.addons import ADDONS, KINDS, AddOn
from taskdecomp.reward_names import REWARDS
from taskdecomp.train import components, research  # noqa: F401  (they register settings)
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
    RENAMED,
    SEEDS,
    SETTINGS,
    ConfigError,
    Range,
    Setting,
    _doc,
    check_value,
    current_names,
    read_run_config,
)

__all__ = [
    "ALGORITHMS",
    "OPTIMAL_MEASURES",
    "SB3_ARGUMENTS",
    "ConfigError",
    "Range",
    "Setting",
    "TrainConfig",
    "check_value",
    "read_run_config",
]

#: the core settings SB3's PPO takes under the same names
SB3_ARGUMENTS = ("learning_rate", "n_steps", "batch_size", "n_epochs", "gamma", "gae_lambda",
                 "clip_range", "ent_coef", "vf_coef", "max_grad_norm")  # fmt: skip
#: a setting's name now -> the name a run's identity spells it by (its first)
_FIRST_NAME = {now: first for first, now in RENAMED.items()}


@dataclass(frozen=True, init=False, eq=False)
class TrainConfig:
    """One training run: a preset and settings over it. The fields are the core (the
    problem and PPO; Table A2, the rest rl-starter-files' defaults); the components' settings
    (:meth:`settings`) are attributes alike."""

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
    frames: int = _doc(
        "frames to train: SB3's total_timesteps (Table A2: 614,400)", Range(1, 10**10),
        default=614_400,
    )  # fmt: skip
    algorithm: str = _doc(
        "recurrent-ppo (PPO + LSTM, truncated BPTT over recurrence steps, as torch-ac), "
        "recurrent-ppo-segment (sb3-contrib's RecurrentPPO: whole rollout segments; the "
        "published studies') or ppo (no memory)",
        default="recurrent-ppo",
    )
    recurrence: int = _doc(
        "steps of backpropagation through time of recurrent-ppo (torch-ac's, the paper's: 8); "
        "divides n_steps and batch_size",
        Range(1, 10**6),
        default=8,
    )
    n_envs: int = _doc("parallel environments (Table A2: 16)", Range(1, 1024), default=16)
    n_steps: int = _doc(
        "frames per environment per update (Table A2: 128)", Range(1, 2**16), default=128
    )
    learning_rate: float = _doc("Adam's learning rate", Range(0, 1, low_open=True), default=0.001)
    gamma: float = _doc("the discount", Range(0, 1, low_open=True), default=0.99)
    gae_lambda: float = _doc("GAE's lambda", Range(0, 1), default=0.95)
    ent_coef: float = _doc("the entropy bonus", Range(0, 10), default=0.01)
    vf_coef: float = _doc("the value loss's weight", Range(0, 100), default=0.5)
    max_grad_norm: float = _doc("gradient clipping", Range(0, None, low_open=True), default=0.5)
    clip_range: float = _doc("PPO's clip range", Range(0, 1, True, True), default=0.2)
    n_epochs: int = _doc("PPO epochs per update", Range(1, 1000), default=4)
    batch_size: int = _doc("minibatch size in frames (2 or more)", Range(2, None), default=256)
    adam_eps: float = _doc("Adam's epsilon", Range(0, 1, True), default=1e-8)
    lstm_hidden_size: int = _doc(
        "LSTM hidden units (rl-starter-files: 64)", Range(1, 4096), default=64
    )
    max_steps: int = _doc(
        "episode limit in steps (the seed code's 1000)", Range(1, 10**7), default=1000
    )

    if TYPE_CHECKING:  # the components' settings (settings()), set by __init__

        def __getattr__(self, name: str) -> Any: ...

    @classmethod
    def settings(cls) -> tuple[Setting, ...]:
        """Every setting in order: the core's fields, the reward's add-ons by kind, the
        trainer's components', then the research variants."""
        return _settings(cls, tuple(ADDONS.values()), tuple(SETTINGS.values()))  # type: ignore[arg-type]

    def __init__(self, preset: str = DEFAULT_PRESET, **settings: Any) -> None:
        name, values = resolve_settings(_base(type(self)), preset, settings)
        object.__setattr__(self, "preset", name)
        for key, value in values.items():
            object.__setattr__(self, key, value)

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, TrainConfig)
            and type(other) is type(self)
            and (self.to_dict() == other.to_dict())
        )

    def __hash__(self) -> int:
        return hash(json.dumps(self.to_dict(), sort_keys=True))

    def __repr__(self) -> str:
        overrides = ", ".join(f"{k}={v!r}" for k, v in self.overrides().items())
        return f"TrainConfig(preset={self.preset!r}{', ' if overrides else ''}{overrides})"

    def replace(self, **changes: Any) -> TrainConfig:
        """This config with ``changes`` over it (the preset's rules for what it leaves out
        do not apply again: every other setting is given)."""
        return type(self)(**{**self.to_dict(), **changes})

    @property
    def frames_per_update(self) -> int:
        return self.n_envs * self.n_steps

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
        overrides = {_FIRST_NAME.get(k, k): v for k, v in self.overrides().items()}
        return {
            "schema": SCHEMA,
            "preset": self.preset,
            "overrides": overrides,  # a renamed setting by its first name: the hash stays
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
        """Every setting by name, in :meth:`settings` order (config.json's)."""
        return {setting.name: getattr(self, setting.name) for setting in self.settings()}

    @classmethod
    def from_dict(cls, data: dict, where: str = "config") -> TrainConfig:
        """A config.json's settings; one written before presets (no ``preset``) is over the
        paper's, as every setting's default then was (the runs of a grid naming another
        preset are migrated to it: :mod:`taskdecomp.experiments.migrate`). A setting under
        an earlier name (RENAMED: ``procs``, ``discount``, ...) is read as its name now."""
        data = current_names(data, where)
        names = {setting.name for setting in cls.settings()}
        unknown = sorted(set(data) - names)
        if unknown:
            raise ConfigError(
                f"{where}: unknown setting(s) {', '.join(unknown)}; "
                f"known: {', '.join(sorted(names))}"
            )
        return cls(**{"preset": "paper", **data})


@functools.cache
def _settings(cls: Any, addons: tuple[AddOn, ...], others: tuple[Setting, ...]) -> tuple:
    """TrainConfig.settings() of the registries as they are (kept: they are read at every
    config's making)."""
    core = [
        Setting(f.name, str(f.type), f.default, f.metadata["help"], f.metadata["range"], "core")
        for f in dataclasses.fields(cls)
    ]
    ordered = sorted(addons, key=lambda a: KINDS.index(a.kind))
    added = [
        Setting(
            a.name,
            "bool" if isinstance(a.off, bool) else "float",
            a.off,
            a.help,
            group="research variant" if a.research else a.kind,
            check=a.check,
        )  # fmt: skip
        for a in ordered
    ]
    parts = [*added, *others]
    apart = [s for s in parts if s.group == "research variant"]
    return (*core, *(s for s in parts if s not in apart), *apart)


def _base(cls: Any) -> dict[str, Any]:
    """Every setting's default: the base the presets are written over."""
    return {s.name: s.default for s in cls.settings() if s.name != "preset"}
