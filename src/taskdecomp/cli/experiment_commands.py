"""The experiment commands: ``experiment`` (a grid), ``report``, ``demo`` and ``reproduce``
(the bundled grid files: the paper's protocol, the shield study, ours, the long runs)."""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

from taskdecomp.cli.common import (
    SEED,
    add_backend_arguments,
    bounded_int,
    output_folder,
    reads_of,
    working,
)
from taskdecomp.errors import TaskdecompError

__all__ = ["add_commands", "reproduction_configs"]


def _grid_from(args: argparse.Namespace):
    from taskdecomp.experiments.grid import GridError, load_grid, parse_grid
    from taskdecomp.inputs import InputError, load_yaml

    if args.grid:
        if args.preset:
            raise GridError("--preset is for a grid of flags; a grid file names its own (preset:)")
        return load_grid(args.grid)
    settings = {"preset": args.preset} if args.preset else {}
    for item in args.set or []:
        key, sign, value = item.partition("=")
        if not sign or not key:
            raise GridError(f"--set {item!r}: write KEY=VALUE, e.g. --set learning_rate=0.0003")
        try:
            settings[key] = load_yaml(value, f"--set {key}", what="--set value")[0]
        except InputError as error:
            raise GridError(str(error)) from None
    if args.frames is not None:
        settings["frames"] = args.frames
    shields = [{"default": None, "on": True, "off": False}[s] for s in args.shields]
    flags = {"scenes": args.scenes, "rewards": args.rewards, "shields": shields,
             "seeds": args.seeds, "settings": settings}  # fmt: skip
    return parse_grid(flags, "--set")  # checked as a grid file is


def _run_experiment(
    configs, runs_dir: Path, args, report_dir: Path | None, title: str, agent: str | None = None
) -> int:
    from taskdecomp.experiments.report import build_report
    from taskdecomp.experiments.runner import plan_runs, run_grid
    from taskdecomp.scene import load_scene

    for scene in {c.scene for c in configs}:
        load_scene(scene)
    for _, config in sorted({(c.scene, c.task, c.spec): c for c in configs}.items(), key=str):
        config.scene_task_spec()  # each task read against its scene before any run starts
    planned = plan_runs(configs, runs_dir)
    for _, run_dir, action in planned:
        print(f"  {action:<6} {run_dir}")
    if getattr(args, "dry_run", False):
        return 0
    run_grid(configs, runs_dir, backend=args.backend, workers=args.workers, address=args.address)
    if report_dir is not None:
        force = getattr(args, "report_force", False)
        with working(f"building the report of {runs_dir}"):
            built = build_report(runs_dir, report_dir, title, agent=agent, force=force, say=_note)
        print(f"report: {built}")
    return 0


def _report_folder(text: str, flag: str, runs_dir: Path, force: bool, grid=None) -> Path:
    """A report's folder checked before any work: not the runs folder or one above it
    (nor the grid file's), and another folder than a report's only with ``force``."""
    from taskdecomp.outputs import Outputs

    reads = reads_of(RUNS_DIR=str(runs_dir), grid=grid) or [("RUNS_DIR", str(runs_dir))]
    return Outputs(force, reads).report_folder(text, flag)


def _cmd_experiment(args: argparse.Namespace) -> int:
    grid = _grid_from(args)
    runs_dir = output_folder(args.runs_dir, "--runs-dir")
    report = _report_folder(args.report or str(runs_dir / "report"), "--report", runs_dir,
                            args.force, args.grid)  # fmt: skip
    args.report_force = args.force
    return _run_experiment(grid.configs(), runs_dir, args, report, grid.title)


def _cmd_report(args: argparse.Namespace) -> int:
    from taskdecomp.experiments.report import build_report

    runs_dir = Path(args.runs_dir)
    if not runs_dir.is_dir():
        raise TaskdecompError(f"{runs_dir}: not a folder of runs; give the --runs-dir of a run")
    out = _report_folder(args.out, "--out", runs_dir, args.force)
    with working(f"building the report of {runs_dir} (tables, plots, aggregates, a GIF)"):
        built = build_report(runs_dir, out, args.title, force=args.force, say=_note)
    print(f"report: {built}")
    return 0


def _note(line: str) -> None:
    print(f"taskdecomp: note: {line}", file=sys.stderr)


