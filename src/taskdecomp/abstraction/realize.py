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


def _face(env: SceneEnv, cell: Cell, command: str) -> list[HomeActions]:
    room = env.scene.room_of(env.agent_pos)
    allowed = set(env.scene.room(room).cells) if room else None
    path = path_to_face(env, cell, allowed)
    if path is None:
        raise RealizationError(
            f"'{command}': no path in the {room} to a cell facing {cell} from {env.agent_pos}"
        )
    return _do(env, path)


def drop_cell(env: SceneEnv) -> Cell | None:
    """A free cell of the agent's room where a dropped object leaves the room connected."""
    room = env.scene.room(env.scene.room_of(env.agent_pos) or "")
    free = {c for c in room.cells if walkable(env, c)}
    agent = as_cell(env.agent_pos)
    for cell in sorted(
        free - {agent}, key=lambda c: (abs(c[0] - agent[0]) + abs(c[1] - agent[1]), c)
    ):
        if len(components(free - {cell})) == 1:
            return cell
    return None


def realize(env: SceneEnv, command: str) -> list[HomeActions]:
    """Carry out one TextWorld command; returns the actions taken.

    Raises:
        RealizationError: the command has no MiniGrid counterpart from this state.
    """
    parsed = parse_command(env.scene, command)
    scene = env.scene
    if parsed.verb == "go":
        room = scene.room_of(env.agent_pos)
        for door in scene.doors:
            if room in door.rooms and door.sides[door.rooms.index(room)] == parsed.object:
                actions = _face(env, door.cell, command)
                return actions + _do(env, [HomeActions.forward, HomeActions.forward])
        raise RealizationError(f"'{command}': the {room} has no door on its {parsed.object} side")
    state = env.dfa_state()
    if parsed.verb == "drop":
        cell = drop_cell(env)
        if cell is None:
            raise RealizationError(f"'{command}': no free cell to drop it on in the room")
        return _face(env, cell, command) + _do(env, [HomeActions.drop])
    if parsed.verb in ("take", "put", "insert") and parsed.target is not None:
        where = state.object(parsed.target).cell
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
