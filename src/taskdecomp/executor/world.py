"""The world as the simulator reports it: read, compared with what was expected, changed.

Holds:
    scene_now -- the scene with its things, doors and containers where and as they are now
        in a SceneEnv, and the agent where it stands: the start the planner plans from
        (and the name of the thing the agent holds, which no scene file can say).
    world_of -- the part of verify's DFA state the agent's pose leaves out: what is held,
        where each thing lies, each door's and container's state.
    surprised -- whether a step left the world other than the model of the simulator
        (verify's SceneDFA) says the action does (or the shield's undoing of it).
    perturb -- one change made behind the agent's back: a thing moved to another holder,
        or a door opened, closed, locked or unlocked; returns what changed.
    set_door, move_thing -- the two kinds of change, one given.

A plan is made on a scene; re-planning builds that scene from the simulator's state, so
the text game, the search and the merge run as for any scene file.
"""

from __future__ import annotations

import dataclasses
import random
from collections.abc import Callable
from typing import Any

from minigrid.core.world_object import Door

from taskdecomp.scene.geometry import STEPS, as_cell
from taskdecomp.scene.model import Cell, Scene, SceneObject
from taskdecomp.simulator.env import SceneEnv
from taskdecomp.simulator.navigation import walkable
from taskdecomp.simulator.objects import Holder
from taskdecomp.verify import DFAState, SceneDFA

__all__ = ["move_thing", "perturb", "scene_now", "set_door", "surprised", "world_of"]


def _stand_cell(env: SceneEnv) -> Cell:
    """Where the planner puts the agent: its cell, or, in a doorway (no zone of the text
    game), the walkable cell of a zone ahead of it, else beside it."""
    here = as_cell(env.agent_pos)
    if env.scene.zone_of(here) is not None:
        return here
    ahead = as_cell(env.front_pos)
    sides = [ahead] + [(here[0] + dx, here[1] + dy) for dx, dy in STEPS.values()]
    free = walkable(env)
    for cell in sides:
        if env.scene.zone_of(cell) is not None and free(cell):
            return cell
    return here


def scene_now(env: SceneEnv) -> tuple[Scene, str | None]:
    """(the env's scene as the env is now, the thing carried or None).

    Doors and containers take their state; a thing in or on a holder is listed there in the
    holder's order (the top last, as the simulator stacks them); a thing on the floor takes
    its cell; the thing carried is put on the floor at the agent's cell (the planner is
    then told it is in hand: :func:`taskdecomp.executor.planning.plan_now`). The rooms, walls
    and doors' places do not change, so the zones and exits of the scene hold as they are.
    """
    scene = env.scene
    state = env.dfa_state()
    stand = _stand_cell(env)
    order = {id(item): index for h in env._holders for index, item in enumerate(h.items)}
    loose: list[SceneObject] = []
    held: list[tuple[str, int, SceneObject]] = []
    for obj in scene.objects:
        now = state.object(obj.name)
        if obj.is_movable:
            if now.holder is not None:
                kind = scene.object(now.holder).spec.holds
                moved = dataclasses.replace(obj, holder=now.holder, relation=kind,
                                            cell=scene.object(now.holder).cell, letter=None,
                                            cells=())  # fmt: skip
                held.append((now.holder, order[id(env.objects[obj.name])], moved))
                continue
            cell = stand if now.carried else now.cell
            loose.append(dataclasses.replace(obj, holder=None, relation=None, cell=cell,
                                             cells=()))  # fmt: skip
        elif obj.state is not None and now.status is not None:
            loose.append(dataclasses.replace(obj, state=now.status))
        else:
            loose.append(obj)
    holders = [h.name for h in scene.holders]
    held.sort(key=lambda item: (holders.index(item[0]), item[1]))
    replica = dataclasses.replace(
        scene,
        objects=(*loose, *(obj for _, _, obj in held)),
        agent_cell=stand,
        agent_direction=int(env.agent_dir),
        holder_zones=dict(scene.holder_zones),
        _room_of_cell={},
        _zone_of_cell={},
    )
    return replica, state.carrying


def world_of(state: DFAState) -> tuple:
    """What is held, where each thing is, each door's and container's state."""
    return (state.carrying, state.floor, state.held, state.status)


def surprised(dfa: SceneDFA, before: DFAState, action: int, after: DFAState) -> bool:
    """Whether ``after`` is neither the state the action leads to from ``before`` in the
    simulator's model nor ``before`` itself (the shield, or a blocker, undid the action)."""
    seen = world_of(after)
    return seen != world_of(before) and seen != world_of(dfa.step(before, action))


