"""The core reward wrapper: any scene env plus any sub-task list -> sparse, dense or
potential-shaped reward, with the shield.

Holds:
    SubTaskReward -- the Gymnasium wrapper (Algorithm 1 and its variants, with the shield as
        a separate switch). Add-ons (the navigation potential, the idle penalty, the sub-task
        observation) are wrappers of their own over it: :mod:`taskdecomp.reward.addons`.
    RewardError -- a reward wrapper asked for something it cannot do.
    core_of -- the SubTaskReward inside a stack of wrappers.
    wrapper_of -- the first wrapper of a type inside a stack of wrappers.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, TypeVar

import gymnasium as gym

from taskdecomp.planner.subtasks import PlanError, SubTask, check_subtasks
from taskdecomp.reward.errors import RewardError
from taskdecomp.reward.rules import ACTION_OF_VERB, completes, potential, subtask_reward
from taskdecomp.reward_names import REWARDS
from taskdecomp.simulator.env import MANIPULATION, SceneEnv

__all__ = ["REWARDS", "RewardError", "SubTaskReward", "core_of", "wrapper_of"]

W = TypeVar("W", bound=gym.Env)


class SubTaskReward(gym.Wrapper):
    """Sub-task progress, reward and shield over a SceneEnv.

    Rewards, each times MiniGrid's time factor ``1 - 0.9 * step_count / max_steps``:

    - ``sparse``: 100 when the task's goal holds (the seed code's), 0 before.
    - ``dense``: Algorithm 1: 10 / (n' - t + 1) when sub-task t of n' is completed in order;
      100 at the goal (the last sub-task).
    - ``potential``: ``gamma * Phi(s') - Phi(s)`` with Phi the dense rewards of the sub-tasks
      done (0 at a terminal state), plus 100 at the goal: Ng et al. (1999) shaping, which keeps
      the optimal policy of the sparse reward.

    The shield (Algorithm 1's x^c <- x^p): a pickup, drop or toggle that does not complete the
    current sub-task is undone (the step still counts); navigation always applies, unless the
    env has a task spec with a constraint that the step would break: then any action is
    undone the same way. Without the shield such a step ends the episode, a failure. Apply the
    wrapper directly over the scene env (``gym.make``'s checker wrappers are fine): a kept
    state returns the last observation. Progress starts afresh at every
    reset, whether the last episode reached the goal or was cut at max_steps.

    ``info`` holds ``subtask_index`` (0-based, n' once all are done), ``subtask`` (its text),
    ``subtasks_done``, ``subtasks_total``, ``success``, and with ``potential`` ``shaping``.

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
        try:
            check_subtasks(env.unwrapped.scene, subtasks)
        except PlanError as error:
            raise RewardError(str(error)) from None
        if shield is not None and not isinstance(shield, bool):
            raise RewardError(f"shield must be true, false or None (the reward's), got {shield!r}")
        if isinstance(gamma, bool) or not isinstance(gamma, int | float) or not 0.0 < gamma <= 1.0:
            raise RewardError(f"gamma must be in (0, 1], got {gamma}")
        self.reward_name = reward
        self.shield = REWARDS[reward] if shield is None else bool(shield)
        self.gamma = gamma
        self._follow(subtasks)
        #: more rules of the shield's kind (add-ons): ``block(scene_env, action)`` True
        #: blocks the action before it is taken, as the shield blocks a manipulation
        self.blockers: list[Callable[[SceneEnv, int], bool]] = []

    def _follow(self, subtasks: tuple[SubTask, ...]) -> None:
        self.subtasks = subtasks
        self.done = 0
        n = len(subtasks)
        self._dense = [0.0] + [subtask_reward(t, n) for t in range(1, n + 1)]
        self._potential = [potential(done, n) for done in range(n + 1)]
        self._texts = [sub.text for sub in subtasks] + [None]

    def replan(self, subtasks: Sequence[SubTask]) -> None:
        """Follow ``subtasks`` from the state the episode is in, the first one due (a
        closed-loop executor's new plan); none left: every sub-task done, the goal's room
        alone to reach. The rewards after it are those of the new list."""
        subtasks = tuple(subtasks)
        if subtasks:
            try:
                check_subtasks(self.scene_env.scene, subtasks)
            except PlanError as error:
                raise RewardError(str(error)) from None
            self._follow(subtasks)
        else:
            self.done = len(self.subtasks)
        self._last_obs = self.scene_env.gen_obs()

    def __setstate__(self, state: dict) -> None:
        # an env pickled in a checkpoint written before the blockers existed has none
        state.setdefault("blockers", [])
        self.__dict__.update(state)

    @property
    def scene_env(self) -> SceneEnv:
        scene_env = self.env.unwrapped
        assert isinstance(scene_env, SceneEnv)  # checked in __init__
        return scene_env

    def _unchanged(self) -> dict:
        """The observation of a state the shield kept: the last one (a manipulation never
        moves the agent), copied so that no caller shares its array."""
        return {**self._last_obs, "image": self._last_obs["image"].copy()}

    def _info(self, info: dict, success: bool) -> dict:
        return {
            **info,
            "subtask_index": self.done,
            "subtask": self._texts[self.done],
            "subtasks_done": self.done,
            "subtasks_total": len(self.subtasks),
            "success": success,
        }

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self.done = 0
        obs, info = self.env.reset(seed=seed, options=options)
        self._last_obs = obs
        return obs, self._info(info, False)

    def step(self, action):
        env = self.scene_env
        n = len(self.subtasks)
        current = self.subtasks[self.done] if self.done < n else None
        action = int(action)
        progressed = False
        # the constraint shield: a step that would break the task spec is undone
        snapshot = (
            env.snapshot()
            if self.shield and env.task_spec is not None and env.task_spec.constrained
            else None
        )
        info: dict
        if self.blockers and any(block(env, action) for block in self.blockers):
            obs, terminated, truncated, info = self._unchanged(), False, env.count_step(), {}
        elif (
            action not in MANIPULATION
            or current is None
            or (action != ACTION_OF_VERB[current.verb] and not self.shield)
        ):
            obs, _, terminated, truncated, info = self.env.step(action)
        elif action != ACTION_OF_VERB[current.verb]:
            # this action cannot satisfy the current rule (Lemma 3): the shield blocks it
            obs, terminated, truncated, info = self._unchanged(), False, env.count_step(), {}
        else:
            before = env.object_view(current.object)
            checkpoint = env.checkpoint() if self.shield else None
            obs, _, terminated, truncated, info = self.env.step(action)
            progressed = completes(current, before, env.object_view(current.object))
            if not progressed and checkpoint is not None:  # the shield undoes it
                env.rollback(checkpoint)
                obs, terminated = self._unchanged(), False
        if snapshot is not None and env.violated():
            env.restore(snapshot)
            obs, terminated, progressed = self._unchanged(), False, False
            truncated = env.step_count >= env.max_steps
        elif env.violated():
            progressed = False  # the episode ends a failure: no sub-task reward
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
        return obs, reward, terminated, truncated, self._info(info, success)


def wrapper_of(env: gym.Env, kind: type[W], missing: str) -> W:
    """The outermost ``kind`` in ``env``'s stack of wrappers (``env`` itself included), or a
    RewardError saying ``missing``."""
    inner = env
    while not isinstance(inner, kind):
        if not isinstance(inner, gym.Wrapper):
            raise RewardError(missing)
        inner = inner.env
    return inner


def core_of(env: gym.Env) -> SubTaskReward:
    """The SubTaskReward in ``env``'s stack of wrappers (an add-on reads its progress)."""
    return wrapper_of(
        env,
        SubTaskReward,
        f"{type(env).__name__} holds no SubTaskReward; wrap the scene env in one first",
    )
