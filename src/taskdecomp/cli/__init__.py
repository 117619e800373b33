"""The ``taskdecomp`` command line.

Commands:
    scenes [PATH ...]             list the bundled scenes (and any scene files given)
    show SCENE_OR_PATH --out PNG  render a scene as it starts
    task SCENE [TEXT]             choose a task: a menu, flags, or free text
    plan SCENE [TEXT]             plan it on the TextWorld game: plan, sub-tasks, timings
    play SCENE [TEXT]             play the TextWorld game of the scene as text
    verify SCENE [TEXT]           check A1-A4, Theorem 1 and the abstraction; the optimum
    train --scene S --reward R    train PPO + LSTM on a reward env (Table A2)
    experiment [--grid FILE]      run a grid of runs (any setting swept), and report
    report RUNS_DIR --out DIR     rebuild the table, plots and report from run logs
    demo                          the paper's running example end to end (about ten minutes)
    reproduce [--only GROUP]      the bundled grid files: the paper's protocol, the shield
                                  study, ours and the never-stopped runs

One module per command family (scene_commands, task_commands, train_commands,
experiment_commands); this one assembles the parser. Every bad input ends in one line on
stderr naming the place at fault, exit status 2, and no file written.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from taskdecomp.cli import experiment_commands, scene_commands, task_commands, train_commands
from taskdecomp.errors import TaskdecompError

__all__ = ["build_parser", "main"]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="taskdecomp",
        description="Turn a command to a home robot into sub-tasks and dense rewards.",
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for family in (scene_commands, task_commands, train_commands, experiment_commands):
        family.add_commands(commands)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except TaskdecompError as error:
        print(f"taskdecomp: error: {error}", file=sys.stderr)
        return 2
