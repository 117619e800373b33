"""Free-text commands -> tasks.

Holds:
    parse_text -- "place the red apple onto the table in the living room" -> [Task].

A command names a movable object, then a support (or container), then optionally a room;
"it" stands for the last object named. Several objectives follow one another ("put the apple
on the table and the key in the box"). The words a person uses for the verbs (grab, take, pick
up, put, place, set, ...) and prepositions (on, onto, in, into, ...) are understood; any other
word is refused with the list of what the scene holds.
"""

from __future__ import annotations

import re

from taskdecomp.scene.model import COLORS, Scene
from taskdecomp.task.model import Task, TaskError, make_task

__all__ = ["FILLER_WORDS", "parse_text"]

VERBS = {
    "put", "place", "set", "lay", "leave", "move", "bring", "carry", "take", "grab", "get",
    "fetch", "pick", "up", "insert", "store", "drop", "stick", "go", "and", "then",
}  # fmt: skip
FILLER_WORDS = VERBS | {
    "the", "a", "an", "it", "on", "onto", "upon", "in", "into", "inside", "to", "from", "of",
    "at", "top", "please", "robot", "can", "you", "out", "back", "over", "there", "room",
}  # fmt: skip


def _mentions(scene: Scene, text: str):
    """(position, kind, name) for every scene name in the text, longest names first; the
    object's colour may stand before it ("the red apple")."""
    names = [(o.name, "object" if o.is_movable else "holder") for o in scene.objects]
    names = [(n, k) for n, k in names if k == "object" or not scene.object(n).spec.door]
    names += [(r.name, "room") for r in scene.rooms]
    found, taken = [], [False] * len(text)
    for name, kind in sorted(names, key=lambda nk: len(nk[0]), reverse=True):
        colors = "|".join(COLORS)
        for match in re.finditer(rf"\b(?:(?:{colors})\s+)?{re.escape(name.lower())}\b", text):
            if any(taken[match.start() : match.end()]):
                continue
            taken[match.start() : match.end()] = [True] * (match.end() - match.start())
            found.append((match.start(), kind, name))
    leftover = "".join(" " if t else ch for ch, t in zip(text, taken, strict=True))
    return sorted(found), leftover


def _choices(scene: Scene) -> str:
    movables = ", ".join(o.name for o in scene.objects if o.is_movable)
    holders = ", ".join(o.name for o in scene.holders)
    rooms = ", ".join(r.name for r in scene.rooms)
    return f"objects: {movables}; supports and containers: {holders}; rooms: {rooms}"


def parse_text(scene: Scene, command: str) -> list[Task]:
    """The objectives of a free-text command, each checked against the scene.

    Raises:
        TaskError: an unknown word, an object without a support, or a choice the scene lacks.
    """
    text = command.lower().strip().rstrip(".!")
    found, leftover = _mentions(scene, text)
    unknown = [w for w in re.findall(r"[a-z0-9']+", leftover) if w not in FILLER_WORDS]
    if unknown:
        raise TaskError(
            f"{scene.label}: unknown word{'s' if len(unknown) > 1 else ''} "
            f"{', '.join(repr(w) for w in unknown)} in {command!r}; the scene has {_choices(scene)}"
        )
    objectives: list[dict[str, str]] = []
    for _, kind, name in found:
        if kind == "object":
            objectives.append({"object": name})
        elif not objectives:
            raise TaskError(
                f"{scene.label}: {command!r} names the {name} before any object to move; "
                f"say what goes there ({_choices(scene)})"
            )
        elif kind == "holder" and "support" not in objectives[-1]:
            objectives[-1]["support"] = name
        elif kind == "holder":
            # "put it on the table and the key in the box": a new holder with no new object
            objectives.append({"object": objectives[-1]["object"], "support": name})
        else:
            objectives[-1]["room"] = name
    if not objectives:
        raise TaskError(
            f"{scene.label}: {command!r} names no object; the scene has {_choices(scene)}"
        )
    tasks = []
    for objective in objectives:
        if "support" not in objective:
            raise TaskError(
                f"{scene.label}: {command!r} does not say where the {objective['object']} goes; "
                f"name a support or container ({_choices(scene)})"
            )
        room = objective.get("room") or scene.room_of(scene.object(objective["support"]).cell) or ""
        tasks.append(make_task(scene, objective["object"], objective["support"], room))
    return tasks
