"""Carrying out TextWorld commands in the simulator.

Holds:
    realize -- step a SceneEnv through one TextWorld command (navigation by breadth-first
        search, then the manipulation), returning the MiniGrid actions taken.
    realize_all -- a plan's commands in turn, a thing just past a door taken from the
        doorway when the plan's next command takes it.
    RealizationError -- the command cannot be carried out from this state, and why.
    drop_cell -- where a dropped object leaves the agent's room connected.

This is the constructive side of Theorem 1: each abstract command has a MiniGrid action
sequence from the matching state. ``taskdecomp verify`` builds on it.
"""

from __future__ import annotations

from collections.abc import Iterator

from taskdecomp.abstraction.commands import parse_game_command
from taskdecomp.errors import TaskdecompError
from taskdecomp.scene.geometry import as_cell, components
from taskdecomp.scene.model import Cell
from taskdecomp.simulator.env import HomeActions, SceneEnv
from taskdecomp.simulator.navigation import path_to_face, walkable

__all__ = ["DoorwayBlockedError", "RealizationError", "drop_cell", "realize", "realize_all"]


class RealizationError(TaskdecompError):
    """A TextWorld command with no MiniGrid counterpart from the current state."""


class DoorwayBlockedError(RealizationError):
    """A go that stops in the doorway: ``thing`` (if one) lies just past the door."""

    def __init__(self, message: str, thing: str | None) -> None:
        super().__init__(message)
        self.thing = thing


def realize_all(env: SceneEnv, commands) -> Iterator[bool]:
    """Carry out the commands, one per ``next()``: yields after each whether the two worlds
    can be compared now. A go stopped in the doorway by a thing just past the door, the next
    command its take, is carried out with that take (the robot, hand free, takes the thing
    from the doorway, then steps in): the worlds are compared after the take.

    Raises:
        RealizationError: the command due has no MiniGrid counterpart from this state.
    """
    commands = tuple(commands)
    index = 0
    while index < len(commands):
        try:
            realize(env, commands[index])
        except DoorwayBlockedError as error:
            then = commands[index + 1] if index + 1 < len(commands) else None
            if error.thing is None or then != f"take {error.thing}" or env.carrying:
                raise
            _do(env, [HomeActions.pickup])
            if env.carrying is None:
                raise
            _do(env, [HomeActions.forward])
            yield False
            index += 1
        yield True
        index += 1


def _do(env: SceneEnv, actions: list[HomeActions]) -> list[HomeActions]:
    for action in actions:
        env.step(action)
    return actions


def _face(env: SceneEnv, cell, command: str, into: frozenset[Cell] | None = None):
    """Walk inside the agent's zone (and ``into`` a neighbouring one) to face ``cell`` (a
    cell or a piece's cells), or onto a cell of ``into``."""
    zone = env.scene.zone_of(env.agent_pos)
    allowed = set(env.scene.zone(zone).cells) if zone else None
    if allowed is not None and into is not None:
        allowed |= into
    target = into if into is not None else cell
    path = path_to_face(env, target, allowed, into is not None)
    if path is None:
        where = sorted(cell)[0] if isinstance(cell, frozenset) else cell
        if into is not None:
            where = sorted(into)[0]
        raise RealizationError(
            f"'{command}': no path in the {zone} to a cell facing {where} from "
            f"{as_cell(env.agent_pos)}: {_in_the_way(env, target, allowed, into is not None)}"
        )
    return _do(env, path)


def _floor_things(env: SceneEnv):
    """(name, cell) of every movable thing lying on the floor."""
    for obj in env.dfa_state().objects:
        if env.scene.object(obj.name).is_movable and not obj.carried and obj.holder is None:
            yield obj.name, as_cell(obj.cell)


def _in_the_way(env: SceneEnv, target, allowed, into: bool) -> str:
    """Which thing on the floor, once gone, opens the way: named with its cell and zone."""
    for name, cell in sorted(_floor_things(env), key=lambda t: t[1]):
        if allowed is not None and cell not in allowed:
            continue
        content = env.grid.get(*cell)
        env.grid.set(cell[0], cell[1], None)
        try:
            opened = path_to_face(env, target, allowed, into) is not None
        finally:
            env.grid.set(cell[0], cell[1], content)
        if opened:
            return f"the {name} at {cell} in the {env.scene.zone_of(cell)} stands in the way"
    return "the way is walled off by furniture, doors or things"


