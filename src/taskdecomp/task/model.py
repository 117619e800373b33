"""The task of Definition 8: put a movable object on (or in) a support in a room.

Holds:
    Task -- (object, support, room) checked against a scene, with its goal test.
    TaskError -- a task the scene cannot hold, listing the valid choices.
    make_task, default_task -- build a checked Task.
"""

from __future__ import annotations

from dataclasses import dataclass

from taskdecomp.errors import TaskdecompError
from taskdecomp.scene.model import Scene

__all__ = ["Task", "TaskError", "default_task", "default_tasks", "make_task"]


class TaskError(TaskdecompError):
    """A task that does not fit the scene; the message lists what the scene has."""


@dataclass(frozen=True)
class Task:
    """task = (object, support, room); goal: at(P, room) and on(object, support).

    ``relation`` is "on" for a support and "in" for a container ('put X in Y' tasks).
    """

    object: str
    support: str
    room: str
    relation: str = "on"

    @property
    def mission(self) -> str:
        """The task as MiniGrid's mission string."""
        return f"put the {self.object} {self.relation} the {self.support} in the {self.room}"


def make_task(scene: Scene, object: str, support: str, room: str, *, back: bool = False) -> Task:
    """Check (object, support, room) against the scene and return the Task.

    Args:
        back: the object is put back where it starts, after being put elsewhere on the way
            ("..., then put the key back in the drawer"): starting there is no fault.

    Raises:
        TaskError: the object is not movable, the support is not a support or container, the
            room does not exist or does not hold the support, or the object starts there
            (unless ``back``). The message lists valid choices.
    """
    movables = [o.name for o in scene.objects if o.is_movable]
    holders = list(scene.holders)
    rooms = [r.name for r in scene.rooms]
    if object not in movables:
        raise TaskError(
            f"{scene.label}: task object '{object}' is not a movable object of the scene; "
            f"choose one of: {', '.join(movables) or '(none)'}"
        )
    by_name = {o.name: o for o in holders}
    if support not in by_name:
        raise TaskError(
            f"{scene.label}: task support '{support}' is not a support or container of the "
            f"scene; choose one of: {', '.join(by_name) or '(none)'}"
        )
    if room not in rooms:
        raise TaskError(
            f"{scene.label}: task room '{room}' is not a room of the scene; "
            f"choose one of: {', '.join(rooms)}"
        )
    support_room = scene.room_of(by_name[support].cell)
    if support_room != room:
        here = [n for n, o in by_name.items() if scene.room_of(o.cell) == room]
        other = (
            f"a support in the {room}: {', '.join(here)}"
            if here
            else f"another room (the {room} has no support or container)"
        )
        raise TaskError(
            f"{scene.label}: the {support} is in the {support_room}, not in the {room}; "
            f"choose room '{support_room}' or {other}"
        )
    relation = by_name[support].spec.holds or "on"
    if scene.object(object).holder == support and not back:
        raise TaskError(
            f"{scene.label}: the {object} is already {relation} the {support} at the start: "
            "nothing to do; choose another support or container"
        )
    return Task(object, support, room, relation)


def default_task(scene: Scene) -> Task:
    """The scene's own ``task:`` entry, checked.

    Raises:
        TaskError: the scene has no ``task:`` entry or it does not fit the scene.
    """
    if scene.task is None:
        raise TaskError(
            f"{scene.label}: the scene has no default 'task:'; give one "
            "(object, support, room) or add 'task: {object: ..., support: ..., room: ...}'"
        )
    if len(scene.objectives) > 1:
        listed = "; ".join(f"{o['object']} -> {o['support']}" for o in scene.objectives)
        raise TaskError(
            f"{scene.label}: the scene's task has {len(scene.objectives)} objectives ({listed}); "
            "one Task holds one: give it in words or with --object/--support, or let "
            "plan, verify and train take them all together (taskdecomp.problem.resolve)"
        )
    return _task_of(scene, scene.task)


def default_tasks(scene: Scene) -> list[Task]:
    """Every objective of the scene's ``task:``, checked (the plan's default)."""
    if len(scene.objectives) <= 1:
        return [default_task(scene)]
    return [_task_of(scene, objective) for objective in scene.objectives]


def _task_of(scene: Scene, fields: dict[str, str]) -> Task:
    return make_task(scene, fields["object"], fields["support"], fields["room"])
