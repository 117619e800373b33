"""The reward wrapper: any scene env plus any sub-task list -> sparse, dense or shaped reward.

Holds:
    SubTaskReward -- the Gymnasium wrapper (Algorithm 1 and its variants, with the shield as
        a separate switch).
    REWARDS -- the reward names, and the shield each takes by default.
    NAVIGATION_WEIGHT -- the largest value of the navigation potential.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
from gymnasium import spaces

from taskdecomp.errors import TaskdecompError
from taskdecomp.planner.subtasks import SubTask
from taskdecomp.registry import DEFAULT_SHIELD
from taskdecomp.reward.rules import ACTION_OF_VERB, completes, potential, subtask_reward
from taskdecomp.simulator.env import HomeActions, SceneEnv
from taskdecomp.simulator.navigation import distances_to_face

__all__ = ["MANIPULATION", "NAVIGATION_WEIGHT", "REWARDS", "RewardError", "SubTaskReward"]

#: reward name -> the shield it takes unless told
REWARDS = DEFAULT_SHIELD
MANIPULATION = frozenset({HomeActions.pickup, HomeActions.drop, HomeActions.toggle})
#: Phi_nav spans [-NAVIGATION_WEIGHT, 0]. Chosen on medium (seeds 1, 2) from 0.4 and 4: with
#: the paper's dense reward 0.4 solved in 34.8k frames, 4 in 18.4k; hard is the check left out
NAVIGATION_WEIGHT = 4.0


class RewardError(TaskdecompError):
    """A reward wrapper asked for something it cannot do."""


class SubTaskReward(gym.Wrapper):
    """Sub-task progress, reward and shield over a SceneEnv.

    Rewards, each times MiniGrid's time factor ``1 - 0.9 * step_count / max_steps``:

    - ``sparse``: 100 when the task's goal holds (the seed code's), 0 before.
    - ``dense``: Algorithm 1: 10 / (n' - t + 1) when sub-task t of n' is completed in order;
      100 at the goal (the last sub-task).
    - ``potential``: ``gamma * Phi(s') - Phi(s)`` with Phi the dense rewards of the sub-tasks
      done (0 at a terminal state), plus 100 at the goal: Ng et al. (1999) shaping, which keeps
      the optimal policy of the sparse reward.

    ``navigation`` (ours, on top of any of them) adds ``gamma * Phi_nav(s') - Phi_nav(s)``
    with ``Phi_nav = -NAVIGATION_WEIGHT * d / d_max``: d the fewest moves from the agent's
    cell to one next to the current sub-task's target (the door or container to open, the
    holder or cell of the object to take, the support or container to put on or into;
    :func:`~taskdecomp.simulator.navigation.distances_to_face`), d_max the largest such
    distance in the scene, 0 for a drop, once all are done and at a terminal state. Being
    potential-based shaping over (state, sub-task), it leaves the optimal policy of the
    reward under it unchanged and tells the policy which way to walk.

    ``idle_penalty`` (ours, on top of any of them) subtracts that much for a step that
    changes nothing: a forward into a wall, a closed door or an object, a manipulation the
    shield blocks or that has no effect. The environment is deterministic, so dropping an
    idle step from an episode reaches the same states a step sooner, which every reward
    here pays at least as well (the time factor only shrinks, the potentials telescope):
    no optimal policy takes an idle step, and the penalty leaves the optimal policies as
    they were while it makes the loops a greedy policy can fall into cost something.

    The shield (Algorithm 1's x^c <- x^p): a pickup, drop or toggle that does not complete the
    current sub-task is undone (the step still counts); navigation always applies. Apply the
    wrapper directly over the scene env (``gym.make``'s checker wrappers are fine): a kept
    state returns the last observation. Progress starts afresh at every
    reset, whether the last episode reached the goal or was cut at max_steps.

    ``info`` holds ``subtask_index`` (0-based, n' once all are done), ``subtask`` (its text),
    ``subtasks_done``, ``subtasks_total``, ``success``, with ``idle_penalty`` ``idle`` (the
    step changed nothing), and with ``potential`` or ``navigation`` ``shaping``.
    With ``observe_subtask`` the observation gains ``subtask``, the index, for policies
    without memory.

    Example:
        >>> from taskdecomp.planner import SubTask
        >>> from taskdecomp.simulator import make_env
        >>> subtasks = [SubTask("take", "apple"), SubTask("put", "apple", "table")]
        >>> env = SubTaskReward(make_env("easy"), subtasks, reward="dense")
        >>> obs, info = env.reset(seed=1)
        >>> info["subtask"], info["subtasks_total"], env.shield
        ('take apple', 2, True)
    """

    def __init__(
        self,
        env: gym.Env,
        subtasks: Sequence[SubTask],
        reward: str = "dense",
        shield: bool | None = None,
        gamma: float = 0.99,
        observe_subtask: bool = False,
        navigation: bool = False,
        idle_penalty: float = 0.0,
    ) -> None:
        super().__init__(env)
        if not isinstance(env.unwrapped, SceneEnv):
            raise RewardError(
                f"SubTaskReward wraps a taskdecomp SceneEnv, got {type(env.unwrapped).__name__}; "
                "make the env with taskdecomp.simulator.make_env or a taskdecomp/ id"
            )
        if reward not in REWARDS:
            raise RewardError(f"unknown reward '{reward}'; choose one of: {', '.join(REWARDS)}")
        subtasks = tuple(subtasks)
        if not subtasks:
            raise RewardError("the sub-task list is empty; plan the task first (taskdecomp plan)")
        names = {obj.name for obj in env.unwrapped.scene.objects}
        for number, sub in enumerate(subtasks, start=1):
            if not isinstance(sub, SubTask):
                raise RewardError(f"sub-task {number} is a {type(sub).__name__}, not a SubTask")
            for name in (sub.object, sub.target, sub.key):
                if name is not None and name not in names:
                    raise RewardError(
                        f"sub-task {number} '{sub.text}' names '{name}', which the scene "
                        f"{env.unwrapped.scene.name} lacks; it has: {', '.join(sorted(names))}"
                    )
        if not 0.0 < gamma <= 1.0:
            raise RewardError(f"gamma must be in (0, 1], got {gamma}")
        if not idle_penalty >= 0.0:
            raise RewardError(f"idle_penalty must be 0 or more, got {idle_penalty}")
        self.subtasks = subtasks
        self.reward_name = reward
        self.shield = REWARDS[reward] if shield is None else bool(shield)
        self.gamma = gamma
        self.observe_subtask = observe_subtask
        self.navigation = navigation
        self.idle_penalty = float(idle_penalty)
        self._fields: dict = {}  # target cell -> (distance field, its largest distance)
        self._nav_phi = 0.0
        self.done = 0
        n = len(subtasks)
        self._dense = [0.0] + [subtask_reward(t, n) for t in range(1, n + 1)]
        self._potential = [potential(done, n) for done in range(n + 1)]
        self._texts = [sub.text for sub in subtasks] + [None]
        if observe_subtask:
            self.observation_space = spaces.Dict(
                {**env.observation_space.spaces, "subtask": spaces.Discrete(len(subtasks) + 1)}
            )

    @property
    def scene_env(self) -> SceneEnv:
        return self.env.unwrapped

    def _unchanged(self) -> dict:
        """The observation of a state the shield kept: the last one (a manipulation never
        moves the agent), copied so that no caller shares its array."""
        return {**self._last_obs, "image": self._last_obs["image"].copy()}

    def _observe(self, obs: dict) -> dict:
        if self.observe_subtask:
            obs = {**obs, "subtask": self.done}
        return obs

    def _info(self, info: dict, success: bool, idle: bool | None) -> dict:
        if idle is not None:
            info = {**info, "idle": idle}
        return {
            **info,
            "subtask_index": self.done,
            "subtask": self._texts[self.done],
            "subtasks_done": self.done,
            "subtasks_total": len(self.subtasks),
            "success": success,
        }

    def _target_cell(self, sub: SubTask):
        """Where the agent must go for ``sub`` now, or None (a drop, anywhere)."""
        env = self.scene_env
        if sub.verb in ("open", "close"):
            return tuple(int(v) for v in env.objects[sub.object].cur_pos)
        if sub.verb in ("put", "insert"):
            return tuple(int(v) for v in env.objects[sub.target].cur_pos)
        if sub.verb == "take":
            view = env.object_view(sub.object)
            if view.carried:
                return None
            world = env.objects[view.holder] if view.holder else env.objects[sub.object]
            return tuple(int(v) for v in world.cur_pos)
        return None

    def navigation_potential(self) -> float:
        """Phi_nav of the current state (0 unless ``navigation``); see the class docstring."""
        if not self.navigation or self.done >= len(self.subtasks):
            return 0.0
        target = self._target_cell(self.subtasks[self.done])
        if target is None:
            return 0.0
        if target not in self._fields:
            field = distances_to_face(self.scene_env.scene, target)
            self._fields[target] = (field, max(field.values(), default=0) or 1)
        field, largest = self._fields[target]
        distance = field.get(tuple(int(v) for v in self.scene_env.agent_pos), largest)
        return -NAVIGATION_WEIGHT * distance / largest

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self.done = 0
        obs, info = self.env.reset(seed=seed, options=options)
        self._last_obs = obs
        self._nav_phi = self.navigation_potential()
        return self._observe(obs), self._info(info, False, False if self.idle_penalty else None)

    def step(self, action):
        env = self.scene_env
        n = len(self.subtasks)
        current = self.subtasks[self.done] if self.done < n else None
        action = int(action)
        progressed = False
        track = self.idle_penalty > 0  # idle steps are looked for only when they cost
        if action not in MANIPULATION:
            x, y = env.agent_pos
            obs, _, terminated, truncated, info = self.env.step(action)
            # a turn always changes the pose; a forward that did not move changed nothing
            idle = action == HomeActions.forward and env.agent_pos[0] == x and env.agent_pos[1] == y
        elif current is None or (action != ACTION_OF_VERB[current.verb] and not self.shield):
            key = env.front_key() if track else None
            obs, _, terminated, truncated, info = self.env.step(action)
            idle = track and key == env.front_key()
        elif action != ACTION_OF_VERB[current.verb]:
            # this action cannot satisfy the current rule (Lemma 3): the shield blocks it
            obs, terminated, truncated, info = self._unchanged(), False, env.count_step(), {}
            idle = True
        else:
            before = env.object_view(current.object)
            key = env.front_key() if track and not self.shield else None
            checkpoint = env.checkpoint() if self.shield else None
            obs, _, terminated, truncated, info = self.env.step(action)
            progressed = completes(current, before, env.object_view(current.object))
            if not progressed and self.shield:
                env.rollback(checkpoint)
                obs, terminated = self._unchanged(), False
            idle = not progressed and (self.shield or (track and key == env.front_key()))
        self._last_obs = obs
        done_before = self.done
        success = bool(terminated) and env.goal_reached()
        if progressed:
            self.done += 1
        if success:
            self.done = n
        factor = 1.0 - 0.9 * (env.step_count / env.max_steps)  # time_factor, inlined
        reward = 100.0 * factor if success else 0.0
        if self.reward_name == "dense":
            if progressed and self.done < n and not success:
                reward += self._dense[self.done] * factor
        elif self.reward_name == "potential":
            after = 0.0 if terminated else self._potential[self.done]
            shaping = self.gamma * after - self._potential[done_before]
            info = {**info, "shaping": shaping}
            reward += shaping
        if track and idle:
            reward -= self.idle_penalty
        if self.navigation:
            before, self._nav_phi = self._nav_phi, self.navigation_potential()
            shaping = (0.0 if terminated else self.gamma * self._nav_phi) - before
            info = {**info, "shaping": info.get("shaping", 0.0) + shaping}
            reward += shaping
        return (
            self._observe(obs),
            reward,
            terminated,
            truncated,
            self._info(info, success, idle if track else None),
        )
