"""Train once per home, then carry out any command: one policy for the sub-tasks of every
task drawn for a home (or for many homes), told its current sub-task.

Holds (from its modules):
    AnyCommand, OBSERVE -- an any-command run's settings, its observation levels (``way``:
        the sub-task's kind, its things' identity and the way to its target; ``task``: the
        same without the way).
    train_any_command -- ``taskdecomp train --any-command``: draw and plan a pool of tasks,
        train one policy on them (a training run's folder with tasks.json).
    env_for -- ``env_for(run_dir, scene, subtasks, task, spec) -> gym.Env``: the env of a
        run's policy for one planned task, as training made it (for the closed-loop
        executor); load_policy -- the run's policy.
    TaskPool, MultiTaskEnv, read_tasks -- the pool, its env, a run's tasks.json.
    draw_command, draw_problems, task_key -- the task sampler.
    evaluate_commands -- greedy success and length over verify's optimum on commands.
"""

from taskdecomp.train.anycommand.evaluate import evaluate_commands
from taskdecomp.train.anycommand.pool import MultiTaskEnv, TaskPool, read_tasks
from taskdecomp.train.anycommand.run import (
    OBSERVE,
    AnyCommand,
    any_command_config,
    build_pool,
    env_for,
    expand_scenes,
    load_policy,
    run_name,
    train_any_command,
)
from taskdecomp.train.anycommand.sampler import draw_command, draw_problems, task_key

__all__ = [
    "OBSERVE",
    "AnyCommand",
    "MultiTaskEnv",
    "TaskPool",
    "any_command_config",
    "build_pool",
    "draw_command",
    "draw_problems",
    "env_for",
    "evaluate_commands",
    "expand_scenes",
    "load_policy",
    "read_tasks",
    "run_name",
    "task_key",
    "train_any_command",
]
