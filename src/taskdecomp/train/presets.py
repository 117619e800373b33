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
        {
            "navigation": True,
            "keep_paths": True,
            "observe_kind": True,
            "observe_route": True,
            "route_drops": True,
            "solved_hold": 50,
            "solved_guard": 1.5,
            "guard_forget": True,
            "eval_interval": 10,
            "keep_best": True,
        },
        "the houses study's recommendation: the paper's dense reward with the navigation "
        "potential and the ways kept open; the policy told the sub-task's kind and the way "
        "to its target, a drop's way leading into the room where the plan goes on; once "
        "success has held 0.9 for 50 updates, an update after which the episodes take 1.5x "
        "the frames is undone and the memory it wrote cleared (recurrent-ppo); the run's "
        "policy is the best of its greedy checks, one every 10 updates",
    ),
    "paper": ({}, "the paper's: Algorithm 1's dense reward with the shield, Table A2's PPO"),
}
DEFAULT_PRESET = "home"


def preset_config(name: str = DEFAULT_PRESET, **settings: Any) -> TrainConfig:
    """The preset ``name``'s settings, ``settings`` over them, the rest TrainConfig's
    defaults; checked.

    The preset's solved guard is recurrent-ppo's: another algorithm leaves it out, and
    so does ``solved_guard=0``, the preset's hold and memory clearing with it (unless
    given, or solved_learning_rate uses the hold). ``eval_interval=0`` leaves out keeping
    the best check (unless given).
    """
    if name not in PRESETS:
        raise ConfigError(f"no preset called {name!r}; the presets: {', '.join(PRESETS)}")
    merged = {**PRESETS[name][0], **settings}
    if (
        merged.get("algorithm", "recurrent-ppo") != "recurrent-ppo"
        and "solved_guard" not in settings
    ):
        merged.pop("solved_guard", None)
    if (
        not merged.get("solved_guard")
        and merged.get("solved_learning_rate") is None
        and "solved_hold" not in settings
    ):
        merged.pop("solved_hold", None)
    if not merged.get("solved_guard") and "guard_forget" not in settings:
        merged.pop("guard_forget", None)
    if not merged.get("eval_interval") and "keep_best" not in settings:
        merged.pop("keep_best", None)
    return TrainConfig(**merged).check()
