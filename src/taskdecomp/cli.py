"""The ``taskdecomp`` command line.

Commands:
    scenes [PATH ...]             list the bundled scenes (and any scene files given)
    show SCENE_OR_PATH --out PNG  render a scene as it starts
    task SCENE [TEXT]             choose a task: a menu, flags, or free text
    plan SCENE [TEXT]             plan it on the TextWorld game: plan, sub-tasks, timings
    play SCENE [TEXT]             play the TextWorld game of the scene as text
    verify SCENE [TEXT]           check A1-A4, Theorem 1 and the abstraction; the optimum

Every bad input ends in one line on stderr naming the place at fault, exit status 2, and no
file written.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path

from taskdecomp.errors import TaskdecompError
from taskdecomp.scene import Scene, bundled_scenes, load_scene
from taskdecomp.task.model import TaskError

__all__ = ["main"]


def _describe(scene: Scene) -> str:
    rooms = ", ".join(room.name for room in scene.rooms)
    things = ", ".join(f"{obj.name} ({obj.kind})" for obj in scene.objects)
    return (
        f"{scene.name:<10} {scene.width}x{scene.height}  rooms: {rooms}\n"
        f"{'':<10} objects: {things}\n"
        f"{'':<10} {scene.description}"
    )


def _cmd_scenes(args: argparse.Namespace) -> int:
    scenes = [load_scene(name) for name in bundled_scenes()] + [load_scene(p) for p in args.paths]
    for scene in scenes:
        print(_describe(scene))
    return 0


def write_atomically(path: Path, write) -> None:
    """Call ``write(tmp_path)`` and move the result to ``path`` only if it succeeded."""
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(handle)
    try:
        write(Path(tmp))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _cmd_show(args: argparse.Namespace) -> int:
    from PIL import Image

    from taskdecomp.simulator import make_env

    scene = load_scene(args.scene)
    env = make_env(scene, render_mode="rgb_array")
    env.reset(seed=args.seed)
    frame = env.get_full_render(highlight=False, tile_size=args.tile_size)
    env.close()
    out = Path(args.out)
    write_atomically(out, lambda tmp: Image.fromarray(frame).save(tmp, format="PNG"))
    print(f"{scene.name}: wrote {out} ({frame.shape[1]}x{frame.shape[0]} pixels)")
    print(env.pprint_grid())
    return 0


def _add_task_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scene", metavar="SCENE_OR_PATH", help="a bundled scene or a YAML file")
    parser.add_argument(
        "text", nargs="?", help='the task in words, e.g. "put the apple on the table"'
    )
    parser.add_argument("--object", help="the movable object to place")
    parser.add_argument("--support", help="the support (or container) it goes on (in)")
    parser.add_argument("--room", help="the room of the support (default: where it stands)")


def _tasks(args: argparse.Namespace, scene: Scene, menu: bool = False):
    """The tasks the arguments ask for: text, flags, the menu, or the scene's default."""
    from taskdecomp.task import ask_tasks, default_task, make_task, parse_text

    flags = [args.object, args.support, args.room]
    if args.text and any(flags):
        raise TaskError("give the task as text or as --object/--support/--room, not both")
    if args.text:
        return parse_text(scene, args.text)
    if any(flags):
        if not (args.object and args.support):
            raise TaskError("--object and --support go together (--room is optional)")
        room = args.room
        if room is None and args.support in {o.name for o in scene.objects}:
            room = scene.room_of(scene.object(args.support).cell)
        return [make_task(scene, args.object, args.support, room or "")]
    if menu:
        return ask_tasks(scene)
    return [default_task(scene)]


def _refuse_existing(path: Path | None, force: bool) -> None:
    if path is not None and path.exists() and not force:
        raise TaskdecompError(f"{path} exists; choose another path or pass --force to replace it")


def _write_json(path: Path, data) -> None:
    write_atomically(path, lambda tmp: tmp.write_text(json.dumps(data, indent=2) + "\n"))


def _cmd_task(args: argparse.Namespace) -> int:
    scene = load_scene(args.scene)
    out = Path(args.json) if args.json else None
    _refuse_existing(out, args.force)
    tasks = _tasks(args, scene, menu=True)
    for number, task in enumerate(tasks, start=1):
        print(f"objective {number}: {task.mission}")
    if out is not None:
        _write_json(out, [vars(task) for task in tasks])
        print(f"wrote {out}")
    return 0