def _cmd_demo(args: argparse.Namespace) -> int:
    from taskdecomp.experiments.grid import Grid
    from taskdecomp.experiments.kept import NEAR
    from taskdecomp.experiments.runs import identity_key
    from taskdecomp.planner import make_plan
    from taskdecomp.scene import load_scene
    from taskdecomp.task import default_task
    from taskdecomp.train.presets import preset_config
    from taskdecomp.verify import verify

    scene = load_scene("medium")
    task = default_task(scene)
    print(f"task: {task.mission}")
    plan = make_plan(scene, [task])
    print("plan: " + ", ".join(plan.commands))
    print("sub-tasks: " + "; ".join(s.text for s in plan.subtasks))
    report = verify(scene, task, plan.subtasks, plan.commands)
    for check in report.checks:
        print(check.line())
    runs_dir = output_folder(args.runs_dir, "--runs-dir")
    report_dir = _report_folder(args.report, "--report", runs_dir, False)
    args.report_force = False
    # what `taskdecomp train` does (the preset, by default the default one), stopped once
    # its greedy policy is within NEAR of the optimum from every start, beside the paper's
    # two rewards with the paper's settings
    recommended = preset_config(args.preset, scene="medium", seed=1, frames=args.frames,
                                stop_when_solved=10, stop_when_optimal=NEAR,
                                optimal_measure="mean")  # fmt: skip
    paper = Grid.of(("medium",), ("dense", "sparse"), (None,), (1,),
                    {"preset": "paper", "frames": args.frames,
                     "stop_when_solved": 10}).configs()  # fmt: skip
    if args.force and not getattr(args, "dry_run", False):
        # the demo's own runs, nothing else of the runs folder
        from taskdecomp.experiments.runner import plan_runs

        for _, run_dir, _ in plan_runs([recommended, *paper], runs_dir):
            if (run_dir / "config.json").is_file():
                shutil.rmtree(run_dir)
    print(
        f"training PPO + LSTM: the recommended preset ({args.preset}) beside the paper's "
        f"dense and sparse rewards, {args.frames:,} frames at most each"
    )
    title = "taskdecomp demo: medium, apple -> table"
    # the sparse run, which trains to its frames, first: it sets how long the demo takes
    configs = sorted([recommended, *paper], key=lambda c: c.reward != "sparse")
    status = _run_experiment(configs, runs_dir, args, report_dir, title,
                             agent=identity_key(recommended))  # fmt: skip
    if status or getattr(args, "dry_run", False):
        return status
    _print_headline(runs_dir)
    print(f"its greedy episode, captioned: {report_dir / 'agent.gif'}")
    return 0


def _print_headline(runs_dir: Path) -> None:
    from taskdecomp.experiments.aggregate import collect
    from taskdecomp.experiments.headline import headline_markdown

    table = headline_markdown(collect(runs_dir))
    if table:
        print("the greedy policy against the optimum:")
        for line in table.splitlines():
            if not line.startswith("|---"):
                print("  " + " ".join(line.replace("*", "").split()))


def reproduction_configs(seeds: tuple[int, ...], only: str) -> list:
    """The runs of one bundled grid (or of all), with the seeds given."""
    from taskdecomp.experiments.grid import bundled_grids

    grids = bundled_grids()
    names = list(grids) if only == "all" else [only]
    return [c for name in names for c in grids[name].with_axis("seed", seeds).configs()]


def _cmd_reproduce(args: argparse.Namespace) -> int:
    from taskdecomp.experiments.grid import bundled_grids
    from taskdecomp.experiments.publish import compact_copy
    from taskdecomp.experiments.report import build_report
    from taskdecomp.experiments.runs import identity_key, index_runs

    folders: dict[str, list[str]] = {}
    grids = bundled_grids()
    for name, grid in grids.items():
        if args.only in ("all", name):
            folders.setdefault(grid.publish, []).append(name)
    output_folder(args.runs_dir, "--runs-dir")
    output_folder(args.publish, "--publish")
    args.report_force = False
    for folder, names in folders.items():
        configs = [c for name in names for c in reproduction_configs(tuple(args.seeds), name)]
        publish = Path(args.publish) / folder
        runs_dir = Path(args.runs_dir) / folder
        logs = publish / "logs"
        index = index_runs(logs)
        published = [
            c
            for c in configs
            if identity_key(c) in index and (index[identity_key(c)] / "summary.json").is_file()
        ]
        if published and not args.again:
            print(f"{len(published)} runs already published in {logs} (--again to train them anew)")
            configs = [c for c in configs if c not in published]
        status = _run_experiment(configs, runs_dir, args, None, "")
        if status:
            return status
        if args.dry_run:
            continue
        keys = {identity_key(c) for c in configs}
        print(f"copied {compact_copy(runs_dir, logs, keys)} runs' logs to {logs}")
        with working(f"building the report of {logs}"):
            built = build_report(logs, publish / "report", grids[names[0]].title, say=_note)
        print(f"report: {built}")
    return 0


