"""Observations of the sub-task automaton: the index of the current sub-task, where its
target is, what kind of sub-task it is, and the way there.

Holds:
    ObserveSubtask -- the add-on wrapper giving the index (for policies without memory).
    ObserveTarget -- the add-on wrapper giving the current target's place relative to the
        agent, as a point-goal agent's compass (ours).
    ObserveKind -- the add-on wrapper giving the current sub-task's verb and whether its
        manipulation may be done where the agent stands (ours).
    ObserveRoute -- the add-on wrapper giving the moves that bring the agent nearer to the
        current target (ours).
    RouteDrops -- the add-on wrapper that turns on ObserveRoute's route for a drop (and
        ObserveKind's drop bit only at its end).
    KINDS -- the verbs of ObserveKind's code, in order.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from minigrid.core.constants import DIR_TO_VEC

from taskdecomp.reward.navigation import target_cell
from taskdecomp.reward.paths import cuts_off
from taskdecomp.reward.wrapper import core_of, wrapper_of
from taskdecomp.scene.geometry import as_cell
from taskdecomp.scene.model import Cell
from taskdecomp.simulator.env import HomeActions
from taskdecomp.simulator.navigation import distances, neighbours

__all__ = [
    "KINDS",
    "ObserveKind",
    "ObserveRoute",
    "ObserveSubtask",
    "ObserveTarget",
    "RouteDrops",
    "observation_now",
]


class _Observed(gym.Wrapper):
    """The observation gains one entry, ``key`` in ``space``, whose value ``value()`` reads
    from the reward core after every reset and step; reward and dynamics are untouched."""

    key: str

    def __init__(self, env: gym.Env, space: spaces.Space) -> None:
        super().__init__(env)
        self.core = core_of(env)
        self.observation_space = spaces.Dict(
            {**env.observation_space.spaces, self.key: space}  # type: ignore[attr-defined]
        )

    def value(self) -> Any:
        raise NotImplementedError

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        return {**obs, self.key: self.value()}, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        return {**obs, self.key: self.value()}, reward, terminated, truncated, info


class ObserveSubtask(_Observed):
    """The observation gains ``subtask``: the current sub-task's index (0-based, n' once all
    are done), a Discrete(n' + 1) space; reward and dynamics are untouched."""

    key = "subtask"

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env, spaces.Discrete(len(core_of(env).subtasks) + 1))

    def value(self) -> int:
        return self.core.done


class ObserveTarget(_Observed):
    """The observation gains ``target``: three numbers in [-1, 1], the current sub-task's
    target (:func:`~taskdecomp.reward.navigation.target_cell`) ahead of the agent and to its
    right, each over the grid's larger side, and 1 when there is a target (0, with zero
    offsets, for a drop, an object in hand, or once all sub-tasks are done). The agent's
    view is 7x7 cells; this tells it where to go beyond it, as a point-goal compass does.
    Reward and dynamics are untouched."""

    key = "target"

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env, spaces.Box(-1.0, 1.0, (3,), np.float32))

    def value(self) -> np.ndarray:
        return self.target()

    def target(self) -> np.ndarray:
        core = self.core
        env = core.scene_env
        if core.done >= len(core.subtasks):
            return np.zeros(3, np.float32)
        cell = target_cell(env, core.subtasks[core.done])
        if cell is None:
            return np.zeros(3, np.float32)
        x, y = as_cell(env.agent_pos)
        dx, dy = cell[0] - x, cell[1] - y
        fx, fy = (int(v) for v in DIR_TO_VEC[env.agent_dir])
        size = max(env.width, env.height)
        # MiniGrid's right vector is (-fy, fx)
        ahead, right = dx * fx + dy * fy, -dx * fy + dy * fx
        return np.array([ahead / size, right / size, 1.0], np.float32)


#: the sub-task verbs in the order of ObserveKind's one-hot code
KINDS = ("take", "drop", "put", "insert", "open", "close")


class ObserveKind(_Observed):
    """The observation gains ``kind``: seven numbers in {0, 1}, the current sub-task's verb
    one-hot (take, drop, put, insert, open, close; all 0 once all are done) and 1 when its
    manipulation may be done now: facing its target
    (:func:`~taskdecomp.reward.navigation.target_cell`), or, for a drop, facing empty floor
    where the thing does not cut the agent off from a target still to reach
    (:func:`~taskdecomp.reward.paths.cuts_off`). A policy told what to do and whether it
    stands where to do it needs no memory of the sub-tasks done, and learns one way of
    doing a take for every take of the plan. Reward and dynamics are untouched."""

    key = "kind"

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env, spaces.Box(0.0, 1.0, (len(KINDS) + 1,), np.float32))

    def value(self) -> np.ndarray:
        code = np.zeros(len(KINDS) + 1, np.float32)
        core = self.core
        if core.done >= len(core.subtasks):
            return code
        sub = core.subtasks[core.done]
        code[KINDS.index(sub.verb)] = 1.0
        code[-1] = float(self._ready(core.scene_env, sub))
        return code

    def _ready(self, env, sub) -> bool:
        front = as_cell(env.front_pos)
        if sub.verb != "drop":
            return front == target_cell(env, sub)
        inside = 0 <= front[0] < env.width and 0 <= front[1] < env.height
        return (
            inside
            and env.grid.get(*front) is None
            and not cuts_off(env, HomeActions.drop, self.core.subtasks[self.core.done :])
        )


def _final_room(env) -> str | None:
    """The room the agent must end in: the task's, or a final-state formula's ``at``."""
    spec = env.task_spec
    if spec is None:
        return env.task.room
    return spec.reach[-1].room if spec.reach else None


