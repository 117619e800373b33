"""The ``train`` command: one run, its flags one per TrainConfig setting."""

from __future__ import annotations

import argparse
from pathlib import Path

from taskdecomp.cli.any_command import ANY_FLAGS, add_any_command_arguments
from taskdecomp.cli.common import (
    add_config_arguments,
    add_yes_argument,
    bounded_int,
    config_from,
    output_folder,
    read_command,
    working,
)

__all__ = ["add_commands", "print_summary"]


def _cmd_train(args: argparse.Namespace) -> int:
    from taskdecomp.scene import load_scene as check_scene
    from taskdecomp.train.trainer import check_run_folder, train

    if args.any_command or any(getattr(args, name) is not None for name in ANY_FLAGS):
        from taskdecomp.cli.any_command import train_any

        return train_any(args)
    config = config_from(args)
    scene = check_scene(config.scene)
    if config.task is not None:
        reading = read_command(scene, config.task, args.yes)
        if reading.corrections:
            config = config.replace(task=reading.corrected).check()
    from taskdecomp.problem import resolve

    run_dir = output_folder(args.runs_dir, "--runs-dir") / config.run_name
    check_run_folder(config, run_dir, args.resume, args.force)  # before the task's work
    print(f"run {config.run_name} in {run_dir}")
    with working("resolving the task (its plan, sub-tasks and verify's optimum)"):
        problem = resolve(config)
    for note in problem.notes:
        print(note)
    summary = train(
        config,
        run_dir,
        resume=args.resume,
        force=args.force,
        progress=not args.no_progress,
        problem=problem,
    )
    print_summary(summary)
    runs = args.runs_dir
    print("next:")
    print(f"  taskdecomp report {runs} --out {runs}/report   # the table, the plots, a GIF")
    print(f"  tensorboard --logdir {runs}   # return, success and greedy checks per update")
    print(f"  taskdecomp watch {run_dir}   # the trained policy: a window, a GIF or --ascii")
    return 0


def _cmd_watch(args: argparse.Namespace) -> int:
    from taskdecomp.errors import TaskdecompError

    run_dir = Path(args.run_dir)
    if not (run_dir / "model.zip").is_file():
        raise TaskdecompError(
            f"{run_dir}: no model.zip; give the folder of a finished run "
            "(`taskdecomp train` prints it)"
        )
    from taskdecomp.experiments.watch import watch

    mode = "ascii" if args.ascii else "gif" if args.out else "auto"
    print(watch(run_dir, mode, Path(args.out) if args.out else None, args.seed, args.episodes,
                args.delay))  # fmt: skip
    return 0


def print_summary(summary: dict) -> None:
    solved = summary["frames_to_solve"]
    print(f"{summary['run']}: frames to solve {solved if solved is not None else 'never'} "
          f"({summary['frames']} frames, {summary['seconds']} s)")  # fmt: skip
    evaluation = summary.get("evaluation")
    if summary.get("kept") == "best check":
        print(f"  the run's policy (model.zip) is its best greedy check, update "
              f"{summary['best']['update']}; the last update's is last_model.zip")  # fmt: skip
    elif summary.get("kept") == "last update":
        print("  no greedy check succeeded from any start: the run's policy (model.zip) is "
              "the last update's")  # fmt: skip
    if evaluation:
        for mode in ("greedy", "sampled"):
            e = evaluation[mode]
            length, ratio = e["mean_length"], e["length_over_optimum"]
            print(
                f"  {mode} evaluation: success {e['success_rate']:.2f}, mean length "
                f"{'-' if length is None else f'{length:.1f}'}, length / optimum "
                f"{'-' if ratio is None else f'{ratio:.2f}'}"
            )


def seconds(text: str) -> float:
    """An argparse type: seconds from 0 to 10."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number of seconds, got {text!r}") from None
    if not 0 <= value <= 10:
        raise argparse.ArgumentTypeError(f"must be from 0 to 10 seconds, got {text}")
    return value


def add_commands(commands) -> None:
    train = commands.add_parser("train", help="train PPO + LSTM on a reward env (Table A2)")
    from taskdecomp.train.presets import ALIASES, ANY_COMMAND_PRESET, DEFAULT_PRESET, PRESETS

    train.add_argument(
        "--preset",
        choices=(*PRESETS, *ALIASES),
        help="the settings the flags go over (the defaults shown are "
        + f"{DEFAULT_PRESET}'s): "
        + "; ".join(f"{name}: {preset.text}" for name, preset in PRESETS.items())
        + "; "
        + "; ".join(f"{alias}: {name}" for alias, name in ALIASES.items())
        + f" (default {DEFAULT_PRESET}; with --any-command, {ANY_COMMAND_PRESET})",
    )
    add_config_arguments(train)
    train.add_argument(
        "--runs-dir", default="runs", help="runs go in RUNS_DIR/scene__variant__seedN__hash"
    )
    train.add_argument(
        "--resume", action="store_true", help="continue a killed run from its checkpoint"
    )
    train.add_argument(
        "--force", action="store_true", help="delete an existing run and start again"
    )
    train.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_yes_argument(train)
    add_any_command_arguments(train)
    train.set_defaults(run=_cmd_train)

    watch = commands.add_parser(
        "watch", help="play a trained policy: a window, else a GIF; --ascii in the terminal"
    )
    watch.add_argument("run_dir", metavar="RUN", help="a run's folder (runs/scene__variant__...)")
    watch.add_argument("--ascii", action="store_true", help="replay it as text in the terminal")
    watch.add_argument("--out", help="write the GIF here (default RUN/watch.gif without a display)")
    watch.add_argument("--seed", type=bounded_int(0, 2**31 - 1), default=10_000,
                       help="the first episode's seed (default 10000)")  # fmt: skip
    watch.add_argument("--episodes", type=bounded_int(1, 100), default=1, help="episodes to play")
    watch.add_argument("--delay", type=seconds, default=0.15,
                       help="seconds between steps (window and --ascii)")  # fmt: skip
    watch.set_defaults(run=_cmd_watch)
