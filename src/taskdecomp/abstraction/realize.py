"""Carrying out TextWorld commands in the simulator.

Holds:
    realize -- step a SceneEnv through one TextWorld command (navigation by breadth-first
        search, then the manipulation), returning the MiniGrid actions taken.
    RealizationError -- the command cannot be carried out from this state, and why.
    drop_cell -- where a dropped object leaves the agent's room connected.

This is the constructive side of Theorem 1: each abstract command has a MiniGrid action
sequence from the matching state. ``taskdecomp verify`` builds on it.
"""

from __future__ import annotations

from taskdecomp.abstraction.commands import parse_command
from taskdecomp.errors import TaskdecompError
from taskdecomp.scene.geometry import as_cell, components
from taskdecomp.scene.model import Cell
from taskdecomp.simulator.env import HomeActions, SceneEnv
from taskdecomp.simulator.navigation import path_to_face, walkable

__all__ = ["RealizationError", "drop_cell", "realize"]


class RealizationError(TaskdecompError):
    """A TextWorld command with no MiniGrid counterpart from the current state."""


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
    path = path_to_face(env, into if into is not None else cell, allowed, into is not None)
    if path is None:
        where = sorted(cell)[0] if isinstance(cell, frozenset) else cell
        raise RealizationError(
            f"'{command}': no path in the {zone} to a cell facing {where} from "
            f"{as_cell(env.agent_pos)}: something stands in the way"
        )
    return _do(env, path)


def drop_cell(env: SceneEnv) -> Cell | None:
    """A free cell of the agent's zone, which the agent can walk to, where a dropped object
    leaves the zone's walkable cells (those the agent reaches) connected and every object,
    door and neighbouring zone beside them still beside them."""
    room = env.scene.zone(env.scene.zone_of(env.agent_pos) or "")
    agent = as_cell(env.agent_pos)
    free = {c for c in room.cells if walkable(env, c)} | {agent}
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


def _is_thing(env: SceneEnv, cell: Cell) -> bool:
    """Whether an object or a door stands on ``cell`` (not a wall, not the floor)."""
    content = env.grid.get(*cell)
    return content is not None and content.type != "wall"


def realize(env: SceneEnv, command: str) -> list[HomeActions]:
    """Carry out one TextWorld command; returns the actions taken.

    Raises:
        RealizationError: the command has no MiniGrid counterpart from this state.
    """
    parsed = parse_command(env.scene, command)
    scene = env.scene
    if parsed.verb == "go":
        zone = scene.zone_of(env.agent_pos)
        for link in scene.exits:
            if zone in link.zones and link.sides[link.zones.index(zone)] == parsed.object:
                if link.door is None:  # a passage to the next zone of the room
                    other = link.zones[1 - link.zones.index(zone)]
                    return _face(env, None, command, into=scene.zone(other).cells)
                actions = _face(env, scene.object(link.door).cell, command)
                return actions + _do(env, [HomeActions.forward, HomeActions.forward])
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
