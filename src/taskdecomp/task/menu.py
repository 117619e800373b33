"""The multiple-choice menu of Section 2.5, in the terminal.

Holds:
    ask_tasks -- numbered choices of object, support and room built from the scene (the
        scene's ``task:`` as the default), looping on "another objective?". An answer may
        also be a name or alias ("refrigerator"); a near miss gets a suggestion.

Input and output are functions, so tests drive the menu with scripted answers.
"""

from __future__ import annotations

from collections.abc import Callable

from taskdecomp.scene.model import Scene
from taskdecomp.task.model import Task, TaskError, make_task
from taskdecomp.task.words import Vocabulary

__all__ = ["ask_tasks"]


def _choose(
    title: str,
    options: list[tuple[str, str]],
    default: str | None,
    ask: Callable[[str], str],
    say: Callable[[str], None],
    names: Callable[[str, list[str]], tuple[str | None, str | None]],
) -> str:
    """Show numbered options (value, label); Enter takes the default; a name or alias of
    an option (``names``: the scene's vocabulary) takes that option."""
    say(title)
    for number, (value, label) in enumerate(options, start=1):
        say(f"  {number}) {label}{'  [default]' if value == default else ''}")
    values = [value for value, _ in options]
    default_number = values.index(default) + 1 if default in values else None
    while True:
        try:
            answer = ask(f"choice [{default_number or ''}]: ").strip()
        except EOFError as error:
            raise TaskError(f"no answer to '{title}'") from error
        if not answer and default_number is not None:
            return values[default_number - 1]
        if answer.isdigit() and 1 <= int(answer) <= len(values):
            return values[int(answer) - 1]
        named, near = names(answer, values)
        if named is not None:
            return named
        hint = f" (did you mean '{near}'?)" if near else ""
        say(f"  please answer a number from 1 to {len(values)} or a name{hint}")


def ask_tasks(
    scene: Scene,
    ask: Callable[[str], str] = input,
    say: Callable[[str], None] = print,
) -> list[Task]:
    """Ask for one objective after another until the user says no more."""
    default = scene.task or {}
    movables = [(o.name, o.name) for o in scene.objects if o.is_movable]
    holders = [(o.name, f"{o.name} ({o.kind}, {scene.room_of(o.cell)})") for o in scene.holders]
    rooms = [(r.name, r.name) for r in scene.rooms]
    names = Vocabulary(scene).name_of
    if not movables or not holders:
        raise TaskError(f"{scene.label}: the scene has no movable object or no support to choose")
    tasks: list[Task] = []
    while True:
        say(f"Objective {len(tasks) + 1} in {scene.name}")
        first = not tasks
        obj = _choose("What should be moved?", movables,
                      default.get("object") if first else None, ask, say, names)  # fmt: skip
        support = _choose("Where should it go?", holders,
                          default.get("support") if first else None, ask, say, names)  # fmt: skip
        while True:
            room_default = scene.room_of(scene.object(support).cell)
            room = _choose("In which room?", rooms, room_default, ask, say, names)
            try:
                tasks.append(make_task(scene, obj, support, room))
                break
            except TaskError as error:
                say(f"  {error}")
                support = _choose("Where should it go?", holders, None, ask, say, names)
        try:
            again = ask("another objective? [y/N]: ").strip().lower()
        except EOFError:
            again = ""
        if again not in ("y", "yes"):
            return tasks
