"""Step rate of the medium scene env beside stock MiniGrid-DoorKey-6x6-v0, in one run; and
what a task with time costs (its automaton on every step, and the constraint shield's
snapshot under the dense reward).

Random actions, observations included, resets on episode end. Each env is measured in
alternating rounds so that machine noise falls on both alike; the best round of each is kept.

    python bench/step_rate.py [--steps 20000] [--rounds 5]
"""

from __future__ import annotations

import argparse
import platform
import time

import gymnasium as gym
import minigrid
import numpy as np

import taskdecomp  # noqa: F401  (registers taskdecomp/Medium-v0)


def steps_per_second(env: gym.Env, steps: int, seed: int) -> float:
    actions = np.random.default_rng(seed).integers(0, env.action_space.n, size=steps)
    env.reset(seed=seed)
    start = time.perf_counter()
    for action in actions:
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000, help="steps per round")
    parser.add_argument("--rounds", type=int, default=5, help="alternating rounds per env")
    args = parser.parse_args()
    keep_open = "put the apple on the table without closing the door"
    envs = {
        "taskdecomp/Medium-v0": gym.make("taskdecomp/Medium-v0"),
        "MiniGrid-DoorKey-6x6-v0": gym.make("MiniGrid-DoorKey-6x6-v0"),
        "Medium-v0, a spec": gym.make("taskdecomp/Medium-v0", task=keep_open),
        "Medium-Dense-v0": gym.make("taskdecomp/Medium-Dense-v0"),
        "Medium-Dense-v0, a spec": gym.make("taskdecomp/Medium-Dense-v0", task=keep_open),
    }
    best = dict.fromkeys(envs, 0.0)
    for round_index in range(args.rounds):
        for name, env in envs.items():
            best[name] = max(best[name], steps_per_second(env, args.steps, seed=round_index))
    print(
        f"step rate, random actions, observations included: {args.steps} steps x "
        f"{args.rounds} rounds, best round (python {platform.python_version()}, "
        f"minigrid {minigrid.__version__})"
    )
    for name, rate in best.items():
        print(f"  {name:<26} {rate:>10,.0f} steps/s")
    ratio = best["taskdecomp/Medium-v0"] / best["MiniGrid-DoorKey-6x6-v0"]
    print(f"  ratio medium / DoorKey-6x6: {ratio:.2f} (goal >= 1.0)")
    print(f"  (the spec: '{keep_open}', a constraint the shield keeps)")
    for plain in ("taskdecomp/Medium-v0", "Medium-Dense-v0"):
        timed = best[plain.replace("taskdecomp/", "") + ", a spec"]
        print(f"  {plain} with the spec: {timed / best[plain]:.2f} of its rate")


if __name__ == "__main__":
    main()
