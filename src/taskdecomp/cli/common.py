"""What the command families share: the task arguments, output paths, config flags.

Holds:
    add_task_arguments, tasks_from -- SCENE [TEXT] or --object/--support/--room -> tasks.
    read_command -- a command in words -> its Reading, printed, near misses confirmed.
    add_config_arguments, config_from -- one flag per TrainConfig setting, and back.
    add_backend_arguments -- where a grid's runs go (local workers or Ray).
    bounded_int, bounded_float, SEED -- argparse types for numbers in a range.
    output_file, output_folder, reads_of -- output paths checked before any work starts.
    working -- a step's progress on stderr once it takes a while.
"""

from __future__ import annotations

import argparse
import contextlib
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the command modules import what they use when they run (`--help` is fast)
    from taskdecomp.scene import Scene

__all__ = [
    "SEED",
    "add_backend_arguments",
    "bounded_float",
    "bounded_int",
    "output_file",
    "output_folder",
    "add_config_arguments",
    "add_task_arguments",
    "add_yes_argument",
    "read_command",
    "reads_of",
    "config_from",
    "tasks_from",
]


def add_task_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scene", metavar="SCENE_OR_PATH", help="a bundled scene or a YAML file")
    parser.add_argument(
        "text", nargs="?", help='the task in words, e.g. "put the apple on the table"'
    )
    parser.add_argument("--object", help="the movable object to place")
    parser.add_argument("--support", help="the support (or container) it goes on (in)")
    parser.add_argument("--room", help="the room of the support (default: where it stands)")
    add_yes_argument(parser)


def add_spec_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--spec",
        metavar="LTLF",
        help='a task with time, e.g. "F(on(key, table) & F on(apple, table))" (instead of a '
        "task): F eventually, G always, U until, R release, ! & | ->; on, in, open, closed, "
        "holding, at",
    )


def spec_from(args: argparse.Namespace, scene: Scene):
    """The TaskSpec of ``--spec`` or of words with order or constraints (None: a plain task);
    ``--spec`` refused beside a task."""
    text = getattr(args, "spec", None)
    if text is None:
        if args.text is None:
            if args.object is None and args.support is None:
                from taskdecomp.ltl import scene_spec, spec_of_tasks
                from taskdecomp.task import default_tasks

                if scene.spec is not None:
                    return scene_spec(scene)  # the scene file's default
                if len(scene.objectives) > 1:  # its objectives together, one final state
                    return spec_of_tasks(scene, default_tasks(scene))
            return None
        args.reading = read_command(scene, args.text, args.yes)
        if not args.reading.spec_text:
            return None
        from taskdecomp.ltl import make_spec

        return make_spec(scene, args.reading.spec_text)
    from taskdecomp.ltl import make_spec
    from taskdecomp.task.model import TaskError

    if args.text is not None or args.object is not None:
        raise TaskError("give a task (words or --object) or a spec (--spec), not both")
    return make_spec(scene, text)


def add_yes_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--yes",
        action="store_true",
        help="accept the suggested words for near misses in the task's words (else asked on "
        "a terminal, refused otherwise)",
    )


def read_command(scene: Scene, text: str, yes: bool):
    """The Reading of a command in words, printed: near misses accepted with ``yes``, asked
    on a terminal, refused otherwise."""
    from taskdecomp.task import parse_command

    def ask(written: str, meant: str) -> bool:
        answer = input(f"did you mean '{meant}' for '{written}'? [Y/n] ").strip().lower()
        return answer in ("", "y", "yes")

    confirm = (lambda written, meant: True) if yes else ask if sys.stdin.isatty() else None
    reading = parse_command(scene, text, confirm)
    print(f"understood: {reading.understood}")
    for note in reading.notes:
        print(f"  note: {note}")
    return reading


def tasks_from(args: argparse.Namespace, scene: Scene, menu: bool = False, every: bool = False):
    """The tasks the arguments ask for: text, flags, the menu, or the scene's default (with
    ``every``, all its objectives). A command in words leaves its Reading in
    ``args.reading`` (None otherwise)."""
    from taskdecomp.task import ask_tasks, default_task, default_tasks, make_task
    from taskdecomp.task.model import TaskError

    flags = [args.object, args.support, args.room]
    read_before = getattr(args, "reading", None)  # by spec_from, for the same words
    args.reading = None
    if args.text is not None and any(flags):
        raise TaskError("give the task as text or as --object/--support/--room, not both")
    if args.text is not None:
        args.reading = read_before or read_command(scene, args.text, args.yes)
        return list(args.reading.tasks)
    if any(flags):
        if not (args.object and args.support):
            raise TaskError("--object and --support go together (--room is optional)")
        room = args.room
        if room is None and args.support in {o.name for o in scene.objects}:
            room = scene.room_of(scene.object(args.support).cell)
        return [make_task(scene, args.object, args.support, room or "")]
    if menu:
        return ask_tasks(scene)
    return default_tasks(scene) if every else [default_task(scene)]


#: the headings of ``train --help``, a group of settings each (Setting.group)
GROUP_TITLES = {
    "core": "the problem and PPO",
    "shield rule": "reward add-ons: shield rules",
    "shaping": "reward add-ons: shaping",
    "observation": "reward add-ons: observations",
    "start states": "reward add-ons: start states",
    "after solve": "once solved: stops, the learning rate, the solved guard, the best kept",
    "run": "how the run is carried out and measured",
    "research variant": "research variants (no preset uses them)",
}