def _door_changes(env: SceneEnv) -> list[tuple[str, str]]:
    """(door, new state) for each change a person could make to a door the agent is not in:
    open <-> closed, and locked <-> closed where a key of its colour is in the home."""
    keys = {obj.color for obj in env.scene.keys}
    here = as_cell(env.agent_pos)
    changes = []
    for obj in env.scene.door_objects:
        door = env.objects[obj.name]
        assert isinstance(door, Door)
        if as_cell(door.cur_pos) == here:
            continue
        if door.is_open:
            changes.append((obj.name, "closed"))
            if obj.color in keys:
                changes.append((obj.name, "locked"))
        elif door.is_locked:
            changes.append((obj.name, "closed"))
        else:
            changes.append((obj.name, "open"))
            if obj.color in keys:
                changes.append((obj.name, "locked"))
    return changes


def _goals(env: SceneEnv) -> set[tuple[str, str]]:
    """(thing, holder) of each placement the task asks for."""
    spec = env.task_spec
    tasks = spec.objectives if spec is not None else (env.task,)
    return {(task.object, task.support) for task in tasks}


def _thing_moves(env: SceneEnv) -> list[tuple[str, str]]:
    """(thing, holder) for each thing not in the agent's hand, on top of a holder or on the
    floor, and each other holder it could be put in or on but where the task wants it (a
    change doing the task's work tests nothing)."""
    goals = _goals(env)
    moves = []
    for obj in env.scene.objects:
        if not obj.is_movable or obj.spec.unlocks:
            continue
        view = env.object_view(obj.name)
        if view.carried:
            continue
        world = env.objects[obj.name]
        if view.holder is not None and env._holder(view.holder).items[-1] is not world:
            continue  # under another thing
        for holder in env.scene.holders:
            if holder.name != view.holder and (obj.name, holder.name) not in goals:
                moves.append((obj.name, holder.name))
    return moves


def set_door(env: SceneEnv, name: str, state: str) -> None:
    """The door ``name`` made "open", "closed" or "locked" behind the agent's back."""
    door: Any = env.objects[name]
    door.is_open, door.is_locked = state == "open", state == "locked"
    env._changed.append(as_cell(door.cur_pos))


def move_thing(env: SceneEnv, name: str, holder_name: str) -> None:
    """The thing ``name`` (not in hand) put in or on the holder ``holder_name``, on top."""
    world = env.objects[name]
    view = env.object_view(name)
    if view.holder is not None:
        source = env._holder(view.holder)
        source.items.remove(world)
        env._changed += list(env.scene.object(view.holder).covers)
    else:
        cell = as_cell(world.cur_pos)
        env.grid.set(cell[0], cell[1], None)
        env._changed.append(cell)
    target: Holder = env._holder(holder_name)
    target.items.append(world)
    world.cur_pos = target.cur_pos
    env._changed += list(env.scene.object(holder_name).covers)


def _to_floor(env: SceneEnv, name: str, cell: Cell) -> None:
    """The thing ``name``, in or on a holder, put back on the floor at ``cell``."""
    world = env.objects[name]
    view = env.object_view(name)
    assert view.holder is not None
    env._holder(view.holder).items.remove(world)
    env._changed += list(env.scene.object(view.holder).covers)
    env.grid.set(cell[0], cell[1], world)
    world.cur_pos = cell
    env._changed.append(cell)


def _change(env: SceneEnv, what: str, name: str, value: str) -> tuple[str, Callable[[], None]]:
    """Make one change; (its description, the change that undoes it)."""
    if what == "move":
        was = env.object_view(name).holder
        cell = as_cell(env.objects[name].cur_pos) if was is None else None
        move_thing(env, name, value)
        onto = "into" if env.scene.object(value).spec.holds == "in" else "onto"
        text = f"the {name} was moved from {f'the {was}' if was else 'the floor'} {onto} "
        text += f"the {value}"
        if was is None:
            assert cell is not None
            floor: Cell = cell
            return text, lambda: _to_floor(env, name, floor)
        holder: str = was
        return text, lambda: move_thing(env, name, holder)
    status = env.object_view(name).status
    assert status is not None  # a door's: open, closed or locked
    set_door(env, name, value)
    return f"the {name} was {status} and is now {value}", lambda: set_door(env, name, status)


def perturb(
    env: SceneEnv,
    rng: random.Random,
    kind: str | None = None,
    keeps: Callable[[], bool] | None = None,
) -> str | None:
    """One change, drawn by ``rng`` from every thing move and door change possible now
    (:func:`_thing_moves`, :func:`_door_changes`; ``kind`` "move" or "door": those only),
    the first in a shuffled order after which ``keeps()`` holds (the task can still be
    done: the others are undone); its description, or None if none is."""
    options: list[tuple[str, str, str]] = []
    if kind in (None, "move"):
        options += [("move", t, h) for t, h in _thing_moves(env)]
    if kind in (None, "door"):
        options += [("door", d, s) for d, s in _door_changes(env)]
    rng.shuffle(options)
    for what, name, value in options:
        text, undo = _change(env, what, name, value)
        if keeps is None or keeps():
            return text
        undo()
    return None
