"""``taskdecomp train --any-command``: one policy for every command of a home (or of many)."""

from __future__ import annotations

import argparse
from pathlib import Path

from taskdecomp.cli.common import bounded_int, config_from, output_folder

__all__ = ["ANY_FLAGS", "add_any_command_arguments", "train_any"]

#: the flags that only an any-command run takes (their argparse names)
ANY_FLAGS = (
    "observe",
    "tasks",
    "task_seed",
    "max_objectives",
    "scenes",
    "held_out",
    "held_out_scenes",
)


def add_any_command_arguments(parser: argparse.ArgumentParser) -> None:
    group = parser.add_argument_group("any command (one policy for the tasks drawn for a home)")
    group.add_argument(
        "--any-command",
        action="store_true",
        help="train one policy on commands drawn for the scene (one to three objectives, "
        "orders, constraints), each planned, told its current sub-task; the run's "
        "tasks.json lists them, so evaluation can use others",
    )
    group.add_argument(
        "--observe",
        choices=("way", "task"),
        help="way: the sub-task's kind, its things' kind and colour and the way to its "
        "target (a robot with a map; default); task: the same without the way",
    )
    group.add_argument("--tasks", type=bounded_int(1, 100_000),
                       help="distinct plannable commands to train on (default 100)")  # fmt: skip
    group.add_argument("--task-seed", type=bounded_int(0, 2**31 - 1),
                       help="the seed of the drawn commands (default 1)")  # fmt: skip
    group.add_argument("--max-objectives", type=bounded_int(1, 3),
                       help="the most objectives of a drawn command (default 3)")  # fmt: skip
    group.add_argument(
        "--scenes",
        nargs="+",
        metavar="SCENE",
        help="more homes to draw commands in, beside --scene: bundled names, scene files, or "
        "house:ROOMS:FIRST-LAST for the houses `taskdecomp generate --rooms ROOMS --seed S` "
        "makes (written under RUNS_DIR/houses)",
    )
    group.add_argument("--held-out", type=bounded_int(0, 100_000),
                       help="commands to draw with another seed and keep out of training, "
                       "none of them a trained task (default 20)")  # fmt: skip
    group.add_argument(
        "--held-out-scenes",
        nargs="+",
        metavar="SCENE",
        help="the homes the held-out commands are drawn in (as --scenes; default: the "
        "training homes): homes the policy never saw",
    )


def train_any(args: argparse.Namespace) -> int:
    from taskdecomp.cli.train_commands import print_summary
    from taskdecomp.errors import TaskdecompError
    from taskdecomp.train.anycommand import (
        AnyCommand,
        any_command_config,
        expand_scenes,
        run_name,
        train_any_command,
    )
    from taskdecomp.train.presets import ANY_COMMAND_PRESET
    from taskdecomp.train.trainer import check_run_folder

    if not args.any_command:
        given = next(name for name in ANY_FLAGS if getattr(args, name) is not None)
        raise TaskdecompError(
            f"train: --{given.replace('_', '-')} is a setting of --any-command; add "
            "--any-command or leave it out"
        )
    for name in ("task", "spec", "observe_subtask"):
        if getattr(args, name, None):
            flag = "--" + name.replace("_", "-")
            raise TaskdecompError(
                f"train: --any-command draws its own tasks and observes fixed-size vectors: "
                f"it takes no {flag}; leave {flag} out"
            )
    runs = output_folder(args.runs_dir, "--runs-dir")
    defaults = AnyCommand()
    settings = AnyCommand(
        observe=args.observe or defaults.observe,
        tasks=args.tasks or defaults.tasks,
        task_seed=defaults.task_seed if args.task_seed is None else args.task_seed,
        max_objectives=args.max_objectives or defaults.max_objectives,
        scenes=tuple(expand_scenes(args.scenes or (), Path(runs) / "houses")),
        held_out=defaults.held_out if args.held_out is None else args.held_out,
        held_out_scenes=tuple(
            expand_scenes(args.held_out_scenes or (), Path(runs) / "houses", "--held-out-scenes")
        ),
    ).check()
    args.preset = args.preset or ANY_COMMAND_PRESET
    config = any_command_config(config_from(args), settings)
    run_dir = Path(runs) / run_name(config, settings)
    check_run_folder(config, run_dir, args.resume, args.force)
    print(f"run {run_dir.name} in {run_dir}")
    summary = train_any_command(
        config, settings, run_dir, args.resume, args.force, progress=not args.no_progress
    )
    draw = summary["tasks"]
    held = summary["held_out"]
    print(f"tasks: {draw['kept']} trained on of {draw['drawn']} drawn ({draw['refused']} "
          f"refused, {draw['repeated']} repeated), {held['kept']} held out; listed in "
          f"{run_dir / 'tasks.json'}")  # fmt: skip
    print_summary(summary)
    print("next:")
    print(f"  python bench/any_command.py --run {run_dir}   # held-out commands, greedy, vs verify")
    print(f"  taskdecomp watch {run_dir}   # the policy on the first task drawn")
    return 0
