"""The ``taskdecomp`` command line.

Commands:
    scenes [PATH ...]             list the bundled scenes (and any scene files given)
    show SCENE_OR_PATH --out PNG  render a scene as it starts
    task SCENE [TEXT]             choose a task: a menu, flags, or free text
    plan SCENE [TEXT]             plan it on the TextWorld game: plan, sub-tasks, timings
    play SCENE [TEXT]             play the TextWorld game of the scene as text
    verify SCENE [TEXT]           check A1-A4, Theorem 1 and the abstraction; the optimum
    train --scene S --reward R    train PPO + LSTM on a reward env (Table A2)
    experiment [--grid FILE]      run a grid of scenes x rewards x shields x seeds, and report
    report RUNS_DIR --out DIR     rebuild the table, plots and report from run logs
    demo                          the paper's running example end to end (about ten minutes)
    reproduce [--only GROUP]      the paper's protocol (3 scenes x dense, sparse x 3 seeds), the
                                  shield study, ours (+ navigation) and the never-stopped runs

Every bad input ends in one line on stderr naming the place at fault, exit status 2, and no
file written.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from taskdecomp.errors import TaskdecompError
from taskdecomp.files import write_atomically, write_json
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


def _cmd_task(args: argparse.Namespace) -> int:
    scene = load_scene(args.scene)
    out = Path(args.json) if args.json else None
    _refuse_existing(out, args.force)
    tasks = _tasks(args, scene, menu=True)
    for number, task in enumerate(tasks, start=1):
        print(f"objective {number}: {task.mission}")
    if out is not None:
        write_json(out, [vars(task) for task in tasks])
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
        write_json(out_json, plan.to_dict())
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
        write_json(out, report.to_dict())
        print(f"wrote {out}")
    return 0 if report.passed else 1


def _add_config_arguments(parser: argparse.ArgumentParser, skip=()) -> None:
    """One flag per TrainConfig field, its help from the field's description."""
    import dataclasses

    from taskdecomp.train.config import TrainConfig

    for item in dataclasses.fields(TrainConfig):
        if item.name in skip:
            continue
        flag = "--" + item.name.replace("_", "-")
        if item.type in ("bool", "bool | None"):
            parser.add_argument(flag, action=argparse.BooleanOptionalAction, default=None,
                                help=item.metadata["help"])  # fmt: skip
        else:
            kind = {"int": int, "float": float, "float | None": float}.get(item.type, str)
            parser.add_argument(
                flag,
                type=kind,
                default=None,
                help=f"{item.metadata['help']} (default {item.default})",
            )


def _config_from(args: argparse.Namespace, **fixed):
    import dataclasses

    from taskdecomp.train.config import TrainConfig

    values = {
        f.name: getattr(args, f.name)
        for f in dataclasses.fields(TrainConfig)
        if getattr(args, f.name, None) is not None
    }
    values.update(fixed)
    return TrainConfig(**values).check()


def _cmd_train(args: argparse.Namespace) -> int:
    from taskdecomp.scene import load_scene as check_scene
    from taskdecomp.train.trainer import train

    config = _config_from(args)
    check_scene(config.scene)
    run_dir = Path(args.runs_dir) / config.run_name
    print(f"run {config.run_name} in {run_dir}")
    summary = train(
        config,
        run_dir,
        resume=args.resume,
        force=args.force,
        progress=not args.no_progress,
    )
    _print_summary(summary)
    return 0


def _print_summary(summary: dict) -> None:
    solved = summary["frames_to_solve"]
    print(f"{summary['run']}: frames to solve {solved if solved is not None else 'never'} "
          f"({summary['frames']} frames, {summary['seconds']} s)")  # fmt: skip
    evaluation = summary.get("evaluation")
    if evaluation:
        for mode in ("greedy", "sampled"):
            e = evaluation[mode]
            print(
                f"  {mode} evaluation: success {e['success_rate']:.2f}, mean length "
                f"{e['mean_length']}, length / optimum {e['length_over_optimum']}"
            )


def _grid_from(args: argparse.Namespace):
    from taskdecomp.experiments.grid import Grid, load_grid

    if args.grid:
        return load_grid(args.grid)
    settings = {}
    for item in args.set or []:
        key, _, value = item.partition("=")
        settings[key] = yaml_value(value)
    if args.frames is not None:
        settings["frames"] = args.frames
    shields = tuple({"default": None, "on": True, "off": False}[s] for s in args.shields)
    return Grid(tuple(args.scenes), tuple(args.rewards), shields, tuple(args.seeds), settings)


def yaml_value(text: str):
    import yaml

    return yaml.safe_load(text)


def _run_experiment(configs, runs_dir: Path, args, report_dir: Path | None, title: str) -> int:
    from taskdecomp.experiments.report import build_report
    from taskdecomp.experiments.runner import plan_runs, run_grid
    from taskdecomp.scene import load_scene as check_scene

    for scene in {c.scene for c in configs}:
        check_scene(scene)
    planned = plan_runs(configs, runs_dir)
    for _, run_dir, action in planned:
        print(f"  {action:<6} {run_dir}")
    if getattr(args, "dry_run", False):
        return 0
    run_grid(configs, runs_dir, backend=args.backend, workers=args.workers, address=args.address)
    if report_dir is not None:
        print(f"report: {build_report(runs_dir, report_dir, title)}")
    return 0