def drop_cell(env: SceneEnv) -> Cell | None:
    """A free cell of the agent's zone, which the agent can walk to, where a dropped object
    leaves the zone's walkable cells (those the agent reaches) connected and every object,
    door and neighbouring zone beside them still beside them."""
    room = env.scene.zone(env.scene.zone_of(env.agent_pos) or "")
    agent = as_cell(env.agent_pos)
    free = set(filter(walkable(env), room.cells)) | {agent}
    reached = next((part for part in components(free) if agent in part), frozenset())

    def beside(cell: Cell):
        return ((cell[0] + dx, cell[1] + dy) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)))

    zone = env.scene.zone_of(agent)
    faced = {  # objects and doors beside the walkable cells, and the next zones' cells
        n
        for c in reached
        for n in beside(c)
        if n not in reached and (_is_thing(env, n) or env.scene.zone_of(n) not in (None, zone))
    }
    for cell in sorted(
        reached - {agent}, key=lambda c: (abs(c[0] - agent[0]) + abs(c[1] - agent[1]), c)
    ):
        rest = reached - {cell}
        if len(components(rest)) == 1 and all(any(n in rest for n in beside(f)) for f in faced):
            return cell
    return None


def _past_the_door(env: SceneEnv, door: str, cell: Cell) -> tuple[str, str | None]:
    ahead = as_cell(env.front_pos)
    things = dict((c, n) for n, c in _floor_things(env))
    if ahead in things:
        zone = env.scene.zone_of(ahead)
        why = f"the {things[ahead]} at {ahead} in the {zone} stands in the way just past the {door}"
        return why, things[ahead]
    return f"the way past the {door} at {cell} is blocked at {ahead}", None


def _is_thing(env: SceneEnv, cell: Cell) -> bool:
    """Whether an object or a door stands on ``cell`` (not a wall, not the floor)."""
    content = env.grid.get(*cell)
    return content is not None and content.type != "wall"


def realize(env: SceneEnv, command: str) -> list[HomeActions]:
    """Carry out one TextWorld command; returns the actions taken.

    Raises:
        RealizationError: the command has no MiniGrid counterpart from this state.
    """
    parsed = parse_game_command(env.scene, command)
    scene = env.scene
    if parsed.verb == "go":
        zone = scene.zone_of(env.agent_pos)
        for link in scene.exits:
            if zone in link.zones and link.sides[link.zones.index(zone)] == parsed.object:
                if link.door is None:  # a passage to the next zone of the room
                    other = link.zones[1 - link.zones.index(zone)]
                    return _face(env, None, command, into=scene.zone(other).cells)
                door = scene.object(link.door).cell
                actions = _face(env, door, command)
                actions += _do(env, [HomeActions.forward, HomeActions.forward])
                other = link.zones[1 - link.zones.index(zone)]
                if scene.zone_of(env.agent_pos) != other:
                    why, thing = _past_the_door(env, link.door, door)
                    raise DoorwayBlockedError(
                        f"'{command}': {why} (the robot stops in the doorway at {door}, short "
                        f"of the {other})",
                        thing,
                    )
                return actions
        raise RealizationError(
            f"'{command}': the {zone} has no way out on its {parsed.object} side"
        )
    state = env.dfa_state()
    if parsed.verb == "drop":
        cell = drop_cell(env)
        if cell is None:
            raise RealizationError(f"'{command}': no free cell to drop it on in the room")
        return _face(env, cell, command) + _do(env, [HomeActions.drop])
    where: Cell | frozenset[Cell]
    if parsed.verb in ("take", "put", "insert") and parsed.target is not None:
        where = frozenset(scene.object(parsed.target).covers)
    elif scene.object(parsed.object).is_holder:
        where = frozenset(scene.object(parsed.object).covers)
    else:
        where = state.object(parsed.object).cell
    action = {
        "open": HomeActions.toggle,
        "close": HomeActions.toggle,
        "unlock": HomeActions.toggle,
        "take": HomeActions.pickup,
        "put": HomeActions.drop,
        "insert": HomeActions.drop,
    }[parsed.verb]
    actions = [action]
    if parsed.verb == "unlock":
        # MiniGrid's toggle unlocks and opens at once; TextWorld's unlock leaves the door
        # closed, so toggle again to close it and keep the two worlds in step
        actions.append(HomeActions.toggle)
    return _face(env, where, command) + _do(env, actions)
