"""Named, versioned sets of training settings: what every command runs with no flags, and the
paper's exact settings one flag away.

Holds:
    Preset -- a name, its settings over the base (TrainConfig's field defaults: the paper's
        Table A2 with rl-starter-files' defaults) and a line saying what it is.
    PRESETS -- every preset by name; ALIASES -- other names of a preset ('home',
        'any-command').
    DEFAULT_PRESET -- the recommendation: what ``TrainConfig()``, ``train``, a grid file,
        ``demo`` and ``reproduce`` take when no preset is named.
    ANY_COMMAND_PRESET -- what ``train --any-command`` takes when no preset is named.
    SCHEMA -- the version of a run's identity (``TrainConfig.identity``).
    preset_named -- a preset by name or alias, or ConfigError listing them.
    resolve_settings -- a preset with settings over it: every setting's value.
    preset_config -- the same as a checked TrainConfig.

A preset's settings never change once runs of it are published: a new recommendation is a
new version ('home-v2'), the alias moving to it. A run's identity is its preset and the
settings it gives over it (its overrides), so a setting added later with a default leaves
every published run's identity, and name, as it was.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from taskdecomp.train.settings import ConfigError

if TYPE_CHECKING:
    from taskdecomp.train.config import TrainConfig

__all__ = [
    "ALIASES",
    "ANY_COMMAND_PRESET",
    "DEFAULT_PRESET",
    "PRESETS",
    "SCHEMA",
    "Preset",
    "preset_config",
    "preset_named",
    "resolve_settings",
]

#: the version of a run's identity: {schema, preset, overrides, scene_sha256}
SCHEMA = 2


@dataclass(frozen=True)
class Preset:
    name: str
    settings: dict[str, Any] = field(default_factory=dict)
    text: str = ""


PRESETS: dict[str, Preset] = {
    preset.name: preset
    for preset in (
        Preset(
            "home-v1",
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
            "the houses study's recommendation (2026-12-15): the paper's dense reward with "
            "the navigation potential and the ways kept open; the policy told the sub-task's "
            "kind and the way to its target, a drop's way leading into the room where the plan "
            "goes on; once success has held 0.9 for 50 updates, an update after which the "
            "episodes take 1.5x the frames is undone and the memory it wrote cleared "
            "(recurrent-ppo); the run's policy is the best of its greedy checks, one every 10 "
            "updates",
        ),
        Preset(
            "paper",
            {},
            "the paper's: Algorithm 1's dense reward with the shield, Table A2's PPO + LSTM",
        ),
        Preset(
            "any-command-v1",
            {
                "navigation": True,
                "keep_paths": True,
                "observe_kind": True,
                "observe_identity": True,
                "observe_route": True,
                "route_drops": True,
                "solved_hold": 50,
                "solved_guard": 1.5,
                "guard_forget": True,
                "eval_episodes": 0,
            },
            "one policy for every command of a home (train --any-command): home-v1's reward, "
            "shield, solved guard and observation, the policy also told the kind and colour "
            "of the sub-task's thing and its target (the same in every task and home); no "
            "greedy checks or evaluation of one task (the run's measure is its held-out "
            "commands: bench/any_command.py)",
        ),
    )
}
ALIASES = {"home": "home-v1", "any-command": "any-command-v1"}
DEFAULT_PRESET = "home-v1"
#: what train --any-command takes when no preset is named
ANY_COMMAND_PRESET = "any-command-v1"


def preset_named(name: str) -> Preset:
    """The preset called ``name`` (or an alias of it), or ConfigError listing them."""
    preset = PRESETS.get(ALIASES.get(name, name))
    if preset is None:
        known = [*PRESETS, *(f"{a} (= {n})" for a, n in ALIASES.items())]
        raise ConfigError(f"no preset called {name!r}; the presets: {', '.join(known)}")
    return preset


def resolve_settings(
    base: dict[str, Any], name: str, settings: dict[str, Any]
) -> tuple[str, dict[str, Any]]:
    """(the preset's own name, every setting): ``base``, the preset's over it, ``settings``
    over those.

    The preset's solved guard acts in recurrent-ppo alone: another algorithm given leaves it
    out, and so does ``solved_guard=0``, with the hold and the memory clearing that serve it
    (unless given, or solved_learning_rate uses the hold); ``eval_interval=0`` leaves out
    keeping the best check (unless given). Each is a component turned off whole.
    """
    preset = preset_named(name)
    unknown = sorted(set(settings) - set(base))
    if unknown:
        raise ConfigError(
            f"unknown setting(s) {', '.join(unknown)}; known: {', '.join(sorted(base))}"
        )
    merged = {**preset.settings, **settings}
    if (
        merged.get("algorithm", base["algorithm"]) != "recurrent-ppo"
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
    return preset.name, {**base, **merged}


def preset_config(name: str = DEFAULT_PRESET, **settings: Any) -> TrainConfig:
    """The preset ``name`` with ``settings`` over it, checked."""
    from taskdecomp.train.config import TrainConfig

    return TrainConfig(preset=name, **settings).check()
