"""One policy for every command of a home: a short any-command training run, then its greedy
episodes on the commands it trained on and on the held-out ones, beside verify's optimum.

Across homes: ``--scenes`` adds training homes, ``--held-out-scenes`` draws the held-out
commands in homes never trained on.

Per observation level (``way``: the sub-task, its things and the way to its target;
``task``: the same without the way), one run of ``taskdecomp train --any-command`` on the
home (default: the houses study's four-room house), its pool of planned commands and the
held-out ones drawn with another seed (tasks.json); then, with no further frames, the greedy
episode of every command from every start direction, cut at 3x verify's optimum: success,
success within 1.2x, and the mean and longest length over the optimum of the successes.
Prints the frames and the seconds of the training beside them. A run folder given with
``--run`` is evaluated as it is (no training).

    python bench/any_command.py [--frames 100352] [--observe way task] [--tasks 60]
    python bench/any_command.py --scene house:4:1 --scenes house:4:2-20 \
        --held-out-scenes house:4:21-25
    python bench/any_command.py --run RUN_DIR
    python bench/any_command.py --curve OUT.png RUN_DIR [RUN_DIR ...]   # the training curves
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import torch

from taskdecomp.train.anycommand import (
    AnyCommand,
    any_command_config,
    evaluate_commands,
    expand_scenes,
    read_tasks,
    train_any_command,
)
from taskdecomp.train.presets import ANY_COMMAND_PRESET, preset_config

ROOT = Path(__file__).parents[1]
SCENE = ROOT / "docs" / "results" / "houses" / "scenes" / "house4.yaml"


def line(name: str, result: dict) -> str:
    def share(value) -> str:
        return "-" if value is None else f"{value:.0%}"

    def ratio(value) -> str:
        return "-" if value is None else f"{value:.2f}x"

    return (f"  {name:<10} {result['commands']:>8} {result['episodes']:>8} "
            f"{share(result['success_rate']):>8} {share(result['within_rate']):>11} "
            f"{ratio(result['length_over_optimum']):>9} "
            f"{ratio(result['longest_over_optimum']):>8}")  # fmt: skip


def report(run_dir: Path, trained_sample: int) -> dict:
    pool = read_tasks(run_dir)
    summary = json.loads((run_dir / "summary.json").read_text())
    print(f"run {run_dir.name}: {summary['frames']} frames, {summary['seconds']} s of training "
          f"({summary['frames'] / max(summary['seconds'], 1e-9):.0f} frames/s), final "
          f"rollout success {summary['final_success_rate']}")  # fmt: skip
    drawn = pool.draw["trained"]["drawn"], pool.draw["held_out"]["drawn"]
    print(f"  tasks: {len(pool.problems)} trained on, {len(pool.held_out)} held out "
          f"(drawn: {drawn[0]} and {drawn[1]})")  # fmt: skip
    print(f"  {'commands':<10} {'count':>8} {'episodes':>8} {'success':>8} "
          f"{'within 1.2x':>11} {'mean len':>9} {'longest':>8}   (greedy, over verify's "
          "optimum, no further frames)")  # fmt: skip
    results = {
        "trained": evaluate_commands(run_dir, pool.trained[:trained_sample]),
        "held out": evaluate_commands(run_dir, pool.held_out),
    }
    for name, result in results.items():
        print(line(name, result))
    return results


def curves(out: Path, runs: list[Path]) -> None:
    """The training of each run from its log.csv: the share of the episodes ending in an
    update that carry out their command, and their mean length, against frames."""
    from taskdecomp.experiments.figures import (
        label_bottom,
        legend_below,
        line_style,
        panel_grid,
        save,
        style_axis,
    )
    from taskdecomp.train.metrics import read_log

    figure, (success, length) = panel_grid(2, row_height=2.6)
    handles, labels = [], []
    for index, run in enumerate(runs):
        rows = [r for r in read_log(run / "log.csv") if r["success_rate"] is not None]
        frames = [r["frames"] / 1000 for r in rows]
        settings = json.loads((run / "anycommand.json").read_text())
        config = json.loads((run / "config.json").read_text())
        level, count = settings["any_command"]["observe"], len(read_tasks(run).problems)
        label = f"{level} level, {count} commands, {config['frames'] / 1e6:.2f}M frames"
        style = line_style(index)
        for axis, column in ((success, "success_rate"), (length, "length_mean")):
            values = [r[column] for r in rows]
            axis.plot(frames, values, lw=0.6, alpha=0.25, color=style["color"])
            (handle,) = axis.plot(frames, _rolling(values), lw=1.4, **style)
        handles.append(handle)
        labels.append(label)
    style_axis(success, "rollouts that carry out their command (faint: per update)", 2)
    style_axis(length, "mean episode length, steps (faint: per update)", 2)
    success.set_ylim(-0.04, 1.04)
    label_bottom([success, length], 2, "frames (thousands)")
    legend_below(figure, handles, labels)
    save(figure, out)
    print(f"curves: {out}")


def _rolling(values: list[float], share: float = 0.05) -> list[float]:
    """The mean of each value and those before it over ``share`` of the series."""
    window = max(1, int(len(values) * share))
    total, out = 0.0, []
    for i, value in enumerate(values):
        total += value - (values[i - window] if i >= window else 0.0)
        out.append(total / min(i + 1, window))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, help="evaluate this run folder, train nothing")
    parser.add_argument("--curve", nargs="+", type=Path, metavar=("OUT", "RUN"),
                        help="draw the training curves of the run folders to OUT")  # fmt: skip
    parser.add_argument("--scene", default=str(SCENE))
    parser.add_argument(
        "--scenes",
        nargs="+",
        default=[],
        help="more training homes (as train --scenes: house:ROOMS:A-B too)",
    )
    parser.add_argument(
        "--held-out-scenes",
        nargs="+",
        default=[],
        help="homes the held-out commands are drawn in (default: the training's)",
    )
    parser.add_argument("--observe", nargs="+", default=["way", "task"], choices=["way", "task"])
    parser.add_argument("--frames", type=int, default=49 * 2048)
    parser.add_argument("--tasks", type=int, default=60)
    parser.add_argument("--held-out", type=int, default=20)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--runs-dir", type=Path, help="keep the runs here (default: a temporary)")
    parser.add_argument("--trained-sample", type=int, default=20,
                        help="the trained commands evaluated (the pool's first N)")  # fmt: skip
    args = parser.parse_args()
    torch.set_num_threads(1)  # a greedy episode's forward passes: more threads only wait
    if args.curve is not None:
        if len(args.curve) < 2:
            parser.error("--curve takes the picture's path, then one run folder or more")
        curves(args.curve[0], args.curve[1:])
        return
    if args.run is not None:
        report(args.run, args.trained_sample)
        return
    with tempfile.TemporaryDirectory() as temporary:
        runs = args.runs_dir or Path(temporary)
        print(f"any-command training on {Path(args.scene).name}: preset {ANY_COMMAND_PRESET}, "
              f"{args.frames} frames, {args.tasks} tasks and {args.held_out} held out, seed "
              f"{args.seed}")  # fmt: skip
        (scene,) = expand_scenes([args.scene], runs / "houses")
        scenes = expand_scenes(args.scenes, runs / "houses")
        unseen = expand_scenes(args.held_out_scenes, runs / "houses")
        for level in args.observe:
            settings = AnyCommand(
                observe=level,
                tasks=args.tasks,
                held_out=args.held_out,
                scenes=tuple(scenes),
                held_out_scenes=tuple(unseen),
            )
            config = any_command_config(
                preset_config(ANY_COMMAND_PRESET, scene=scene, seed=args.seed,
                              frames=args.frames),
                settings,
            )  # fmt: skip
            run_dir = runs / f"{level}-seed{args.seed}"
            started = time.perf_counter()
            train_any_command(config, settings, run_dir, progress=False)
            print(f"observe {level}: {time.perf_counter() - started:.0f} s in all (drawing and "
                  "planning the tasks included)")  # fmt: skip
            report(run_dir, args.trained_sample)


if __name__ == "__main__":
    main()
