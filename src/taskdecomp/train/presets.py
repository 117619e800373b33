"""Named sets of training settings: what ``taskdecomp train`` does with no flags, and the
paper's exact settings one flag away.

Holds:
    PRESETS -- each preset's name -> (its settings over TrainConfig's defaults, one line).
    DEFAULT_PRESET -- the preset ``taskdecomp train`` takes when none is named.
    preset_config -- a preset with settings over it, as a checked TrainConfig.

TrainConfig's own defaults are the paper's (Algorithm 1's dense reward with the shield,
Table A2's PPO + LSTM), so that a grid file, a published run and ``reproduce`` mean the
same runs whatever the command line's default is; a preset fills only the settings a
command leaves unset.
"""

from __future__ import annotations

from typing import Any

from taskdecomp.train.config import ConfigError, TrainConfig

__all__ = ["DEFAULT_PRESET", "PRESETS", "preset_config"]

PRESETS: dict[str, tuple[dict[str, Any], str]] = {
    "home": (
        {"navigation": True, "keep_paths": True, "observe_kind": True, "observe_route": True},
        "the houses study's recommendation: the paper's dense reward with the navigation "
        "potential and the ways kept open; the policy told the sub-task's kind and the way "
        "to its target",
    ),
    "paper": ({}, "the paper's: Algorithm 1's dense reward with the shield, Table A2's PPO"),
}
DEFAULT_PRESET = "home"


def preset_config(name: str = DEFAULT_PRESET, **settings: Any) -> TrainConfig:
    """The preset ``name``'s settings, ``settings`` over them, the rest TrainConfig's
    defaults; checked."""
    if name not in PRESETS:
        raise ConfigError(f"no preset called {name!r}; the presets: {', '.join(PRESETS)}")
    return TrainConfig(**{**PRESETS[name][0], **settings}).check()
