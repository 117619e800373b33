"""What a training setting may be: its range, its one-line help, its check.

Holds:
    Range -- the values a number may take.
    Setting -- one setting outside TrainConfig's core: its name (flag, grid key, config.json
        key), type, default (the component off), help line, range and group.
    register_setting, SETTINGS -- the components' settings by name (their own modules
        register them: :mod:`taskdecomp.train.components`, :mod:`taskdecomp.train.research`).
    RENAMED -- a setting's earlier name -> its name now: config.json and grid files written
        with the earlier one still load, and a run's identity spells it the earlier way.
    ConfigError -- a training setting out of range or unknown.
    check_value -- a value against a field's type and range; the message names the flag.
    SEEDS, POSITIVE, NONNEGATIVE -- common ranges.
    read_run_config -- a run folder's config.json as a TrainConfig.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from taskdecomp.errors import TaskdecompError

if TYPE_CHECKING:
    from taskdecomp.train.config import TrainConfig

__all__ = [
    "NONNEGATIVE",
    "POSITIVE",
    "RENAMED",
    "SEEDS",
    "SETTINGS",
    "ConfigError",
    "Range",
    "Setting",
    "check_value",
    "current_names",
    "flag_of",
    "read_run_config",
    "register_setting",
]


class ConfigError(TaskdecompError):
    """A training setting out of range or unknown."""


@dataclass(frozen=True)
class Range:
    """The values a number may take: from ``low`` to ``high`` (None: no bound), each end
    closed unless said open."""

    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False

    def admits(self, value: float) -> bool:
        if self.low is not None and (value <= self.low if self.low_open else value < self.low):
            return False
        return self.high is None or (value < self.high if self.high_open else value <= self.high)

    def __str__(self) -> str:
        def number(value) -> str:
            return str(int(value)) if float(value).is_integer() else f"{value:g}"

        if self.high is None:
            return f"{'more than' if self.low_open else 'at least'} {number(self.low)}"
        left, right = "(" if self.low_open else "[", ")" if self.high_open else "]"
        return f"in {left}{number(self.low)}, {number(self.high)}{right}"


#: the seeds NumPy's and SB3's generators take: 0 to 2**32 - 1 (each env adds its index)
SEEDS = Range(0, 2**32 - 1)
POSITIVE = Range(1, None)
NONNEGATIVE = Range(0, None)


def _doc(text: str, rule: Range | None = None, **kwargs):
    return field(metadata={"help": text, "range": rule}, **kwargs)


@dataclass(frozen=True)
class Setting:
    """A setting of a component: a key of TrainConfig beside the core's fields.

    Attributes:
        name: the flag (``--name-with-dashes``), the grid files' and config.json's key.
        kind: its type as a field's is written: 'bool', 'int', 'float', 'float | None', 'str'.
        default: the value that leaves the component out (every preset over it says its own).
        help: its line of ``train --help``.
        rule: the range of a number (None: any of its type).
        group: the heading it is listed under ('after solve', 'run', 'research variant', ...).
        check: ``check(name, value)`` -> the value or an error naming what is allowed, in
            place of kind and rule (a reward add-on's own check; None: by kind and rule).
    """

    name: str
    kind: str
    default: Any
    help: str
    rule: Range | None = None
    group: str = "run"
    check: Callable[[str, Any], Any] | None = None


#: the components' settings by name, in the order they were registered
SETTINGS: dict[str, Setting] = {}


def register_setting(*settings: Setting) -> None:
    """Add settings to TrainConfig (a flag, a grid key, a config.json key each)."""
    for setting in settings:
        known = SETTINGS.get(setting.name)
        if known is not None and _origin(known) != _origin(setting):
            raise ConfigError(f"a setting called '{setting.name}' is already registered")
        SETTINGS.setdefault(setting.name, setting)


def _origin(setting: Setting) -> tuple:
    """A setting as written: the same one registered again by a second import of its module
    (pytest's doctests import a module afresh) is no clash."""
    check = setting.check
    where = None if check is None else (check.__module__, check.__qualname__)
    return (setting.name, setting.kind, repr(setting.default), setting.help, setting.rule,
            setting.group, where)  # fmt: skip


#: a setting's earlier name -> its name now (torch-ac's, the paper's, -> Stable-Baselines3's)
RENAMED = {
    "procs": "n_envs",
    "frames_per_proc": "n_steps",
    "discount": "gamma",
    "entropy_coef": "ent_coef",
    "value_loss_coef": "vf_coef",
    "clip_eps": "clip_range",
    "epochs": "n_epochs",
    "memory_size": "lstm_hidden_size",
}


def current_names(data: Mapping[str, Any], where: str) -> dict[str, Any]:
    """``data`` with each setting of an earlier name under its name now, or ConfigError
    for a setting given under both."""
    renamed = {}
    for key, value in data.items():
        name = RENAMED.get(key, key)
        if name in renamed:
            earlier = next(k for k in data if k != name and RENAMED.get(k) == name)
            raise ConfigError(f"{where}: {earlier} is the earlier name of {name}; give one of them")
        renamed[name] = value
    return renamed


def check_value(name: str, kind: str, value, rule: Range | None, where: str = "") -> None:
    """Raise ConfigError unless ``value`` is of ``kind`` (a field's type: 'int', 'float |
    None', ...) and within ``rule``; the message names the field and its flag."""
    label = f"{where}{name} ({flag_of(name)})"
    base, optional = kind.split(" | ")[0], kind.endswith("| None")
    if value is None:
        if optional:
            return
        raise ConfigError(f"{label} must be given")
    if base == "bool" and not isinstance(value, bool):
        raise ConfigError(f"{label} must be true or false, got {value!r}")
    if base == "str" and (not isinstance(value, str) or not value.strip()):
        raise ConfigError(f"{label} must be a non-empty text, got {value!r}")
    if base == "int" and (isinstance(value, bool) or not isinstance(value, int)):
        raise ConfigError(f"{label} must be a whole number, got {value!r}")
    if base == "float" and (
        isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value)
    ):
        raise ConfigError(f"{label} must be a finite number, got {value!r}")
    if rule is not None and base in ("int", "float") and not rule.admits(value):
        raise ConfigError(f"{label} must be {rule}, got {value!r}")


def flag_of(name: str) -> str:
    """A setting's command-line flag ('--n-envs')."""
    return "--" + name.replace("_", "-")


def read_run_config(run_dir: str | Path) -> TrainConfig:
    """A run folder's config.json, or a ConfigError naming it."""
    path = Path(run_dir) / "config.json"
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ConfigError(f"{path}: not a readable run config ({error})") from error
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: a run config is a mapping of settings")
    from taskdecomp.train.config import TrainConfig  # noqa: F811  (settings come first)

    try:
        return TrainConfig.from_dict(data, str(path))
    except TypeError as error:
        raise ConfigError(f"{path}: {error}") from error
