"""The tasks one policy trains on, and the env that draws one of them each episode.

Holds:
    TaskPool -- a Problem of many tasks: the first task's fields (what ``watch`` shows and
        ``problem.json`` records), the pool's commands and Problems, the held-out commands
        and Problems, and the settings that drew them; its reward env is a MultiTaskEnv; it
        writes ``tasks.json`` (``tasks``: trained on, ``held_out``: kept out) beside
        ``problem.json``.
    MultiTaskEnv -- each episode, one of the pool's tasks (drawn by the env's seed, or
        ``reset(options={"task": i})``): that task's reward env, made as a per-command
        run's env is (:meth:`taskdecomp.problem.Problem.reward_env`), so its reward, shield
        and observation are that run's.
    read_tasks -- a run folder's ``tasks.json`` back as a TaskPool.
    TASKS_FORMAT -- the format of ``tasks.json``.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from taskdecomp.files import read_document, write_json
from taskdecomp.problem import Problem, ProblemError, problem_from_dict

__all__ = ["TASKS_FORMAT", "MultiTaskEnv", "TaskPool", "read_tasks"]

TASKS_FORMAT = "taskdecomp-tasks/1"


@dataclass(frozen=True)
class TaskPool(Problem):
    """Many tasks, in one or more scenes; the Problem's own fields are the first task's.
    ``held_out`` are the commands kept out of training (none of them a task of the pool):
    what a run is measured on."""

    #: the commands in words, one per task
    words: tuple[str, ...] = ()
    #: the Problems of the commands (the first is this pool's own fields)
    problems: tuple[Problem, ...] = ()
    #: the settings that drew the pool, and what the drawing did (drawn, refused) of the
    #: trained and the held-out tasks
    settings: dict = dataclasses.field(default_factory=dict)
    draw: dict = dataclasses.field(default_factory=dict)
    #: (command, Problem) of the held-out tasks
    held_out: tuple[tuple[str, Problem], ...] = ()

    @classmethod
    def of(cls, tasks, settings: dict, draw: dict, held_out=()) -> TaskPool:
        """A pool of ``tasks`` ((command, Problem) pairs) and ``held_out`` (the same)."""
        tasks = tuple(tasks)
        if not tasks:
            raise ProblemError(
                "no command drawn for the home could be done; give another scene or more "
                "--tasks attempts"
            )
        first = {f.name: getattr(tasks[0][1], f.name) for f in dataclasses.fields(Problem)}
        return cls(
            **first,
            words=tuple(words for words, _ in tasks),
            problems=tuple(problem for _, problem in tasks),
            settings=settings,
            draw=draw,
            held_out=tuple(held_out),
        )

    @property
    def trained(self) -> list[tuple[str, Problem]]:
        """(command, Problem) of the tasks trained on."""
        return list(zip(self.words, self.problems, strict=True))

    def reward_env(self, **kwargs) -> gym.Env:
        return MultiTaskEnv(self.problems, kwargs)

    def write(self, run_dir: str | Path) -> None:
        super().write(run_dir)
        write_json(Path(run_dir) / "tasks.json", self.tasks_dict())

    def tasks_dict(self) -> dict:
        def entries(pairs) -> list[dict]:
            return [{"command": words, "problem": problem.to_dict()} for words, problem in pairs]

        return {
            "format": TASKS_FORMAT,
            "settings": self.settings,
            "draw": self.draw,
            "tasks": entries(self.trained),
            "held_out": entries(self.held_out),
        }


def read_tasks(run_dir: str | Path) -> TaskPool:
    """A run folder's ``tasks.json`` as a TaskPool (scenes loaded once each).

    Raises:
        ProblemError: no such file, another format, a field missing, or a scene changed.
    """
    path = Path(run_dir) / "tasks.json"
    data = read_document(path, TASKS_FORMAT, ProblemError, "tasks")
    scenes: dict = {}

    def pairs(key: str) -> list[tuple[str, Problem]]:
        return [
            (
                str(entry["command"]),
                problem_from_dict(entry["problem"], f"{path}: {key}[{i}]", scenes),
            )
            for i, entry in enumerate(data[key])
        ]

    try:
        return TaskPool.of(
            pairs("tasks"), dict(data["settings"]), dict(data["draw"]), pairs("held_out")
        )
    except (KeyError, TypeError, ValueError) as error:
        raise ProblemError(f"{path}: missing or malformed field ({error})") from error


class MultiTaskEnv(gym.Wrapper):
    """One policy's env over many tasks: at each reset a task of ``problems`` (uniformly,
    by this env's seed; ``options={"task": i}`` fixes it) and its reward env, made with
    ``kwargs`` (the reward, the add-ons, the scene env's settings) as a per-command run
    makes it, seeded from this env's generator. A wrapper of that env, swapped at each
    reset, so its steps, ``unwrapped`` (the task's scene env) and reward core are the
    task's. Every task's observation has one space (the add-ons' vectors are of fixed
    size, the view is 7x7): the first task's, checked at each reset. ``info`` gains
    ``task_index``."""

    def __init__(self, problems, kwargs: dict[str, Any]) -> None:
        self.problems = tuple(problems)
        self.kwargs = dict(kwargs)
        self.index = 0
        #: the draws of the tasks and of each task env's seed (a wrapper's np_random is its
        #: env's, which changes with the task)
        self.tasks_rng = np.random.default_rng()
        super().__init__(self.problems[0].reward_env(**self.kwargs))
        self.observation_space = self.env.observation_space
        self.action_space = self.env.action_space

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        if seed is not None:
            self.tasks_rng = np.random.default_rng(seed)
        chosen = (options or {}).get("task")
        if chosen is None:
            chosen = int(self.tasks_rng.integers(len(self.problems)))
        if not 0 <= chosen < len(self.problems):
            raise ValueError(f"task {chosen} is not one of the pool's 0..{len(self.problems) - 1}")
        self.env.close()
        self.index = int(chosen)
        self.env = self.problems[self.index].reward_env(**self.kwargs)
        if _numbers(self.env.observation_space) != _numbers(self.observation_space):
            raise ValueError(
                f"task {self.index} observes {self.env.observation_space}, the pool's first "
                f"{self.observation_space}: a setting of per-task size (observe_subtask?)"
            )
        inner = {k: v for k, v in (options or {}).items() if k != "task"} or None
        obs, info = self.env.reset(seed=int(self.tasks_rng.integers(2**31)), options=inner)
        return obs, {**info, "task_index": self.index}

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        return obs, reward, terminated, truncated, {**info, "task_index": self.index}


def _numbers(space) -> dict:
    """An observation space less its mission (the task's text, which the policy never reads)."""
    return {key: value for key, value in space.spaces.items() if key != "mission"}
