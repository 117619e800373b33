"""The MiniGrid environment of a scene.

Holds:
    SceneEnv -- one MiniGrid env class for any scene file and task.
    HomeActions -- the paper's six actions.
"""

from __future__ import annotations

from collections.abc import Callable
from enum import IntEnum
from pathlib import Path
from typing import Any

from gymnasium import spaces
from minigrid.core.actions import Actions
from minigrid.core.grid import Grid
from minigrid.core.mission import MissionSpace
from minigrid.core.world_object import Door, Wall, WorldObj
from minigrid.minigrid_env import MiniGridEnv

from taskdecomp.errors import TaskdecompError
from taskdecomp.ltl.task_spec import TaskSpec, resolve_task
from taskdecomp.scene import Scene, load_scene
from taskdecomp.scene.geometry import as_cell
from taskdecomp.simulator.objects import Container, Holder, build_object
from taskdecomp.simulator.observation import GridCodes, view_image
from taskdecomp.simulator.state import ObjectState, ObjectView, SimState
from taskdecomp.task import Task

__all__ = ["MANIPULATION", "NAVIGATION", "HomeActions", "SceneEnv", "SceneEnvError"]


class SceneEnvError(TaskdecompError):
    """A scene env asked for with a setting it cannot take."""


class HomeActions(IntEnum):
    """The paper's actions: navigation {left, right, forward}, manipulation {pickup, drop, toggle}.

    The values are MiniGrid's, so a policy trained on stock MiniGrid ids reads them the same.
    """

    left = 0
    right = 1
    forward = 2
    pickup = 3
    drop = 4
    toggle = 5


NAVIGATION = frozenset({HomeActions.left, HomeActions.right, HomeActions.forward})
#: the actions that act on the cell ahead (the shield's concern; the rest only move the agent)
MANIPULATION = frozenset({HomeActions.pickup, HomeActions.drop, HomeActions.toggle})
AGENT_ARROWS = ">v<^"


def _mission(text: str) -> str:
    return text