class ObserveRoute(_Observed):
    """The observation gains ``route``: five numbers in {0, 1}, which of the moves ahead, to
    the right, behind and to the left bring the agent one step nearer to a cell next to the
    current sub-task's target, over the cells it may walk on now (open doors, no thing in
    the way), and 1 when it stands next to the target; once all sub-tasks are done, the
    same toward the task's room (Definition 8's at(P, room), or the ``at`` of a final-state
    formula), the last 1 inside it. All 0 for a drop, an object in hand, a target out of
    reach, or a formula of another kind once its sub-tasks are done. The way a home robot's
    map and path planner would show it: the policy learns the manipulations, not the map.
    With ``drops`` (:class:`RouteDrops`), a drop is routed too: into the room of the target
    of the first sub-task after it that has one (to a side of it, for a door; or the final
    room), the last 1 inside, so that the thing is carried to the room where the plan goes
    on rather than put down at once and fetched back, and put down anywhere there (a room,
    not the target's side, where a drop may be cramped). Reward and dynamics are
    untouched."""

    key = "route"
    drops = False  # an ObserveRoute pickled before the drops were routed reads as without

    def __init__(self, env: gym.Env, drops: bool = False) -> None:
        super().__init__(env, spaces.Box(0.0, 1.0, (5,), np.float32))
        self.drops = drops
        self._fields: dict = {}  # target cell -> its distance field over the grid as it is

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self._fields = {}
        return super().reset(seed=seed, options=options)

    def redraw(self) -> None:
        """Forget the distance fields: the grid changed other than by the agent's step."""
        self._fields = {}

    def step(self, action):
        if action in (HomeActions.pickup, HomeActions.drop, HomeActions.toggle):
            self._fields = {}  # a door or a thing may have moved: the fields are redrawn
        return super().step(action)

    def _field(self, env, target: Cell | str) -> dict:
        """cell -> the fewest moves to a side of ``target`` (a cell), or into it (a room), over
        the grid as it is now (:func:`~taskdecomp.simulator.navigation.distances`, open
        doors only)."""
        if target in self._fields:
            return self._fields[target]
        if isinstance(target, str):
            starts = [cell for cell in np.ndindex(env.width, env.height)
                      if env.scene.room_of(cell) == target]  # fmt: skip
            self._fields[target] = distances(env, starts)
        else:
            self._fields[target] = distances(env, neighbours(target), avoid=(target,))
        return self._fields[target]

    def _target(self, env) -> Cell | str | None:
        """The cell or room the route leads to now."""
        subtasks, done = self.core.subtasks, self.core.done
        if done >= len(subtasks):
            return _final_room(env)
        if subtasks[done].verb != "drop" or not self.drops:
            return target_cell(env, subtasks[done])
        for later in subtasks[done + 1 :]:
            if (cell := target_cell(env, later)) is not None:
                return env.scene.room_of(cell) or cell  # a door's cell is in no room
        return _final_room(env)

    def value(self) -> np.ndarray:
        code = np.zeros(5, np.float32)
        env = self.core.scene_env
        target = self._target(env)
        if target is None:
            return code
        field = self._field(env, target)
        here = as_cell(env.agent_pos)
        distance = field.get(here)
        if distance is None:
            return code
        code[4] = float(distance == 0)
        for turn in range(4):  # 0 ahead, 1 right, 2 behind, 3 left (MiniGrid turns right +1)
            dx, dy = (int(v) for v in DIR_TO_VEC[(env.agent_dir + turn) % 4])
            if field.get((here[0] + dx, here[1] + dy), -2) == distance - 1:
                code[turn] = 1.0
        return code


class RouteDrops(gym.Wrapper):
    """Turns on the drop route of the :class:`ObserveRoute` inside (``drops``), and, with
    :class:`ObserveKind`, says a drop may be done (``kind``'s last 1) only at the route's
    end, inside the room: the policy's rule stays the one of every sub-task, do it where
    ``kind`` says it may be done and follow the route elsewhere (a target out of reach, no
    route, leaves the bit as it is). The observation's space and keys stay as they are."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        route = wrapper_of(
            env, ObserveRoute, "route_drops routes the drops of observe_route: turn it on"
        )
        route.drops = True

    def _observe(self, obs: dict) -> dict:
        kind, route = obs.get("kind"), obs["route"]
        if kind is None or not kind[KINDS.index("drop")] or not route.any() or route[4]:
            return obs
        kind = kind.copy()
        kind[-1] = 0.0  # not yet in the room where the plan goes on
        return {**obs, "kind": kind}

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        return self._observe(obs), info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        return self._observe(obs), reward, terminated, truncated, info


def observation_now(env: gym.Env) -> dict:
    """The observation the stack of wrappers ``env`` would give in the state it is in now,
    without a step: the scene env's, each observing add-on's entry, each observation
    wrapper's change, innermost first (after the world or the plan changed between steps);
    the route's fields redrawn."""
    stack = []
    inner = env
    while isinstance(inner, gym.Wrapper):
        stack.append(inner)
        inner = inner.env
    obs = inner.gen_obs()  # type: ignore[attr-defined]  # a SceneEnv, under SubTaskReward
    for wrapper in reversed(stack):
        if isinstance(wrapper, ObserveRoute):
            wrapper.redraw()
        if isinstance(wrapper, _Observed):
            obs = {**obs, wrapper.key: wrapper.value()}
        elif isinstance(wrapper, RouteDrops):
            obs = wrapper._observe(obs)
        elif isinstance(wrapper, gym.ObservationWrapper):
            obs = wrapper.observation(obs)
    return obs