def _cmd_experiment(args: argparse.Namespace) -> int:
    grid = _grid_from(args)
    report = Path(args.report) if args.report else Path(args.runs_dir) / "report"
    return _run_experiment(
        grid.configs(), Path(args.runs_dir), args, report, "taskdecomp experiment"
    )


def _cmd_report(args: argparse.Namespace) -> int:
    from taskdecomp.experiments.report import build_report

    print(f"report: {build_report(args.runs_dir, args.out, args.title)}")
    return 0


def _cmd_demo(args: argparse.Namespace) -> int:
    from taskdecomp.experiments.grid import Grid

    scene = load_scene("medium")
    from taskdecomp.planner import make_plan
    from taskdecomp.task import default_task
    from taskdecomp.verify import verify

    task = default_task(scene)
    print(f"task: {task.mission}")
    plan = make_plan(scene, [task])
    print("plan: " + ", ".join(plan.commands))
    print("sub-tasks: " + "; ".join(s.text for s in plan.subtasks))
    report = verify(scene, task, plan.subtasks, plan.commands)
    for check in report.checks:
        print(check.line())
    runs_dir = Path(args.runs_dir)
    if args.force and runs_dir.exists():
        import shutil

        shutil.rmtree(runs_dir)
    grid = Grid(("medium",), ("dense", "sparse"), (None,), (1,),
                {"frames": args.frames, "stop_when_solved": 10})  # fmt: skip
    print(
        "training PPO + LSTM with the dense and the sparse reward, "
        f"{args.frames:,} frames at most each"
    )
    title = "taskdecomp demo: medium, apple -> table"
    return _run_experiment(grid.configs(), runs_dir, args, Path(args.report), title)


PAPER_SETTINGS = {"frames": 614_400, "stop_when_solved": 50}
#: ours: the paper's dense reward and trainer with the navigation potential, same protocol
OURS_SETTINGS = {**PAPER_SETTINGS, "navigation": True}
#: ours, trained on past the protocol's hold until the greedy policy walks within 10% of
#: verify's optimum from every start (checked every 5 updates), or the budget ends
OURS_OPTIMAL_SETTINGS = {**OURS_SETTINGS, "eval_interval": 5, "stop_when_optimal": 1.1}
#: the same, stopped once the greedy episodes are within 10% on average over the starts
OURS_MEAN_SETTINGS = {**OURS_OPTIMAL_SETTINGS, "optimal_measure": "mean"}
#: the near-optimal stop, trained on past the hold at a tenth of the learning rate
OURS_SLOW_SETTINGS = {**OURS_OPTIMAL_SETTINGS, "solved_learning_rate": 1e-4}
#: trained the whole budget, never stopped: what the policy learns after the solve point
LONG_SETTINGS = {"frames": 614_400, "stop_when_solved": 0}
LONG_NAV_SETTINGS = {**LONG_SETTINGS, "navigation": True}
LONG_PPO_SETTINGS = {**LONG_NAV_SETTINGS, "algorithm": "ppo", "observe_subtask": True}
#: group -> the folder under --publish its logs and report go to
REPRODUCTION_GROUPS = {"paper": ".", "shield": ".", "ours": ".", "long": "long"}


def reproduction_configs(seeds: tuple[int, ...], only: str) -> list:
    """The runs of one group (or of all): the paper's protocol; the shield measured apart on
    medium and hard; ours (dense + navigation potential) under the same protocol; and the
    long study, trained the whole budget without the early stop (the paper's dense, ours,
    and ours with PPO on the sub-task index)."""
    from taskdecomp.experiments.grid import Grid

    groups = {
        "paper": [
            Grid(("easy", "medium", "hard"), ("dense", "sparse"), (None,), seeds, PAPER_SETTINGS)
        ],
        "shield": [
            Grid(("medium", "hard"), ("dense",), (False,), seeds, PAPER_SETTINGS),
            Grid(("medium", "hard"), ("sparse",), (True,), seeds, PAPER_SETTINGS),
            Grid(("medium", "hard"), ("potential",), (None, True), seeds, PAPER_SETTINGS),
        ],
        "ours": [
            Grid(("medium", "hard"), ("dense",), (None,), seeds, OURS_SETTINGS),
            Grid(("medium", "hard"), ("dense",), (None,), seeds, OURS_OPTIMAL_SETTINGS),
            Grid(("medium", "hard"), ("dense",), (None,), seeds, OURS_MEAN_SETTINGS),
            Grid(("medium", "hard"), ("dense",), (None,), seeds, OURS_SLOW_SETTINGS),
        ],
        "long": [
            Grid(("medium", "hard"), ("dense",), (None,), seeds, LONG_SETTINGS),
            Grid(("medium", "hard"), ("dense",), (None,), seeds, LONG_NAV_SETTINGS),
            Grid(("medium", "hard"), ("dense",), (None,), seeds, LONG_PPO_SETTINGS),
        ],
    }
    names = list(groups) if only == "all" else [only]
    return [config for name in names for grid in groups[name] for config in grid.configs()]


