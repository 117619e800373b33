"""What the home preset's greedy checks (one every 10 updates, ``--eval-interval 10``) cost
beside the training they interleave with, on houses of the study and the held-out one.

Per scene: the seconds of one greedy check (an episode from every start direction) of a
fresh policy, which runs every episode to the check's limit of twice verify's optimum: a
check's worst case (a policy that succeeds stops sooner); the seconds of 10 updates of the
home preset from that fresh policy (Table A2: 16 envs x 128 frames); the check's share of
the 10 updates' time.

    python bench/greedy_checks.py [--repeats 3]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from taskdecomp.problem import resolve
from taskdecomp.train.evaluation import GreedyCheck
from taskdecomp.train.presets import preset_config
from taskdecomp.train.trainer import _new_model

ROOT = Path(__file__).parents[1]
SCENES = [
    "docs/results/houses/scenes/house4.yaml",
    "docs/results/houses/scenes/house8-two.yaml",
    "docs/results/houses/scenes/house16-two.yaml",
    "bench/scenes/four_rooms.yaml",
]
UPDATES = 10


def timed(job, *args) -> float:
    start = time.perf_counter()
    job(*args)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    print(f"greedy checks beside {UPDATES} updates of the home preset (Table A2, 1 torch "
          f"thread), median of {args.repeats} repeats")  # fmt: skip
    print(f"  {'scene':<12} {'optimum':>8} {'check steps':>12} {'check':>8} "
          f"{f'{UPDATES} updates':>11} {'share':>7}")  # fmt: skip
    for scene in SCENES:
        config = preset_config(scene=str(ROOT / scene), eval_episodes=0)
        problem = resolve(config)
        check = GreedyCheck(config, problem)
        model = _new_model(config, problem)
        fresh = statistics.median(timed(check, model) for _ in range(args.repeats))
        training = timed(model.learn, UPDATES * config.frames_per_update)
        optima = [value for value in problem.optimum.values() if value]
        optimum, steps = statistics.mean(optima), 2 * sum(optima)
        print(f"  {Path(scene).stem:<12} {optimum:>8.1f} {steps:>12} {fresh:>7.2f}s "
              f"{training:>10.1f}s {fresh / training:>6.1%}")  # fmt: skip
        model.get_env().close()


if __name__ == "__main__":
    main()