class SceneEnv(MiniGridEnv):
    """A home from a scene file, with a pick-and-place task.

    ## Description
    The grid, walls, doors, containers, supports and movable objects of the scene. The agent
    starts on the scene's '@' facing the scene's direction, or one drawn from ``np_random`` when
    the scene says ``random``. It holds at most one object.

    ## Mission
    The task as text: "put the apple on the table in the living room".

    ## Action space
    | Num | Name    | Action                                                          |
    |-----|---------|-----------------------------------------------------------------|
    | 0   | left    | Turn left                                                       |
    | 1   | right   | Turn right                                                      |
    | 2   | forward | Move forward                                                    |
    | 3   | pickup  | Pick up the object ahead, or the top item of an open container  |
    |     |         | or a support ahead                                              |
    | 4   | drop    | Drop on the free cell ahead, into an open container, onto a     |
    |     |         | support                                                         |
    | 5   | toggle  | Open/close a door or container; unlock a door with its key      |

    ## Observation encoding
    MiniGrid's 7x7x3 partial view of (type, colour, state); see
    :mod:`taskdecomp.simulator.objects` for the container and support codes.

    ## Rewards
    ``1 - 0.9 * (step_count / max_steps)`` when the goal holds, 0 otherwise (MiniGrid's own).
    The paper's dense and sparse rewards are wrappers over this env.

    ## Termination
    Terminated when the object is on (in) the support and the agent is in the task's room;
    truncated after ``max_steps`` (1000 by default, the seed code's value). With a task
    with time (``spec=``, an LTLf formula: :mod:`taskdecomp.ltl`): terminated when the
    spec's automaton accepts the states so far (the reward as above), or when it is violated
    (reward 0, ``violated()`` true).

    ## Registered ids
    ``taskdecomp/Easy-v0``, ``taskdecomp/Medium-v0``, ``taskdecomp/Hard-v0``, and
    ``taskdecomp/Scene-v0`` with ``scene=PATH`` for a user's file.
    """

    def __init__(
        self,
        scene: Scene | str | Path = "medium",
        task: Task | str | None = None,
        max_steps: int = 1000,
        spec: TaskSpec | str | None = None,
        **kwargs: Any,
    ) -> None:
        if isinstance(max_steps, bool) or not isinstance(max_steps, int) or max_steps < 1:
            raise SceneEnvError(f"max_steps must be a whole number of 1 or more, got {max_steps!r}")
        if kwargs.get("render_mode") not in (None, "human", "rgb_array"):
            raise SceneEnvError(
                f"render_mode must be None, 'human' or 'rgb_array', got {kwargs['render_mode']!r}"
            )
        self.scene = scene if isinstance(scene, Scene) else load_scene(scene)
        self.task, self.task_spec = resolve_task(self.scene, task, spec)
        self.objects: dict[str, WorldObj] = {}
        self.spec_state = 0
        self._letter: Callable[[], int] | None = None
        self._mission_text = (
            self.task_spec.text if self.task_spec is not None else self.task.mission
        )
        # the whole mission as MiniGrid's one placeholder: a module function pickles, a lambda not
        mission_space = MissionSpace(_mission, ordered_placeholders=[[self._mission_text]])
        super().__init__(
            mission_space=mission_space,
            width=self.scene.width,
            height=self.scene.height,
            max_steps=max_steps,
            **kwargs,
        )
        self.action_space = spaces.Discrete(len(HomeActions))

    def _gen_grid(self, width: int, height: int) -> None:
        self.grid = Grid(width, height)
        self._codes: GridCodes | None = None  # encoded at the first observation
        self._changed: list[tuple[int, int]] = []
        for x, y in self.scene.walls:
            self.grid.set(x, y, Wall())
        # objects anew each episode: they are mutable and the episode changes them
        self.objects = {obj.name: build_object(obj) for obj in self.scene.objects}
        self._holders = [w for w in self.objects.values() if isinstance(w, Holder)]
        self._pieces = {o.name: o.cells for o in self.scene.objects if len(o.cells) > 1}
        for obj in self.scene.objects:
            if obj.holder is None:
                self.put_obj(self.objects[obj.name], *obj.cell)
                for x, y in obj.cells[1:]:  # furniture over several cells: one object on each
                    self.grid.set(x, y, self.objects[obj.name])
            else:
                self._holder(obj.holder).items.append(self.objects[obj.name])
        self.agent_pos = self.scene.agent_cell
        direction = self.scene.agent_direction
        self.agent_dir = self._rand_int(0, 4) if direction is None else direction
        self.mission = self._mission_text
        if self.task_spec is not None:
            from taskdecomp.simulator.labels import EnvLabeller

            self._letter = EnvLabeller(self, self.task_spec.automaton.atoms)
            self.spec_state = self.task_spec.automaton.start(self._letter())

    def step(self, action):
        if not 0 <= int(action) < len(HomeActions):
            raise ValueError(f"Unknown action {action}: the actions are 0..5 {list(HomeActions)}")
        action = HomeActions(int(action))
        front = self.front_pos
        ahead = self.grid.get(*front)
        if action in (HomeActions.pickup, HomeActions.drop, HomeActions.toggle):
            self._changed.append((int(front[0]), int(front[1])))  # encoded again at gen_obs
            if isinstance(ahead, Holder) and ahead.name in self._pieces:
                self._changed += self._pieces[ahead.name]  # each cell of the piece shows it
        if isinstance(ahead, Holder) and action in (HomeActions.pickup, HomeActions.drop):
            self._use_holder(ahead, action)
            # MiniGrid's no-op still counts the step and renders the observation
            action = Actions.done
        obs, reward, terminated, truncated, info = super().step(action)
        if self._letter is not None and self.task_spec is not None:
            self.spec_state = self.task_spec.automaton.step(self.spec_state, self._letter())
            if self.spec_state == self.task_spec.automaton.dead:
                return obs, 0.0, True, truncated, info
        if self.goal_reached():
            reward, terminated = self._reward(), True
        return obs, reward, terminated, truncated, info

    def gen_obs(self) -> dict:
        """MiniGrid's observation, its image computed from the grid directly
        (:func:`taskdecomp.simulator.observation.view_image`, equal cell for cell)."""
        codes = self._codes
        if codes is None or codes.grid is not self.grid:
            codes = self._codes = GridCodes(self.grid, self.agent_view_size)
        for cell in self._changed:
            codes.update(*cell)
        self._changed = []
        return {
            "image": view_image(self, codes),
            "direction": self.agent_dir,
            "mission": self.mission,
        }

    def count_step(self) -> bool:
        """Count a step in which nothing changes, as MiniGrid's no-op does, without computing
        an observation (it is the last one); returns whether the episode is now truncated.
        The shield blocks a manipulation this way."""
        self.step_count += 1
        if self.render_mode == "human":
            self.render()
        return self.step_count >= self.max_steps

    def _use_holder(self, holder: Holder, action: HomeActions) -> None:
        if action == HomeActions.pickup and self.carrying is None and holder.gives():
            item = holder.items.pop()
            item.cur_pos = (-1, -1)
            self.carrying = item  # type: ignore[assignment]  # MiniGrid types it as None
        elif action == HomeActions.drop and self.carrying is not None and holder.accepts():
            holder.items.append(self.carrying)
            self.carrying.cur_pos = holder.cur_pos
            self.carrying = None

    def _holder(self, name: str) -> Holder:
        holder = self.objects[name]
        assert isinstance(holder, Holder), f"{name} is not a container or support"
        return holder

    def checkpoint(self) -> tuple:
        """What one manipulation action can change: the cell ahead, its object's state and
        what is carried. ``rollback`` puts it back (Algorithm 1's x^c <- x^p)."""
        pos = as_cell(self.front_pos)
        ahead = self.grid.get(*pos)
        inner: tuple | None
        if isinstance(ahead, Door):
            inner = (ahead.is_open, ahead.is_locked)
        elif isinstance(ahead, Holder):
            inner = (getattr(ahead, "is_open", None), list(ahead.items))
        else:
            inner = None
        carried = self.carrying
        return (
            pos,
            ahead,
            inner,
            None if ahead is None else ahead.cur_pos,
            carried,
            None if carried is None else carried.cur_pos,
        )

    def front_key(self) -> tuple:
        """A hashable summary of what a manipulation can change (the cell ahead, its
        object's state, what is carried): equal before and after a step in which no
        manipulation took effect: the checkpoint, with objects by identity."""
        _, ahead, inner, _, carried, _ = self.checkpoint()
        if isinstance(ahead, Holder):
            inner = (inner[0], tuple(id(item) for item in inner[1]))
        return (id(ahead), inner, id(carried))

    def rollback(self, checkpoint: tuple) -> None:
        """Undo the manipulation since ``checkpoint`` (the agent's pose is not touched)."""
        pos, ahead, inner, ahead_pos, carried, carried_pos = checkpoint
        if self.carrying is not None and self.carrying is not carried:
            self.carrying.cur_pos = pos  # picked up since: it goes back where it was
        self.grid.set(pos[0], pos[1], ahead)
        self._changed.append((int(pos[0]), int(pos[1])))
        if ahead is not None:
            ahead.cur_pos = ahead_pos
        if isinstance(ahead, Door):
            ahead.is_open, ahead.is_locked = inner
        elif isinstance(ahead, Holder):
            if inner[0] is not None:
                ahead.is_open = inner[0]  # type: ignore[attr-defined]  # a Container
            ahead.items[:] = inner[1]
        self.carrying = carried
        if carried is not None:
            carried.cur_pos = carried_pos

    def violated(self) -> bool:
        """Whether the task spec's constraint is broken (never, without a spec)."""
        return self.task_spec is not None and self.spec_state == self.task_spec.automaton.dead

    def snapshot(self) -> tuple:
        """All one step can change: the pose, the manipulation checkpoint, the spec's state
        (the constraint shield's undo)."""
        return (tuple(self.agent_pos), self.agent_dir, self.checkpoint(), self.spec_state)

    def restore(self, snapshot: tuple) -> None:
        pos, direction, checkpoint, spec_state = snapshot
        self.rollback(checkpoint)
        self.agent_pos, self.agent_dir, self.spec_state = pos, direction, spec_state

    def goal_reached(self) -> bool:
        """Definition 8: on(object, support) and at(P, room); with a spec, its automaton
        accepts."""
        if self.task_spec is not None:
            return self.spec_state in self.task_spec.automaton.accepting
        support = self._holder(self.task.support)
        target = self.objects[self.task.object]
        return any(item is target for item in support.items) and (
            self.scene.room_of(self.agent_pos) == self.task.room
        )

    def object_view(self, name: str) -> ObjectView:
        """What the sub-task rules read of one object: status, carried, holder (cheap)."""
        world = self.objects[name]
        holder = None
        for candidate in self._holders:
            if any(item is world for item in candidate.items):
                holder = candidate.name
                break
        return ObjectView(_status(world), world is self.carrying, holder)

    def object_state(self, name: str, holders: dict[int, Holder] | None = None) -> ObjectState:
        """The state o_i of one object (Definition 3)."""
        world = self.objects[name]
        if holders is None:
            holders = {
                id(item): holder
                for holder in self.objects.values()
                if isinstance(holder, Holder)
                for item in holder.items
            }
        holder = holders.get(id(world))
        carried = world is self.carrying
        if carried:
            cell = as_cell(self.agent_pos)
        elif holder is not None:
            cell = as_cell(holder.cur_pos)
        else:
            cell = as_cell(world.cur_pos)
        return ObjectState(
            name=name,
            kind=self.scene.object(name).kind,
            cell=cell,
            room=self.scene.room_of(cell),
            status=_status(world),
            carried=carried,
            holder=holder.name if holder is not None else None,
        )

    def dfa_state(self) -> SimState:
        """The current state of the simulator's DFA (Definition 3)."""
        agent_cell = as_cell(self.agent_pos)
        holders = {
            id(item): holder
            for holder in self.objects.values()
            if isinstance(holder, Holder)
            for item in holder.items
        }
        states = [self.object_state(obj.name, holders) for obj in self.scene.objects]
        return SimState(
            agent_cell=agent_cell,
            agent_direction=int(self.agent_dir),
            agent_room=self.scene.room_of(agent_cell),
            carrying=self.carrying.name if self.carrying is not None else None,
            objects=tuple(states),
        )

    def pprint_grid(self) -> str:
        """The map as the scene file draws it, in the current state; '_' is an open door."""
        letters = {id(w): self.scene.object(n).letter or n[0] for n, w in self.objects.items()}
        rows = []
        for y in range(self.height):
            row = ""
            for x in range(self.width):
                cell = self.grid.get(x, y)
                if (x, y) == tuple(self.agent_pos):
                    row += AGENT_ARROWS[self.agent_dir]
                elif cell is None:
                    row += "."
                elif isinstance(cell, Wall):
                    row += "#"
                elif isinstance(cell, Door) and cell.is_open:
                    row += "_"
                else:
                    row += letters.get(id(cell), "?")
            rows.append(row)
        return "\n".join(rows)


def _status(world: WorldObj) -> str | None:
    if isinstance(world, Door):
        return "locked" if world.is_locked else "open" if world.is_open else "closed"
    if isinstance(world, Container):
        return "open" if world.is_open else "closed"
    return None