def add_config_arguments(parser: argparse.ArgumentParser, skip=()) -> None:
    """One flag per TrainConfig setting but the preset, under its group's heading, its help
    the setting's line and its default the recommended preset's (the paper's beside it
    where they differ): what runs without the flag."""
    from taskdecomp.train.config import TrainConfig

    shown, paper = TrainConfig(), TrainConfig(preset="paper")
    groups: dict[str, argparse._ArgumentGroup] = {}
    for setting in TrainConfig.settings():
        if setting.name in skip or setting.name == "preset":
            continue
        if setting.group not in groups:
            groups[setting.group] = parser.add_argument_group(
                GROUP_TITLES.get(setting.group, setting.group)
            )
        flag = "--" + setting.name.replace("_", "-")
        default = getattr(shown, setting.name)
        other = getattr(paper, setting.name)
        note = f"default {default}" + (f"; paper: {other}" if other != default else "")
        group, text = groups[setting.group], f"{setting.help} ({note})"
        if setting.kind in ("bool", "bool | None"):
            group.add_argument(flag, action=argparse.BooleanOptionalAction, default=None, help=text)
        else:
            kind = {"int": int, "float": float, "float | None": float}.get(setting.kind, str)
            group.add_argument(flag, type=kind, default=None, help=text)


def config_from(args: argparse.Namespace, **fixed):
    """The flags given, over the preset ``args.preset`` (the recommended one without one)."""
    from taskdecomp.train.config import TrainConfig
    from taskdecomp.train.presets import DEFAULT_PRESET, preset_config

    values = {
        s.name: getattr(args, s.name)
        for s in TrainConfig.settings()
        if s.name != "preset" and getattr(args, s.name, None) is not None
    }
    values.update(fixed)
    return preset_config(getattr(args, "preset", None) or DEFAULT_PRESET, **values)


RAY_MISSING = "Ray is an optional extra: pip install 'taskdecomp[ray]' (or pip install ray)"


def backend(text: str) -> str:
    """An argparse type: ``local``, or ``ray`` where Ray is installed."""
    import importlib.util

    if text not in ("local", "ray"):
        raise argparse.ArgumentTypeError(f"choose from 'local', 'ray', got {text!r}")
    if text == "ray" and importlib.util.find_spec("ray") is None:
        raise argparse.ArgumentTypeError(RAY_MISSING)
    return text


def add_backend_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--backend",
        type=backend,
        default="local",
        metavar="{local,ray}",
        help="where runs go (ray: the extra taskdecomp[ray])",
    )
    parser.add_argument("--address", help="an existing Ray cluster (ray backend)")
    parser.add_argument(
        "--workers",
        type=bounded_int(1, 256),
        help="local worker processes (default: one per core)",
    )


def _bounded(convert, kind: str, within, rule: str):
    """An argparse type: ``convert(text)`` (else "must be ``kind``") that ``within`` accepts
    (else "must be ``rule``"), the message ending with what was given."""

    def parse(text: str):
        try:
            value = convert(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be {kind}, got {text!r}") from None
        if not within(value):
            raise argparse.ArgumentTypeError(f"must be {rule}, got {text.strip()}")
        return value

    return parse


def bounded_int(low: int, high: int):
    """An argparse type: a whole number from ``low`` to ``high``."""
    return _bounded(int, "a whole number", lambda v: low <= v <= high, f"from {low} to {high}")


def bounded_float(low: float, high: float):
    """An argparse type: a finite number more than ``low`` and at most ``high``."""
    return _bounded(float, "a number", lambda v: low < v <= high,  # also refuses nan
                    f"more than {low:g} and at most {high:g}")  # fmt: skip


#: seeds NumPy takes
SEED = bounded_int(0, 2**32 - 1)


def reads_of(**paths: str | None) -> list[tuple[str, str]]:
    """The files and folders a command reads, by flag (a bundled scene's name is none)."""
    return [(flag, text) for flag, text in paths.items() if text and Path(text).exists()]


def output_file(text: str | None, force: bool, what: str = "output", reads=()) -> Path | None:
    """An output file path checked before any work (:class:`taskdecomp.outputs.Outputs`):
    not a folder or a device, not an existing file unless ``force``, not a file the
    command reads, in a folder that can be written."""
    from taskdecomp.outputs import Outputs

    return Outputs(force, reads).file(text, what)


def output_folder(text: str, what: str = "output folder", reads=()) -> Path:
    """A folder to write into, checked before any work: a folder if it exists, else one that
    can be made; not a folder the command reads or one above it."""
    from taskdecomp.outputs import Outputs

    return Outputs(False, reads).folder(text, what, claim=False)


@contextlib.contextmanager
def working(text: str, after: float = 1.0, every: float = 1.0) -> Iterator[None]:
    """Say on stderr that a step is running once it has taken ``after`` seconds: on a
    terminal its seconds counted in place, else a line when that is and one when it ends. A
    quicker step says nothing; standard output stays the command's own."""
    stream, start, done = sys.stderr, time.monotonic(), threading.Event()
    shown = threading.Event()
    tty = hasattr(stream, "isatty") and stream.isatty()

    def tell() -> None:
        if done.wait(after):
            return
        shown.set()
        while True:
            seconds = time.monotonic() - start
            stream.write(f"\r{text} ... {seconds:.0f} s" if tty else f"{text} ...\n")
            stream.flush()
            if not tty or done.wait(every):
                return

    teller = threading.Thread(target=tell, daemon=True)
    teller.start()
    failed = True
    try:
        yield
        failed = False
    finally:
        done.set()
        teller.join()
        if shown.is_set():
            seconds = time.monotonic() - start
            if failed:  # the error's own line follows: the count cleared from a terminal
                stream.write("\r\x1b[K" if tty else "")
            else:
                stream.write(f"\r{text}: {seconds:.1f} s\n")
            stream.flush()