def _grid_names() -> tuple[str, ...]:
    """The bundled grids' names (``reproduce`` reads and checks the files when it runs;
    reading them here would load the trainer's settings and TextWorld for every command)."""
    from importlib import resources  # here: the other commands need no importlib.resources

    folder = resources.files("taskdecomp.experiments") / "grids"
    return tuple(
        sorted(p.name[: -len(".yaml")] for p in folder.iterdir() if p.name.endswith(".yaml"))
    )


def add_commands(commands) -> None:
    experiment = commands.add_parser("experiment", help="run a grid of runs and report on it")
    experiment.add_argument(
        "--grid", help="a YAML grid file (axes over any setting, variants, settings)"
    )
    from taskdecomp.train.presets import ALIASES, DEFAULT_PRESET, PRESETS

    presets = (*PRESETS, *ALIASES)
    experiment.add_argument(
        "--preset",
        choices=presets,
        help=f"the preset the settings go over (default {DEFAULT_PRESET})",
    )
    experiment.add_argument("--scenes", nargs="+", default=["medium"])
    experiment.add_argument("--rewards", nargs="+", default=["dense", "sparse"])
    experiment.add_argument(
        "--shields", nargs="+", default=["default"], choices=("default", "on", "off")
    )
    experiment.add_argument("--seeds", nargs="+", type=SEED, default=[1])
    experiment.add_argument("--frames", type=bounded_int(1, 10**10),
                            help="frames per run (default 614,400)")  # fmt: skip
    experiment.add_argument(
        "--set", action="append", metavar="KEY=VALUE", help="any other training setting"
    )
    experiment.add_argument("--runs-dir", default="runs/experiment")
    experiment.add_argument("--report", help="report folder (default RUNS_DIR/report)")
    experiment.add_argument("--dry-run", action="store_true", help="list the runs and stop")
    experiment.add_argument("--force", action="store_true",
                            help="write the report into a folder that holds other files (only "
                            "the report's files are replaced)")  # fmt: skip
    add_backend_arguments(experiment)
    experiment.set_defaults(run=_cmd_experiment)

    report = commands.add_parser("report", help="rebuild table, plots and report from run logs")
    report.add_argument("runs_dir", metavar="RUNS_DIR")
    report.add_argument("--out", required=True,
                        help="the report folder: new, empty or a report's, whose files are "
                        "replaced once the new report is whole")  # fmt: skip
    report.add_argument("--title", default="taskdecomp experiment")
    report.add_argument("--force", action="store_true",
                        help="write into a folder that holds other files (only the report's "
                        "files are replaced, nothing else is touched)")  # fmt: skip
    report.set_defaults(run=_cmd_report)

    demo = commands.add_parser(
        "demo",
        help="the paper's running example end to end: the recommended preset beside the "
        "paper's dense and sparse rewards, a report and a GIF of the recommended agent",
    )
    demo.add_argument("--frames", type=bounded_int(2048, 10**10), default=409_600,
                      help="frames at most per run (default 409,600)")  # fmt: skip
    demo.add_argument(
        "--preset",
        choices=presets,
        default=DEFAULT_PRESET,
        help=f"the recommended run's preset, beside the paper's (default {DEFAULT_PRESET})",
    )
    demo.add_argument("--runs-dir", default="runs/demo")
    demo.add_argument("--report", default="out/demo")
    demo.add_argument("--force", action="store_true", help="train again from scratch")
    demo.add_argument("--dry-run", action="store_true", help="list the runs and stop")
    add_backend_arguments(demo)
    demo.set_defaults(run=_cmd_demo)

    groups = _grid_names()
    reproduce = commands.add_parser("reproduce", help="the bundled grids: " + ", ".join(groups))
    reproduce.add_argument("--seeds", nargs="+", type=SEED, default=[1, 2, 3])
    reproduce.add_argument("--runs-dir", default="runs/reproduce")
    reproduce.add_argument("--publish", default="docs/results", help="logs/ and report/ go here")
    reproduce.add_argument("--again", action="store_true", help="train the published runs too")
    reproduce.add_argument("--only", choices=("all", *groups), default="all",
                           help="one grid of experiments/grids (default: all)")  # fmt: skip
    reproduce.add_argument("--dry-run", action="store_true", help="list the runs and stop")
    add_backend_arguments(reproduce)
    reproduce.set_defaults(run=_cmd_reproduce)
