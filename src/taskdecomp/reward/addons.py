"""Reward add-ons: wrappers over the core reward, registered by name with their parameter.

Holds:
    AddOn -- one add-on: its parameter (a keyword of ``make_reward_env`` and a TrainConfig
        setting of the same name, hence a command-line flag and a grid key), the value that
        means off, its help line, how a value is checked, how it names a run, the wrapper it
        applies and its kind (a shield rule, a shaping term, an observation, start states).
    ADDONS -- every add-on by parameter name, in the order they were registered.
    KINDS -- the add-ons' kinds, innermost first: the order of the stack.
    register_addon -- add one (a new add-on is its wrapper module and this call; see the
        Extending page of the docs).
    apply_addons -- wrap a core reward env in the add-ons whose values are on.
    addon_label -- the run-label part of the add-ons that are on ('-nav-idle0.1').
    check_addons -- the add-on values checked, each and together (make_reward_env's).
    check_needs -- the add-ons on together with the ones they work on (TrainConfig's).

The stack goes by kind: the shield's rules innermost (the core's own step blocks what they
block), then the shaping terms (each adds to the reward: their order fixes the order of a
float sum, the same in every run), the observations, and the start states outermost (their
scripted steps pass through every other add-on); add-ons of one kind in the order they were
registered. An add-on reads the core through ``core_of(env)`` and its own state, never
another add-on's.

The research variants no preset uses register in :mod:`taskdecomp.reward.research`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from taskdecomp.reward.errors import RewardError

if TYPE_CHECKING:  # the wrappers are imported when they wrap: every command reads this table
    import gymnasium as gym

__all__ = [
    "ADDONS",
    "KINDS",
    "AddOn",
    "addon_label",
    "apply_addons",
    "check_addons",
    "check_flag",
    "check_needs",
    "register_addon",
    "split_addons",
]


def _observation(name: str):
    """A wrapper of :mod:`taskdecomp.observations.plan` (imported when it wraps)."""
    from taskdecomp.observations import plan

    return getattr(plan, name)


def _keep_paths(env):
    from taskdecomp.reward.paths import KeepPaths

    return KeepPaths(env)


def _navigation(env):
    from taskdecomp.reward.navigation import NavigationShaping

    return NavigationShaping(env)


def _identity(env):
    from taskdecomp.observations.identity import ObserveIdentity

    return ObserveIdentity(env)


def check_flag(name: str, value: Any) -> bool:
    """An on/off add-on's check."""
    if not isinstance(value, bool):
        raise RewardError(f"{name} must be true or false, got {value!r}")
    return value


@dataclass(frozen=True)
class AddOn:
    """A reward add-on.

    Attributes:
        name: its parameter: the keyword of ``make_reward_env`` and the TrainConfig setting.
        off: the parameter's value that leaves the add-on out (its default).
        check: ``check(name, value)`` -> the value, or RewardError naming what is allowed.
        label: ``label(value)`` -> the part of a run's readable label ('-nav').
        wrap: ``wrap(env, value)`` -> the wrapped env (env holds a SubTaskReward).
        kind: one of KINDS: where it sits in the stack.
        help: its line of ``train --help``.
        needs: the add-on it works on, which must be on with it (None: none).
        research: a research variant no preset uses (listed apart in ``train --help``).
    """

    name: str
    off: Any
    check: Callable[[str, Any], Any]
    label: Callable[[Any], str]
    wrap: Callable[[gym.Env, Any], gym.Env]
    kind: str
    help: str = ""
    needs: str | None = None
    research: bool = False


#: the add-ons' kinds, innermost first
KINDS = ("shield rule", "shaping", "observation", "start states")


ADDONS: dict[str, AddOn] = {}


def register_addon(addon: AddOn) -> AddOn:
    if addon.kind not in KINDS:
        raise RewardError(
            f"a reward add-on's kind is one of {', '.join(KINDS)}, not {addon.kind!r}"
        )
    if addon.name in ADDONS:
        raise RewardError(f"a reward add-on called '{addon.name}' is already registered")
    ADDONS[addon.name] = addon
    return addon


def flag_addon(name: str, suffix: str, wrap: Callable[[gym.Env], gym.Env], kind: str, help: str,
               needs: str | None = None, research: bool = False) -> AddOn:  # fmt: skip
    """An add-on that is on or off: ``False`` leaves it out, its label is ``suffix`` when on,
    and ``wrap(env)`` wraps the env."""
    return AddOn(name, off=False, check=check_flag, label=lambda value: suffix,
                 wrap=lambda env, value: wrap(env), kind=kind, help=help, needs=needs,
                 research=research)  # fmt: skip


register_addon(
    flag_addon(
        "keep_paths",
        "-paths",
        _keep_paths,
        "shield rule",
        "the shield also blocks a drop that cuts the agent off from a cell (ours)",
    )
)
register_addon(
    flag_addon(
        "navigation",
        "-nav",
        _navigation,
        "shaping",
        "add the navigation potential (distance to the sub-task's target; ours)",
    )
)
register_addon(
    flag_addon(
        "observe_subtask",
        "-subtask",
        lambda env: _observation("ObserveSubtask")(env),  # imported when it wraps
        "observation",
        "add the sub-task index to the observation",
    )
)
register_addon(
    flag_addon(
        "observe_kind",
        "-kind",
        lambda env: _observation("ObserveKind")(env),  # imported when it wraps
        "observation",
        "add the sub-task's verb and whether its target is ahead (ours)",
    )
)
register_addon(
    flag_addon(
        "observe_route",
        "-route",
        lambda env: _observation("ObserveRoute")(env),  # imported when it wraps
        "observation",
        "add the moves toward the sub-task's target (ours)",
    )
)
register_addon(
    flag_addon(
        "route_drops",
        "-drops",
        lambda env: _observation("RouteDrops")(env),  # imported when it wraps
        "observation",
        "observe_route also routes a drop, into the next sub-task's target's room (ours)",
        needs="observe_route",
    )
)
register_addon(
    flag_addon(
        "observe_identity",
        "-ident",
        _identity,
        "observation",
        "add the kind and colour of the sub-task's thing and its target (ours; --any-command's)",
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
    """``env`` wrapped in each add-on of ``values`` that is not off, by kind (KINDS)."""
    unknown = sorted(set(values) - set(ADDONS))
    if unknown:
        raise RewardError(
            f"unknown reward add-on(s) {', '.join(unknown)}; known: {', '.join(ADDONS)}"
        )
    checked = check_addons(values)
    for addon in sorted(ADDONS.values(), key=lambda a: KINDS.index(a.kind)):
        value = checked.get(addon.name, addon.off)
        if value != addon.off:
            env = addon.wrap(env, value)
    return env


#: the order run labels list the add-ons of the runs published before the add-ons had kinds
#: (a label is a run's name: it stays); an add-on registered later follows, as registered
LABEL_ORDER = (
    "navigation", "idle_penalty", "observe_subtask", "observe_target", "observe_kind",
    "observe_route", "route_drops", "keep_paths", "plan_starts",
)  # fmt: skip


def addon_label(values: Mapping[str, Any]) -> str:
    """The label parts of the add-ons that are on, in LABEL_ORDER, then as registered."""
    order = [*LABEL_ORDER, *(name for name in ADDONS if name not in LABEL_ORDER)]
    return "".join(
        ADDONS[name].label(values[name])
        for name in order
        if name in ADDONS and values.get(name, ADDONS[name].off) != ADDONS[name].off
    )
