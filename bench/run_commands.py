"""The closed-loop executor with the oracle over a set of commands: success, steps, verify's
optimum and re-plans, each command as it is and with one change of the world.

Each command is carried out by ``taskdecomp.run`` with ``policy="oracle"`` (the simulator's
shortest moves to each sub-task's target, greedy drops) on a bundled scene or a hand-drawn
home: once unperturbed, then once per perturbation seed (``--perturb SEED``: a thing moved or
a door's state changed at a random step, among the changes after which a plan exists). The
oracle is the loop's upper bound: what is measured is the loop (plans, budgets, re-plans),
not a trained policy. Steps over the optimum: the oracle's greedy navigation and drops
against verify's shortest solution; a perturbed run's optimum is the first plan's, so a
change that does the robot's work (a door opened) can make it shorter than that.

    python bench/run_commands.py [--seeds N]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import taskdecomp

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "bench" / "scenes"
HOMES = ROOT / "tests" / "data" / "homes"

#: (scene, command): the bundled scenes, then homes drawn by hand
COMMANDS = [
    ("easy", "put the apple on the table"),
    ("medium", "put the apple on the table"),
    ("medium", "could you take the apple out of the fridge and put it on the table"),
    ("hard", "put the apple on the table"),
    ("hard", "put the key in the fridge"),
    (str(HOMES / "ball_before_door.yaml"), "put the cup on the table"),
    (str(HOMES / "ball_before_door.yaml"), "put the ball on the shelf"),
    (str(SCENES / "four_rooms.yaml"), "put the book on the desk"),
    (str(SCENES / "four_rooms.yaml"), "put the mug on the shelf, then the ball on the table"),
    (str(SCENES / "four_rooms.yaml"), "put the ball in the drawer"),
    (str(SCENES / "apartment.yaml"), "put the mug in the dishwasher"),
    (str(SCENES / "apartment.yaml"), "put the towel in the cabinet"),
    (
        str(SCENES / "apartment.yaml"),
        "first put the mug in the dishwasher, then put the book on the shelf",
    ),  # fmt: skip
    (str(HOMES / "flat.yaml"), "put the lamp on the bookshelf"),
]


def _name(scene: str) -> str:
    return Path(scene).stem if scene.endswith(".yaml") else scene


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5, help="perturbation seeds per command")
    args = parser.parse_args()
    print(f"oracle policy, {len(COMMANDS)} commands, unperturbed and {args.seeds} "
          f"perturbation seeds each (taskdecomp {taskdecomp.__version__})")  # fmt: skip
    print(f"{'scene':<17} {'command':<62} {'ok':>3} {'steps':>5} {'opt':>4} {'x opt':>5} "
          f"{'re':>3} | {'perturbed ok':>12} {'re-plans':>8} {'s':>5}")  # fmt: skip
    plain, perturbed = [], []
    for scene, command in COMMANDS:
        start = time.perf_counter()
        result = taskdecomp.run(None, command, scene=scene, policy="oracle")
        plain.append(result)
        runs = [taskdecomp.run(None, command, scene=scene, policy="oracle", perturb=seed)
                for seed in range(args.seeds)]  # fmt: skip
        perturbed += runs
        ok = sum(r.success for r in runs)
        replans = statistics.mean(r.replans for r in runs) if runs else 0.0
        seconds = time.perf_counter() - start
        text = command if len(command) <= 62 else command[:59] + "..."
        print(f"{_name(scene):<17} {text:<62} {'yes' if result.success else 'no':>3} "
              f"{result.steps:>5} {result.optimum:>4} {result.over_optimum:>5.2f} "
              f"{result.replans:>3} | {f'{ok}/{len(runs)}':>12} {replans:>8.1f} "
              f"{seconds:>5.1f}")  # fmt: skip
        for run in runs:
            if not run.success:
                print(f"    not done with a perturbation: {'; '.join(run.events)}")
    ratios = [r.over_optimum for r in plain if r.success]
    print(f"unperturbed: {sum(r.success for r in plain)}/{len(plain)} succeed, steps over "
          f"the optimum mean {statistics.mean(ratios):.2f}, max {max(ratios):.2f}; "
          f"{sum(r.steps == r.optimum for r in plain)} at the optimum")  # fmt: skip
    changed = [r for r in perturbed if r.replans]
    print(f"perturbed: {sum(r.success for r in perturbed)}/{len(perturbed)} succeed "
          f"({sum(r.success for r in changed)}/{len(changed)} of those re-planned), "
          f"{statistics.mean(r.replans for r in perturbed):.2f} re-plans a run")  # fmt: skip


if __name__ == "__main__":
    main()