def _cmd_reproduce(args: argparse.Namespace) -> int:
    from taskdecomp.experiments.publish import compact_copy
    from taskdecomp.experiments.report import build_report

    folders: dict[str, list[str]] = {}
    for group, folder in REPRODUCTION_GROUPS.items():
        if args.only in ("all", group):
            folders.setdefault(folder, []).append(group)
    titles = {
        ".": "The paper's protocol, reproduced, the shield measured apart, and ours",
        "long": "Trained the whole budget: the paper's dense reward and ours, never stopped",
    }
    for folder, groups in folders.items():
        configs = [c for group in groups for c in reproduction_configs(tuple(args.seeds), group)]
        publish = Path(args.publish) / folder
        runs_dir = Path(args.runs_dir) / folder
        logs = publish / "logs"
        published = [c for c in configs if (logs / c.run_name / "summary.json").is_file()]
        if published and not args.again:
            print(f"{len(published)} runs already published in {logs} (--again to train them anew)")
            configs = [c for c in configs if c not in published]
        status = _run_experiment(configs, runs_dir, args, None, "")
        if status:
            return status
        if args.dry_run:
            continue
        names = {c.run_name for c in configs}
        print(f"copied {compact_copy(runs_dir, logs, names)} runs' logs to {logs}")
        print(f"report: {build_report(logs, publish / 'report', titles[folder])}")
    return 0


def _add_backend_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--backend", choices=("local", "ray"), default="local", help="where runs go"
    )
    parser.add_argument("--address", help="an existing Ray cluster (ray backend)")
    parser.add_argument(
        "--workers", type=int, help="local worker processes (default: one per core)"
    )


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

    train = commands.add_parser("train", help="train PPO + LSTM on a reward env (Table A2)")
    _add_config_arguments(train)
    train.add_argument("--runs-dir", default="runs", help="runs go in RUNS_DIR/scene__reward__seed")
    train.add_argument(
        "--resume", action="store_true", help="continue a killed run from its checkpoint"
    )
    train.add_argument(
        "--force", action="store_true", help="delete an existing run and start again"
    )
    train.add_argument("--no-progress", action="store_true", help="no progress bar")
    train.set_defaults(run=_cmd_train)

    experiment = commands.add_parser("experiment", help="run a grid of runs and report on it")
    experiment.add_argument(
        "--grid", help="a YAML grid (scenes, rewards, shields, seeds, settings)"
    )
    experiment.add_argument("--scenes", nargs="+", default=["medium"])
    experiment.add_argument("--rewards", nargs="+", default=["dense", "sparse"])
    experiment.add_argument(
        "--shields", nargs="+", default=["default"], choices=("default", "on", "off")
    )
    experiment.add_argument("--seeds", nargs="+", type=int, default=[1])
    experiment.add_argument("--frames", type=int, help="frames per run (default 614,400)")
    experiment.add_argument(
        "--set", action="append", metavar="KEY=VALUE", help="any other training setting"
    )
    experiment.add_argument("--runs-dir", default="runs/experiment")
    experiment.add_argument("--report", help="report folder (default RUNS_DIR/report)")
    experiment.add_argument("--dry-run", action="store_true", help="list the runs and stop")
    _add_backend_arguments(experiment)
    experiment.set_defaults(run=_cmd_experiment)

    report = commands.add_parser("report", help="rebuild table, plots and report from run logs")
    report.add_argument("runs_dir", metavar="RUNS_DIR")
    report.add_argument("--out", required=True, help="the report folder (replaced when whole)")
    report.add_argument("--title", default="taskdecomp experiment")
    report.set_defaults(run=_cmd_report)

    demo = commands.add_parser("demo", help="the paper's running example end to end")
    demo.add_argument("--frames", type=int, default=409_600, help="frames at most per run")
    demo.add_argument("--runs-dir", default="runs/demo")
    demo.add_argument("--report", default="out/demo")
    demo.add_argument("--force", action="store_true", help="train again from scratch")
    _add_backend_arguments(demo)
    demo.set_defaults(run=_cmd_demo)

    reproduce = commands.add_parser(
        "reproduce", help="the paper's protocol, the shield study, ours and the long runs"
    )
    reproduce.add_argument("--seeds", nargs="+", type=int, default=[1, 2, 3])
    reproduce.add_argument("--runs-dir", default="runs/reproduce")
    reproduce.add_argument("--publish", default="docs/results", help="logs/ and report/ go here")
    reproduce.add_argument("--again", action="store_true", help="train the published runs too")
    reproduce.add_argument("--only", choices=("all", *REPRODUCTION_GROUPS), default="all",
                           help="one group of runs (default: all)")  # fmt: skip
    reproduce.add_argument("--dry-run", action="store_true", help="list the runs and stop")
    _add_backend_arguments(reproduce)
    reproduce.set_defaults(run=_cmd_reproduce)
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
