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
stderr naming the place at fault, exit status 2, and no file written. Any other exception is
a bug of taskdecomp's: one line saying so, exit status 1 (``--debug`` prints the traceback),
but for an operating-system error (a full or read-only disk: exit 2, as a bad input); an
interrupt (Ctrl-C) exits 130.
"""

from __future__ import annotations

import argparse
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path

from taskdecomp.cli import experiment_commands, scene_commands, task_commands, train_commands
from taskdecomp.errors import TaskdecompError

__all__ = ["build_parser", "main"]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="taskdecomp",
        description="Turn a command to a home robot into sub-tasks and dense rewards.",
    )
    parser.add_argument(
        "--debug", action="store_true", help="print the traceback of an unexpected error"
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
    except OSError as error:  # the disk, not the input: full, read-only, gone
        print(f"taskdecomp: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("taskdecomp: interrupted", file=sys.stderr)
        return 130
    except Exception as error:  # a bug: say so in one line, keep the traceback for --debug
        if args.debug:
            traceback.print_exc()
        where = traceback.extract_tb(error.__traceback__)[-1]
        print(
            f"taskdecomp: internal error (a bug, please report it): {type(error).__name__}: "
            f"{error} (at {Path(where.filename).name}:{where.lineno}; --debug for the traceback)",
            file=sys.stderr,
        )
        return 1