def _cmd_plan(args: argparse.Namespace) -> int:
    from taskdecomp.planner import QLearningConfig, make_plan

    scene = load_scene(args.scene)
    out_json = Path(args.json) if args.json else None
    out_plot = Path(args.plot) if args.plot else None
    _refuse_existing(out_json, args.force)
    _refuse_existing(out_plot, args.force)
    tasks = _tasks(args, scene)
    plan = make_plan(scene, tasks, seed=args.seed, config=QLearningConfig(), budget=args.budget)
    print(f"scene: {scene.name} ({scene.label})")
    for task in tasks:
        print(f"task: {task.mission}")
    verdict = "optimal" if plan.optimal else "NOT optimal"
    learned = plan.learning.length if plan.learning.plan is not None else "no plan"
    print(
        f"plan from {plan.source}: {len(plan.commands)} commands "
        f"(Q-learning {learned}, exact search {len(plan.shortest)}: {verdict})"
    )
    for number, command in enumerate(plan.commands, start=1):
        print(f"  {number}. {command}")
    print(f"sub-tasks: {len(plan.subtasks)}")
    for number, sub in enumerate(plan.subtasks, start=1):
        print(f"  {number}. {sub.text}  [{sub.rule}]")
    seconds = plan.seconds
    print(
        f"time: abstraction {seconds['abstraction']:.3f} s, exact search "
        f"{seconds['search']:.3f} s ({plan.search.states_explored} states), Q-learning "
        f"{seconds['q_learning']:.3f} s ({len(plan.learning.moves)} episodes, "
        f"{sum(plan.learning.won)} won), merge {seconds['merge']:.4f} s"
    )
    if out_json is not None:
        _write_json(out_json, plan.to_dict())
        print(f"wrote {out_json}")
    if out_plot is not None:
        from taskdecomp.planner.plots import plot_learning

        write_atomically(out_plot, lambda tmp: plot_learning(plan, tmp))
        print(f"wrote {out_plot}")
    return 0


def _cmd_play(args: argparse.Namespace) -> int:
    from taskdecomp.abstraction.play import play

    scene = load_scene(args.scene)
    return play(scene, _tasks(args, scene))


def _cmd_verify(args: argparse.Namespace) -> int:
    from taskdecomp.planner import load_plan, make_plan
    from taskdecomp.planner.search import ImpossibleTaskError
    from taskdecomp.verify import verify

    scene = load_scene(args.scene)
    out = Path(args.json) if args.json else None
    _refuse_existing(out, args.force)
    tasks = _tasks(args, scene)
    if len(tasks) != 1:
        raise TaskError("verify checks one objective at a time; give one task")
    (task,) = tasks
    print(f"scene: {scene.name} ({scene.label})")
    print(f"task: {task.mission}")
    commands = None
    if args.plan:
        subtasks = load_plan(args.plan, scene)
    else:
        try:
            plan = make_plan(scene, tasks)
        except ImpossibleTaskError as error:
            print(f"FAIL  plan: {error}")
            return 1
        subtasks, commands = plan.subtasks, plan.commands
    print("sub-tasks: " + "; ".join(s.text for s in subtasks))
    report = verify(scene, task, subtasks, commands, budget=args.budget)
    for check in report.checks:
        print(check.line())
    for direction, (ours, free) in report.optimum.items():
        if ours is None:
            continue
        returns = report.returns(ours)
        goal_only = f"{free.length} actions" if free else "none"
        print(
            f"  facing {direction:<5}: {ours.length} actions with the sub-tasks "
            f"(dense return {returns['dense']:.2f}, sparse {returns['sparse']:.2f}); "
            f"goal alone: {goal_only}"
        )
    if out is not None:
        _write_json(out, report.to_dict())
        print(f"wrote {out}")
    return 0 if report.passed else 1


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="taskdecomp",
        description="Turn a command to a home robot into sub-tasks and dense rewards.",
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    scenes = commands.add_parser("scenes", help="list the bundled scenes and any files given")
    scenes.add_argument("paths", nargs="*", metavar="PATH", help="scene files to check and list")
    scenes.set_defaults(run=_cmd_scenes)

    show = commands.add_parser("show", help="render a scene to a PNG")
    show.add_argument("scene", metavar="SCENE_OR_PATH", help="a bundled scene or a YAML file")
    show.add_argument("--out", required=True, help="the PNG to write")
    show.add_argument("--seed", type=int, default=1, help="seed of the start direction")
    show.add_argument("--tile-size", type=int, default=64, help="pixels per cell")
    show.set_defaults(run=_cmd_show)

    task = commands.add_parser("task", help="choose a task from a menu, flags or free text")
    _add_task_arguments(task)
    task.add_argument("--json", metavar="PATH", help="also write the tasks as JSON")
    task.add_argument("--force", action="store_true", help="replace an existing --json file")
    task.set_defaults(run=_cmd_task)

    plan = commands.add_parser("plan", help="plan a task on the TextWorld game of the scene")
    _add_task_arguments(plan)
    plan.add_argument("--seed", type=int, default=1, help="seed of Q-learning (default 1)")
    plan.add_argument("--json", metavar="PATH", help="write the plan and sub-tasks as JSON")
    plan.add_argument("--plot", metavar="PNG", help="save Q-learning's moves and exploration")
    plan.add_argument("--budget", type=int, default=1_000_000, help="exact search's states")
    plan.add_argument("--force", action="store_true", help="replace existing output files")
    plan.set_defaults(run=_cmd_plan)

    play = commands.add_parser("play", help="play the TextWorld game of a scene as text")
    _add_task_arguments(play)
    play.set_defaults(run=_cmd_play)

    verify = commands.add_parser("verify", help="check A1-A4, Theorem 1 and the abstraction")
    _add_task_arguments(verify)
    verify.add_argument("--plan", metavar="JSON", help="check these sub-tasks (plan --json)")
    verify.add_argument("--json", metavar="PATH", help="write the report as JSON")
    verify.add_argument("--budget", type=int, default=2_000_000, help="states per search")
    verify.add_argument("--force", action="store_true", help="replace an existing --json file")
    verify.set_defaults(run=_cmd_verify)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except TaskdecompError as error:
        print(f"taskdecomp: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
