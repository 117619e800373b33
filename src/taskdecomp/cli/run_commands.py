"""The ``run`` command: a policy carries out a command in closed loop (the executor)."""

from __future__ import annotations

import argparse
from pathlib import Path

from taskdecomp.cli.common import SEED, bounded_int, reads_of

__all__ = ["add_commands"]

#: the exit status of a run that did not succeed (2 is a refusal, 1 a bug)
NO_SUCCESS = 3


def _cmd_run(args: argparse.Namespace) -> int:
    from taskdecomp.files import write_json
    from taskdecomp.outputs import Outputs

    outputs = Outputs(args.force, reads_of(RUN_DIR=args.run_dir, scene=args.scene))
    out_json = outputs.file(args.json, "--json")
    out_gif = outputs.file(args.gif, "--gif")
    run_dir: str | None = args.run_dir
    scene = args.scene
    if args.policy == "oracle" and not (Path(args.run_dir) / "config.json").is_file():
        if scene is not None:
            from taskdecomp.errors import TaskdecompError

            raise TaskdecompError(f"{args.run_dir}: not a run folder (no config.json); with "
                                  "--policy oracle give a run folder or the scene, not both "
                                  "RUN_DIR and --scene")  # fmt: skip
        run_dir, scene = None, args.run_dir  # the oracle on a scene: no run needed
    from taskdecomp.cli.common import working
    from taskdecomp.executor import run

    with working("reading and planning the command (verify's optimum of each sub-task)"):
        result = run(run_dir, args.text, scene=scene, seed=args.seed, perturb=args.perturb,
                     gif=out_gif, max_replans=args.max_replans,
                     policy="oracle" if args.policy == "oracle" else None)  # fmt: skip
    print(f"understood: {result.understood}")
    print(f"scene: {result.scene}")
    for line in result.lines():
        print(line)
    if out_json is not None:
        write_json(out_json, result.to_dict())
        print(f"wrote {out_json}")
    if out_gif is not None:
        print(f"wrote {out_gif}")
    return 0 if result.success else NO_SUCCESS


def add_commands(commands) -> None:
    run = commands.add_parser(
        "run",
        help="carry out a command with a trained policy in closed loop, re-planning",
        description="Read and plan COMMAND on the home, carry out its sub-tasks with the "
        "policy, watch each (a step budget from verify's optimum) and re-plan from the "
        "simulator's state when one fails or the world changed. Exit 0 on success, 3 when "
        "the run did not succeed, 2 when the command is refused before anything moves.",
    )
    run.add_argument("run_dir", metavar="RUN_DIR",
                     help="a trained run's folder (with --policy oracle: a run folder or a "
                     "scene, bundled or a file)")  # fmt: skip
    run.add_argument("text", metavar="COMMAND", help="the command in words, in quotes")
    run.add_argument("--scene", help="carry it out in this home instead of the run's")
    run.add_argument("--policy", choices=("trained", "oracle"), default="trained",
                     help="trained: the run's model.zip (default); oracle: the simulator's "
                     "shortest moves (needs no training)")  # fmt: skip
    run.add_argument("--seed", type=SEED, default=0,
                     help="the seed of the agent's start direction where the scene says "
                     "random (default 0)")  # fmt: skip
    run.add_argument("--perturb", type=SEED, metavar="SEED",
                     help="change the world once at a random step: a thing moved or a "
                     "door's state changed, drawn by SEED")  # fmt: skip
    run.add_argument("--max-replans", type=bounded_int(0, 100), default=3,
                     help="re-plans allowed before the run stops (default 3)")  # fmt: skip
    run.add_argument("--json", metavar="OUT", help="write the result (success, steps, "
                     "optimum, replans, the trace) as JSON")  # fmt: skip
    run.add_argument("--gif", metavar="OUT", help="write the run as an animated GIF")
    run.add_argument("--force", action="store_true", help="replace existing --json/--gif files")
    run.set_defaults(run=_cmd_run)
