"""Where things are in the scene, as a command's words say it: the checks a statement of fact
("the key is in the drawer", "the fridge is closed") and a source ("from the fridge") make.

Holds:
    where -- 'in the fridge in the kitchen', 'on the floor in the hall'.
    relation_to -- 'in' a room or container, 'on' a support or the floor.
    is_at -- whether a thing (or any object) is at a place: a holder, a room or the floor.
    check_fact -- a statement of how things are, against the scene: None when it holds, else
        what the scene says instead.
"""

from __future__ import annotations

from taskdecomp.scene.model import Scene
from taskdecomp.task.words import Entity

__all__ = ["check_fact", "is_at", "relation_to", "where"]


def where(scene: Scene, thing: Entity) -> str:
    obj = scene.object(thing.name)
    held = f"{obj.relation} the {obj.holder}" if obj.holder else "on the floor"
    return f"{held} in the {scene.room_of(obj.cell)}"


def relation_to(scene: Scene, place: Entity) -> str:
    if place.role in ("room", "floor"):
        return "in" if place.role == "room" else "on"
    return scene.object(place.name).spec.holds or "on"


def is_at(scene: Scene, thing: Entity, place: Entity) -> bool:
    obj = scene.object(thing.name)
    if place.role == "floor":
        return obj.holder is None
    if place.role == "room":
        return scene.room_of(obj.cell) == place.name
    return obj.holder == place.name


def check_fact(scene: Scene, thing: Entity, place: Entity | None, state: str | None) -> str | None:
    """None if the thing is at the place (or in the state: open, closed, shut, locked,
    unlocked), else how it is ('the key is on the floor in the living room')."""
    if place is not None:
        if is_at(scene, thing, place):
            return None
        if thing.role == "movable":
            return f"the {thing.name} is {where(scene, thing)}"
        return f"the {thing.name} is in the {scene.room_of(scene.object(thing.name).cell)}"
    obj = scene.object(thing.name)
    if not obj.spec.opens:
        return f"the {thing.name} does not open or close"
    now = obj.state or "closed"
    holds = {
        "open": now == "open",
        "closed": now != "open",
        "shut": now != "open",
        "locked": now == "locked",
        "unlocked": now != "locked",
    }[state or "open"]
    return None if holds else f"the {thing.name} is {now}"
