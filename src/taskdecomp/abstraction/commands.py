"""TextWorld commands read against a scene's names.

Holds:
    Command -- one TextWorld command: verb, object, target.
    parse_game_command -- 'take apple from fridge' -> Command (names may hold spaces); a
        person's command in words is :func:`taskdecomp.task.parse_command`'s.
    PlanError -- a plan, command or sub-task that does not fit the scene (the planner's
        error, :mod:`taskdecomp.planner`'s ``PlanError``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from taskdecomp.errors import TaskdecompError
from taskdecomp.scene.model import Scene

__all__ = ["Command", "PlanError", "parse_game_command"]


class PlanError(TaskdecompError):
    """A plan, command or sub-task that does not fit the scene."""


@dataclass(frozen=True)
class Command:
    """verb in go, open, close, unlock, lock, take, put, insert, drop; object is the thing
    acted on (or the direction for go); target is the holder (take from / put on / insert
    into) or the key (unlock with)."""

    verb: str
    object: str
    target: str | None = None


def _names_pattern(names) -> str:
    return "|".join(re.escape(n) for n in sorted(names, key=len, reverse=True))


def parse_game_command(scene: Scene, command: str) -> Command:
    """Parse a TextWorld command with the scene's names (names may hold spaces).

    Raises:
        PlanError: the command is none of TextWorld's with the scene's names.
    """
    names = _names_pattern([o.name for o in scene.objects])
    patterns = [
        (r"go (north|south|east|west)", "go"),
        (rf"unlock ({names}) with ({names})", "unlock"),
        (rf"lock ({names}) with ({names})", "lock"),
        (rf"take ({names}) from ({names})", "take"),
        (rf"put ({names}) on ({names})", "put"),
        (rf"insert ({names}) into ({names})", "insert"),
        (rf"(open|close|take|drop) ({names})", None),
    ]
    for pattern, verb in patterns:
        match = re.fullmatch(pattern, command)
        if match:
            groups = match.groups()
            if verb is None:
                return Command(groups[0], groups[1])
            return Command(verb, groups[0], groups[1] if len(groups) > 1 else None)
    raise PlanError(f"{scene.label}: cannot read the command '{command}'")
