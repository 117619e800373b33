"""Reward add-ons: wrappers over the core reward, registered by name with their parameter.

Holds:
    AddOn -- one add-on: its parameter (a keyword of ``make_reward_env`` and a TrainConfig
        field of the same name, hence a command-line flag), the value that means off, how
        a value is checked, how it names a run, and the wrapper it applies.
    ADDONS -- every add-on by parameter name, in the order run labels list them.
    register_addon -- add one (a new add-on is its wrapper module, this call, and a
        TrainConfig field; see the Extending page of the docs).
    apply_addons -- wrap a core reward env in the add-ons whose values are on.
    addon_label -- the run-label part of the add-ons that are on ('-nav-idle0.1').
    check_addons -- the add-on values checked, each and together (make_reward_env's).
    check_needs -- the add-ons on together with the ones they work on (TrainConfig's).

The add-ons change the reward by adding to it, so the order they are stacked in fixes the
order of a float sum: ``layer`` (lowest innermost) keeps that order the same in every run.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import gymnasium as gym

from taskdecomp.reward.identity import ObserveIdentity
from taskdecomp.reward.idle import IdlePenalty
from taskdecomp.reward.navigation import NavigationShaping
from taskdecomp.reward.observe import (
    ObserveKind,
    ObserveRoute,
    ObserveSubtask,
    ObserveTarget,
    RouteDrops,
)
from taskdecomp.reward.paths import KeepPaths
from taskdecomp.reward.starts import PlanStarts
from taskdecomp.reward.wrapper import RewardError

__all__ = [
    "ADDONS",
    "AddOn",
    "addon_label",
    "apply_addons",
    "check_addons",
    "check_needs",
    "register_addon",
    "split_addons",
]


def _flag(name: str, value: Any) -> bool:
    if not isinstance(value, bool):
        raise RewardError(f"{name} must be true or false, got {value!r}")
    return value


def _nonnegative(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not value >= 0:
        raise RewardError(f"{name} must be a number of 0 or more, got {value!r}")
    return float(value)


def _fraction(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not 0 <= value <= 1:
        raise RewardError(f"{name} must be a number from 0 to 1, got {value!r}")
    return float(value)


@dataclass(frozen=True)
class AddOn:
    """A reward add-on.

    Attributes:
        name: its parameter: the keyword of ``make_reward_env`` and the TrainConfig field.
        off: the parameter's value that leaves the add-on out (its default).
        check: ``check(name, value)`` -> the value, or RewardError naming what is allowed.
        label: ``label(value)`` -> the part of a run's readable label ('-nav').
        wrap: ``wrap(env, value)`` -> the wrapped env (env holds a SubTaskReward).
        layer: where it sits in the stack, lowest nearest the core reward.
        needs: the add-on it works on, which must be on with it (None: none).
    """

    name: str
    off: Any
    check: Callable[[str, Any], Any]
    label: Callable[[Any], str]
    wrap: Callable[[gym.Env, Any], gym.Env]
    layer: int
    needs: str | None = None


ADDONS: dict[str, AddOn] = {}


def register_addon(addon: AddOn) -> AddOn:
    if addon.name in ADDONS:
        raise RewardError(f"a reward add-on called '{addon.name}' is already registered")
    ADDONS[addon.name] = addon
    return addon


register_addon(
    AddOn(
        "navigation",
        off=False,
        check=_flag,
        label=lambda value: "-nav",
        wrap=lambda env, value: NavigationShaping(env),
        layer=20,
    )
)
register_addon(
    AddOn(
        "idle_penalty",
        off=0.0,
        check=_nonnegative,
        label=lambda value: f"-idle{value:g}",
        wrap=lambda env, value: IdlePenalty(env, value),
        layer=10,
    )
)
register_addon(
    AddOn(
        "observe_subtask",
        off=False,
        check=_flag,
        label=lambda value: "-subtask",
        wrap=lambda env, value: ObserveSubtask(env),
        layer=30,
    )
)
register_addon(
    AddOn(
        "observe_target",
        off=False,
        check=_flag,
        label=lambda value: "-target",
        wrap=lambda env, value: ObserveTarget(env),
        layer=31,
    )
)
register_addon(
    AddOn(
        "observe_kind",
        off=False,
        check=_flag,
        label=lambda value: "-kind",
        wrap=lambda env, value: ObserveKind(env),
        layer=32,
    )
)
register_addon(
    AddOn(
        "observe_route",
        off=False,
        check=_flag,
        label=lambda value: "-route",
        wrap=lambda env, value: ObserveRoute(env),
        layer=33,
    )
)
register_addon(
    AddOn(
        "route_drops",
        off=False,
        check=_flag,
        label=lambda value: "-drops",
        wrap=lambda env, value: RouteDrops(env),
        layer=34,
        needs="observe_route",
    )
)


register_addon(
    AddOn(
        "observe_identity",
        off=False,
        check=_flag,
        label=lambda value: "-ident",
        wrap=lambda env, value: ObserveIdentity(env),
        layer=35,
    )
)


register_addon(
    AddOn(
        "keep_paths",
        off=False,
        check=_flag,
        label=lambda value: "-paths",
        wrap=lambda env, value: KeepPaths(env),
        layer=5,  # a rule of the shield: the core's own step blocks the drop
    )
)
register_addon(
    AddOn(
        "plan_starts",
        off=0.0,
        check=_fraction,
        label=lambda value: f"-starts{value:g}",
        wrap=lambda env, value: PlanStarts(env, value),
        layer=40,  # outermost: its scripted steps pass through every other add-on
    )
)


def check_addons(values: Mapping[str, Any]) -> dict[str, Any]:
    """The add-on values checked, or RewardError for a bad one or one on without the add-on
    it works on."""
    checked = {name: ADDONS[name].check(name, value) for name, value in values.items()}
    check_needs(checked)
    return checked


def check_needs(values: Mapping[str, Any]) -> None:
    """RewardError for an add-on on without the add-on it works on (the values themselves
    checked already: a TrainConfig's by its fields' ranges)."""
    for name, value in values.items():
        needs, off = ADDONS[name].needs, ADDONS[name].off
        if needs and value != off and values.get(needs, ADDONS[needs].off) == ADDONS[needs].off:
            raise RewardError(f"{name} works on {needs}: turn {needs} on too, or {name} off")


def split_addons(kwargs: Mapping[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """(add-on values, the rest) of a keyword mapping, the add-on values checked."""
    values = check_addons({k: v for k, v in kwargs.items() if k in ADDONS})
    return values, {k: v for k, v in kwargs.items() if k not in ADDONS}


def apply_addons(env: gym.Env, values: Mapping[str, Any]) -> gym.Env:
    """``env`` wrapped in each add-on of ``values`` that is not off, by layer."""
    unknown = sorted(set(values) - set(ADDONS))
    if unknown:
        raise RewardError(
            f"unknown reward add-on(s) {', '.join(unknown)}; known: {', '.join(ADDONS)}"
        )
    checked = check_addons(values)
    for addon in sorted(ADDONS.values(), key=lambda a: a.layer):
        value = checked.get(addon.name, addon.off)
        if value != addon.off:
            env = addon.wrap(env, value)
    return env


def addon_label(values: Mapping[str, Any]) -> str:
    """The label parts of the add-ons that are on, in ADDONS order."""
    return "".join(
        addon.label(values[name])
        for name, addon in ADDONS.items()
        if values.get(name, addon.off) != addon.off
    )
