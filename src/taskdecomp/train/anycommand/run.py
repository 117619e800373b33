"""An any-command run: one policy trained on the tasks drawn for one home or many, and the env
of one planned task for it.

Holds:
    AnyCommand -- the run's any-command settings: the observation level, the pool's size and
        seed, the most objectives of a command, the scenes (more than the config's one).
    OBSERVE -- the observation levels: ``way`` (the sub-task's kind, its things' identity and
        the way to its target: a robot with a map) and ``task`` (the same without the way:
        the egocentric view and the sub-task alone).
    any_command_config -- a TrainConfig with the settings an any-command run takes over it.
    run_name -- the run's folder name: scene-any<level>__label__seedN__hash, the hash over
        the config's identity and the any-command settings.
    build_pool -- the run's TaskPool: read from its tasks.json when resuming, else drawn.
    train_any_command -- draw (or read) the pool and train on it (taskdecomp.train.trainer's
        train: the same run folder, checkpoints, --resume, model.zip).
    env_for -- the env of a run's policy for one planned task in one scene.
    load_policy -- the run's policy, to act in that env.
    expand_scenes -- scene names, paths and generated houses (``house:ROOMS:FIRST-LAST``).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

import gymnasium as gym

from taskdecomp.files import safe_slug
from taskdecomp.train.anycommand.pool import TaskPool, read_tasks
from taskdecomp.train.anycommand.sampler import draw_problems, task_key
from taskdecomp.train.config import ConfigError, TrainConfig
from taskdecomp.train.run_names import MAX_RUN_NAME, label_parts

__all__ = [
    "OBSERVE",
    "AnyCommand",
    "any_command_config",
    "build_pool",
    "env_for",
    "expand_scenes",
    "load_policy",
    "run_name",
    "train_any_command",
]

#: level -> the observation add-ons it turns on (and off)
OBSERVE = {
    "way": {"observe_kind": True, "observe_identity": True, "observe_route": True,
            "route_drops": True},
    "task": {"observe_kind": True, "observe_identity": True, "observe_route": False,
             "route_drops": False},
}  # fmt: skip
#: settings an any-command run cannot take: a task of its own, or a per-task observation size
EXCLUSIVE = ("task", "spec", "observe_subtask")
ANYCOMMAND_FORMAT = "taskdecomp-anycommand/1"


@dataclass(frozen=True)
class AnyCommand:
    """What an any-command run draws its tasks from and what its policy observes."""

    observe: str = "way"
    #: distinct plannable tasks in the pool
    tasks: int = 100
    #: the seed of the draws (the held-out commands are drawn with other seeds)
    task_seed: int = 1
    max_objectives: int = 3
    #: the scenes drawn over, the config's first; empty: the config's alone
    scenes: tuple[str, ...] = ()
    #: distinct plannable tasks held out: drawn with another seed, none of the pool's
    held_out: int = 20
    #: the homes the held-out commands are drawn in; empty: the training scenes
    held_out_scenes: tuple[str, ...] = ()

    def check(self) -> AnyCommand:
        if self.observe not in OBSERVE:
            raise ConfigError(
                f"--observe must be one of {', '.join(OBSERVE)}, got {self.observe!r}"
            )
        if not 1 <= self.tasks <= 100_000:
            raise ConfigError(f"--tasks must be 1 to 100000, got {self.tasks}")
        if not 1 <= self.max_objectives <= 3:
            raise ConfigError(f"--max-objectives must be 1 to 3, got {self.max_objectives}")
        if not 0 <= self.held_out <= 100_000:
            raise ConfigError(f"--held-out must be 0 to 100000, got {self.held_out}")
        return self

    def scenes_of(self, config: TrainConfig) -> list[str]:
        return list(dict.fromkeys([config.scene, *self.scenes]))

    def to_dict(self) -> dict:
        data = dataclasses.asdict(self)
        return {**data, "scenes": list(self.scenes), "held_out_scenes": list(self.held_out_scenes)}


def any_command_config(config: TrainConfig, settings: AnyCommand) -> TrainConfig:
    """``config`` with the observation of ``settings.observe`` and no greedy checks of one
    task (the pool is the run's measure: ``bench/any_command.py`` evaluates held-out
    commands); ConfigError for a setting an any-command run cannot take."""
    for name in EXCLUSIVE:
        if getattr(config, name):
            flag = "--" + name.replace("_", "-")
            raise ConfigError(
                f"--any-command draws its own tasks and observes fixed-size vectors: it takes "
                f"no {flag}; leave {flag} out"
            )
    values = {**config.overrides(), **OBSERVE[settings.observe]}
    values.update(eval_interval=0, eval_episodes=0)
    return TrainConfig(preset=config.preset, **values).check()


def _identity(config: TrainConfig, settings: AnyCommand) -> dict:
    from taskdecomp.scene.loader import scene_text

    scenes = {
        ref: hashlib.sha256(scene_text(ref).encode()).hexdigest()
        for ref in dict.fromkeys([*settings.scenes_of(config), *settings.held_out_scenes])
    }
    return {"config": config.identity(), "any_command": settings.to_dict(), "scenes": scenes}


def run_name(config: TrainConfig, settings: AnyCommand) -> str:
    """scene-any<level>__label__seedN__hash in MAX_RUN_NAME characters, the label's last
    parts left out where it is too long (the hash tells the runs apart)."""
    digest = hashlib.sha256(
        json.dumps(_identity(config, settings), sort_keys=True).encode()
    ).hexdigest()[:8]
    tail = f"__seed{config.seed}__{digest}"
    own = {*OBSERVE[settings.observe], "eval_interval", "eval_episodes", "keep_best"}
    overrides = {k: v for k, v in config.overrides().items() if k not in own}
    head = f"{safe_slug(config.scene_label)}-any{settings.observe}__"
    parts = label_parts(config.preset, overrides)
    while len(parts) > 1 and len(head + "-".join(parts)) > MAX_RUN_NAME - len(tail):
        parts.pop()
    return (head + "-".join(parts))[: MAX_RUN_NAME - len(tail)].rstrip("-_") + tail


def build_pool(
    config: TrainConfig, settings: AnyCommand, run_dir: Path | None = None, progress: bool = True
) -> TaskPool:
    """The pool of a run: its tasks.json when ``run_dir`` holds one drawn with these
    settings (a resumed run), else ``settings.tasks`` commands drawn and planned now, and
    ``settings.held_out`` more, drawn with the seed ``held-out/<task_seed>`` in the held-out
    scenes (the training scenes without them), none of them a task of the pool."""
    if run_dir is not None and (Path(run_dir) / "tasks.json").is_file():
        pool = read_tasks(run_dir)
        if pool.settings == settings.to_dict():
            return pool
    draw = draw_problems(
        config,
        settings.scenes_of(config),
        settings.tasks,
        settings.task_seed,
        settings.max_objectives,
        progress="drawing and planning the tasks" if progress else None,
    )
    held = draw_problems(
        config,
        list(settings.held_out_scenes) or settings.scenes_of(config),
        settings.held_out,
        f"held-out/{settings.task_seed}",
        settings.max_objectives,
        exclude={task_key(problem) for _, problem in draw.tasks},
        progress="drawing and planning the held-out tasks" if progress else None,
    )
    return TaskPool.of(
        draw.tasks,
        settings.to_dict(),
        {"trained": draw.summary(), "held_out": held.summary()},
        held.tasks,
    )


def train_any_command(
    config: TrainConfig,
    settings: AnyCommand,
    run_dir: str | Path,
    resume: bool = False,
    force: bool = False,
    progress: bool = True,
    pool: TaskPool | None = None,
) -> dict:
    """Train one policy on the pool of ``settings`` (drawn unless given); the run folder is
    a training run's (:func:`taskdecomp.train.trainer.train`) with tasks.json and
    anycommand.json beside its config.json. ``config`` is taken as
    :func:`any_command_config` gives it."""
    from taskdecomp.files import write_json
    from taskdecomp.train.trainer import RunError, train

    config = any_command_config(config, settings.check())
    run_dir = Path(run_dir)
    identity = {"format": ANYCOMMAND_FORMAT, **_identity(config, settings)}
    stored = run_dir / "anycommand.json"
    if resume and stored.is_file() and json.loads(stored.read_text()) != identity:
        raise RunError(f"{run_dir}: its anycommand.json differs from these any-command settings")
    pool = pool if pool is not None else build_pool(config, settings, run_dir, progress)
    summary = train(config, run_dir, resume=resume, force=force, progress=progress, problem=pool)
    write_json(stored, identity)
    summary["run"] = run_dir.name
    summary["tasks"] = pool.draw["trained"]
    summary["held_out"] = pool.draw["held_out"]
    write_json(run_dir / "summary.json", summary)
    return summary


def env_for(
    run_dir: str | Path,
    scene,
    subtasks,
    task=None,
    spec=None,
    **env_kwargs,
) -> gym.Env:
    """The env a run's policy acts in for one planned task: ``scene`` (a Scene, a bundled
    name or a path), ``subtasks`` (the plan's SubTasks, or a Plan), ``task`` (a Task or words) and
    ``spec`` (a TaskSpec or a formula; None: the task's, or the scene's default), with
    the run's reward, shield, add-ons and observation, as training made each episode's
    env (``Monitor(PolicyObservation(reward env))``); ``env_kwargs`` go to the scene env
    (``max_steps``, ``render_mode``). Load the policy with
    :func:`load_policy` and act with ``model.predict(obs,
    state, episode_start, deterministic=True)``. Works for any run folder (a per-command
    run's too); the sub-tasks are the env's for good: a re-plan makes a new env.

    Example (``run_dir`` a run trained with ``--any-command``, ``plan`` a :class:`Plan`)::

        env = env_for(run_dir, "medium", plan.subtasks, task="put the apple on the table")
        obs, info = env.reset(seed=1)  # info["subtask"]: the first sub-task's text
    """
    from taskdecomp.ltl import resolve_task
    from taskdecomp.scene import Scene, load_scene
    from taskdecomp.train.config import read_run_config
    from taskdecomp.train.envs import plan_env

    config = read_run_config(run_dir)
    loaded = scene if isinstance(scene, Scene) else load_scene(scene)
    task, spec = resolve_task(loaded, task, spec)
    subtasks = getattr(subtasks, "subtasks", subtasks)  # a Plan: its sub-tasks
    return plan_env(config, loaded, task, subtasks, spec, **env_kwargs)


def load_policy(run_dir: str | Path):
    """A run's policy (its ``model.zip``, on the CPU): SB3's model, whose ``predict(obs,
    state, episode_start, deterministic=True)`` acts in :func:`env_for`'s env."""
    from taskdecomp.train.trainer import load_model

    return load_model(run_dir)[1]


def expand_scenes(items, houses_dir: Path, flag: str = "--scenes") -> list[str]:
    """Scene references of ``items``: a bundled name or a path as it is, ``house:R:A-B`` the
    houses ``taskdecomp generate --rooms R --seed S`` writes for S from A to B (its other
    defaults), written once under ``houses_dir``; ``flag`` names the items in an error."""
    from taskdecomp.scene.generate import generate_house

    refs: list[str] = []
    for item in items:
        if not item.startswith("house:"):
            refs.append(item)
            continue
        try:
            _, rooms, seeds = item.split(":")
            first, _, last = seeds.partition("-")
            numbers = range(int(first), int(last or first) + 1)
            count = int(rooms)
        except ValueError:
            raise ConfigError(
                f"{flag}: '{item}' is not house:ROOMS:FIRST-LAST (e.g. house:4:1-20)"
            ) from None
        houses_dir.mkdir(parents=True, exist_ok=True)
        for seed in numbers:
            path = houses_dir / f"house-r{count}-s{seed}.yaml"
            text = generate_house(count, movables=3, locked=1, seed=seed)
            if not path.is_file() or path.read_text() != text:
                path.write_text(text)
            refs.append(str(path))
    return refs
