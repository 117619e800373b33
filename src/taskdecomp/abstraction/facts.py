"""The TextWorld facts of a simulator state: what the abstraction says is true.

Holds:
    facts_of_state -- SimState -> the set of facts, as (predicate, name, ...) tuples in the
        scene's names, the same form as ``TextWorldModel.named_facts``.

The text game's rooms are the scene's zones: the agent, a thing on the floor, a piece of
furniture are at the zone of their cell (furniture: the zone it is used from). The agent in a
doorway is in no zone; its state then has no at(P, r) fact.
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
    agent_zone = scene.zone_of(state.agent_cell)
    if agent_zone is not None:
        facts.add(("at", "P", agent_zone))
    if state.carrying is None:
        facts.add(("handsfree", "I"))
    kinds = {obj.name: obj.spec for obj in scene.objects}
    blocked = {obj.name for obj in scene.blocked_doors}  # no exit, not in the text game
    for obj in state.objects:
        if obj.name in blocked:
            continue
        if kinds[obj.name].movable:
            if obj.carried:
                facts.add(("in", obj.name, "I"))
            elif obj.holder is not None:
                facts.add((kinds[obj.holder].holds or "on", obj.name, obj.holder))
            elif scene.zone_of(obj.cell) is not None:
                facts.add(("at", obj.name, str(scene.zone_of(obj.cell))))
        elif kinds[obj.name].holds:
            facts.add(("at", obj.name, str(scene.zone_of_object(obj.name))))
            if kinds[obj.name].opens:
                facts.add((str(obj.status), obj.name))
        else:
            facts.add((str(obj.status), obj.name))
    for link in scene.exits:
        (room_a, room_b), (side_a, _) = link.zones, link.sides
        facts.add((f"{side_a}_of", room_b, room_a))
        facts.add((f"{OPPOSITE[side_a]}_of", room_a, room_b))
        if link.door is None or state.object(link.door).status == "open":
            facts.add(("free", room_a, room_b))  # a passage inside a room is always free
            facts.add(("free", room_b, room_a))
        if link.door is None:
            continue
        facts.add(("link", room_a, link.door, room_b))
        facts.add(("link", room_b, link.door, room_a))
        start = scene.object(link.door)
        if start.state == "locked":
            for key in scene.keys:
                if key.color == start.color:
                    facts.add(("match", key.name, link.door))
    return frozenset(facts)
