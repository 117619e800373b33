"""verify's time and states explored (Theorem 1's product search) on the bundled scenes and on
rows of 2-16 rooms, and the reward wrapper's step-rate overhead over the bare scene env.

    python bench/verify_reward.py [--rows 2 4 8 16] [--steps 10000] [--rounds 12]
"""

from __future__ import annotations

import argparse
import time

from step_rate import steps_per_second  # bench/step_rate.py, beside this file
from taskdecomp.planner import make_plan
from taskdecomp.reward import make_reward_env
from taskdecomp.scene import load_scene, parse_scene
from taskdecomp.scene.generate import row_of_rooms
from taskdecomp.simulator import make_env
from taskdecomp.task import default_task
from taskdecomp.verify import SceneDFA, Solution, solve


def search_figures(scene) -> str:
    """Product search (sub-tasks, shield) and goal-only search from every start direction."""
    task = default_task(scene)
    subtasks = make_plan(scene, [task], learn=False).subtasks
    dfa = SceneDFA(scene, task)
    columns = []
    for constrained in (subtasks, None):
        started, states, lengths = time.perf_counter(), 0, []
        for start in dfa.start_states():
            solution = solve(dfa, start, constrained)
            states += solution.states_explored
            if not isinstance(solution, Solution):
                return f"search failed: {solution.reason}"
            lengths.append(solution.length)
        seconds = time.perf_counter() - started
        columns.append(
            f"{seconds * 1000:>9.1f} ms {states:>9,} {min(lengths):>4}-{max(lengths):<4}"
        )
    return "   ".join(columns)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, nargs="*", default=[2, 4, 8, 16])
    parser.add_argument("--steps", type=int, default=10000)
    parser.add_argument("--rounds", type=int, default=12)
    args = parser.parse_args()
    header = f"{'time':>12} {'states':>9} {'length':>9}"
    print("Theorem 1 search from every start direction, sub-tasks of the exact search's plan:")
    print("  with sub-tasks and shield | the goal alone")
    print(f"  {'scene':<8} {header}   {header}")
    for name in ("easy", "medium", "hard"):
        print(f"  {name:<8} {search_figures(load_scene(name))}")
    for rooms in args.rows:
        print(f"  {f'row{rooms}':<8} {search_figures(parse_scene(row_of_rooms(rooms)))}")
    envs = {
        "bare medium env": make_env("medium"),
        "dense + shield": make_reward_env("medium", reward="dense"),
        "dense, no shield": make_reward_env("medium", reward="dense", shield=False),
        "sparse": make_reward_env("medium", reward="sparse"),
        "potential": make_reward_env("medium", reward="potential"),
        "dense, no shield, navigation": make_reward_env(
            "medium", reward="dense", shield=False, navigation=True
        ),
        "dense, no shield, idle penalty": make_reward_env(
            "medium", reward="dense", shield=False, idle_penalty=0.1
        ),
    }
    best = dict.fromkeys(envs, 0.0)
    for round_index in range(args.rounds):
        for label, env in envs.items():
            best[label] = max(best[label], steps_per_second(env, args.steps, round_index))
    print(f"reward wrapper step rate on medium, random actions ({args.steps} steps x "
          f"{args.rounds} rounds, best round; goal: overhead < 10%;")  # fmt: skip
    print("  the shield skips the observation of a step it blocks, so it can beat the bare env)")
    bare = best["bare medium env"]
    for label, rate in best.items():
        overhead = "" if label.startswith("bare") else f"  overhead {100 * (bare / rate - 1):.1f}%"
        print(f"  {label:<28} {rate:>10,.0f} steps/s{overhead}")


if __name__ == "__main__":
    main()
