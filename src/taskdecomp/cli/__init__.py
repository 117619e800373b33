"""The ``taskdecomp`` command line.

Commands:
    scenes [PATH ...]             list the bundled scenes (and any scene files given)
    show SCENE_OR_PATH --out PNG  render a scene as it starts
    task SCENE [TEXT]             choose a task: a menu, flags, or free text
    plan SCENE [TEXT]             plan it on the TextWorld game: plan, sub-tasks, timings
    play SCENE [TEXT]             play the TextWorld game of the scene as text
    verify SCENE [TEXT]           check A1-A4, Theorem 1 and the abstraction; the optimum
    train --scene S --reward R    train PPO + LSTM on a reward env (Table A2)
    watch RUN [--ascii]           play a trained policy: a window, a GIF, or text
    experiment [--grid FILE]      run a grid of runs (any setting swept), and report
    report RUNS_DIR --out DIR     rebuild the table, plots and report from run logs
    demo                          the paper's running example end to end (about ten minutes)
    reproduce [--only GROUP]      the bundled grid files: the paper's protocol, the shield
                                  study, ours and the never-stopped runs
    serve [--port N] [--host H]   the web page: draw the home, type the command, see the
                                  plan, train and watch (the web extra)

One module per command family (scene_commands, task_commands, train_commands,
experiment_commands); this one assembles the parser. Every bad input ends in one line on
stderr naming the place at fault, exit status 2, and no file written. Any other exception is
a bug of taskdecomp's: one line saying so, exit status 1 (``--debug`` prints the traceback),
but for an operating-system error (a full or read-only disk: exit 2, as a bad input); an
interrupt (Ctrl-C) exits 130. A reader of the output that stops reading (``| head``) ends the
command quietly with 141, as Unix tools do; a closed standard stream reads as /dev/null.
"""

from __future__ import annotations

import argparse
import os
import select
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path

from taskdecomp import __version__
from taskdecomp.cli import (
    experiment_commands,
    run_commands,
    scene_commands,
    serve_commands,
    task_commands,
    train_commands,
)
from taskdecomp.errors import TaskdecompError
from taskdecomp.inputs import clip_echoes

__all__ = ["build_parser", "main"]


class _Parser(argparse.ArgumentParser):
    """argparse's parser, but a bad flag is one line on stderr (its usage is under --help)."""

    def error(self, message: str):
        message = clip_echoes(message) + _renamed_flags(message)
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def _renamed_flags(message: str) -> str:
    """'; --procs is now --n-envs' for each flag of an earlier setting's name in argparse's
    message of unrecognized arguments (a config.json or grid file of those names still
    loads; the command line takes the names now)."""
    if "unrecognized arguments" not in message:
        return ""
    from taskdecomp.train.settings import RENAMED, flag_of

    words = {w.split("=")[0] for w in message.split("unrecognized arguments:", 1)[1].split()}
    return "".join(
        f"; {flag_of(first)} is now {flag_of(now)}"
        for first, now in RENAMED.items()
        if flag_of(first) in words
    )


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="taskdecomp",
        description="Turn a command to a home robot into sub-tasks and dense rewards.",
    )
    parser.add_argument(
        "--debug", action="store_true", help="print the traceback of an unexpected error"
    )
    parser.add_argument("--version", action="version", version=f"taskdecomp {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for family in (scene_commands, task_commands, train_commands, run_commands,
                   experiment_commands, serve_commands):  # fmt: skip
        family.add_commands(commands)
    return parser


def _refuse_empty_flags(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """A flag given as '' (``--runs-dir ''``, an unset variable) is refused: an empty path
    would mean the current folder, an empty name nothing."""
    commands = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    command = commands.choices[args.command]
    for action in command._actions:
        value = getattr(args, action.dest, None) if action.option_strings else None
        if action.nargs == "?" and value == action.const:
            continue  # the flag given without a value: its own meaning ('show --plan')
        values = value if isinstance(value, list) else [value]
        if any(isinstance(v, str) and not v.strip() for v in values):
            command.error(f"argument {action.option_strings[-1]}: is empty; give a value")


def _closed_streams_read_as_null() -> None:
    """A standard stream the shell closed (``>&-``) reads and writes as /dev/null, as it
    would for a C program's writes, instead of failing where a library first touches it."""
    for name, mode in (("stdin", "r"), ("stdout", "w"), ("stderr", "w")):
        if getattr(sys, name) is None:
            setattr(sys, name, open(os.devnull, mode))  # noqa: SIM115 - kept for the process


def _stdout_gone() -> bool:
    """Whether standard output's reader went away (``taskdecomp scenes | head -c 20``)."""
    try:
        poller = select.poll()
        poller.register(sys.stdout.fileno(), select.POLLOUT)
        return any(events & select.POLLERR for _, events in poller.poll(0))
    except (OSError, ValueError, AttributeError):  # not a file, or no poll on this system
        return False


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    _closed_streams_read_as_null()
    parser = build_parser()
    args = parser.parse_args(argv)
    _refuse_empty_flags(parser, args)
    try:
        return args.run(args)
    except BrokenPipeError as error:
        if not _stdout_gone():
            print(f"taskdecomp: error: {error}", file=sys.stderr)
            return 2
        # as Unix tools do when their reader stops reading: quietly, 128 + SIGPIPE
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except TaskdecompError as error:
        print(f"taskdecomp: error: {clip_echoes(str(error))}", file=sys.stderr)
        return 2
    except OSError as error:  # the disk, not the input: full, read-only, gone
        from taskdecomp.cachefile import describe_os_error

        print(f"taskdecomp: error: {describe_os_error(error)}", file=sys.stderr)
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
