"""What a training setting may be: its range, its one-line help, its check.

Holds:
    Range -- the values a number may take.
    ConfigError -- a training setting out of range or unknown.
    check_value -- a value against a field's type and range; the message names the flag.
    SEEDS, POSITIVE, NONNEGATIVE -- common ranges.
    read_run_config -- a run folder's config.json as a TrainConfig.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from taskdecomp.errors import TaskdecompError

if TYPE_CHECKING:
    from taskdecomp.train.config import TrainConfig

__all__ = [
    "NONNEGATIVE",
    "POSITIVE",
    "SEEDS",
    "ConfigError",
    "Range",
    "check_value",
    "read_run_config",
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


def check_value(name: str, kind: str, value, rule: Range | None, where: str = "") -> None:
    """Raise ConfigError unless ``value`` is of ``kind`` (a field's type: 'int', 'float |
    None', ...) and within ``rule``; the message names the field and its flag."""
    flag = "--" + name.replace("_", "-")
    label = f"{where}{name} ({flag})"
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
