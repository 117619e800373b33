"""The TextWorld facts of a simulator state: what the abstraction says is true.

Holds:
    facts_of_state -- SimState -> the set of facts, as (predicate, name, ...) tuples in the
        scene's names, the same form as ``TextWorldModel.named_facts``.

The agent in a doorway is in no room; its state then has no at(P, r) fact.
"""

from __future__ import annotations

from taskdecomp.scene.geometry import OPPOSITE
from taskdecomp.scene.model import Scene
from taskdecomp.simulator.state import SimState

__all__ = ["NamedFact", "facts_of_state"]

NamedFact = tuple[str, ...]


def facts_of_state(scene: Scene, state: SimState) -> frozenset[NamedFact]:
    """Definition 5's state s for the simulator state x."""
    facts: set[NamedFact] = set()
    if state.agent_room is not None:
        facts.add(("at", "P", state.agent_room))
    if state.carrying is None:
        facts.add(("handsfree", "I"))
    kinds = {obj.name: obj.spec for obj in scene.objects}
    for obj in state.objects:
        if kinds[obj.name].movable:
            if obj.carried:
                facts.add(("in", obj.name, "I"))
            elif obj.holder is not None:
                facts.add((kinds[obj.holder].holds or "on", obj.name, obj.holder))
            elif obj.room is not None:
                facts.add(("at", obj.name, obj.room))
        elif kinds[obj.name].holds:
            facts.add(("at", obj.name, str(obj.room)))
            if kinds[obj.name].opens:
                facts.add((str(obj.status), obj.name))
        else:
            facts.add((str(obj.status), obj.name))
    for door in scene.doors:
        (room_a, room_b), (side_a, _) = door.rooms, door.sides
        facts.add(("link", room_a, door.name, room_b))
        facts.add(("link", room_b, door.name, room_a))
        facts.add((f"{side_a}_of", room_b, room_a))
        facts.add((f"{OPPOSITE[side_a]}_of", room_a, room_b))
        if state.object(door.name).status == "open":
            facts.add(("free", room_a, room_b))
            facts.add(("free", room_b, room_a))
        start = scene.object(door.name)
        if start.state == "locked":
            for key in scene.keys:
                if key.color == start.color:
                    facts.add(("match", key.name, door.name))
    return frozenset(facts)
