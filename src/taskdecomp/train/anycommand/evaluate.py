"""A run's policy on commands: greedy episodes from every start direction beside verify's
optimum, with no further training.

Holds:
    evaluate_commands -- per command and start direction, the greedy episode's success and
        length over verify's optimum (cut at ``cap`` times it); the totals: success, success
        within 1.2x, mean and largest length over the optimum.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from taskdecomp.train.evaluation import direction_seeds, episode

__all__ = ["WITHIN", "evaluate_commands"]

#: the goal's bound on a greedy episode's length over verify's optimum
WITHIN = 1.2


def evaluate_commands(run_dir: str | Path, commands, model=None, cap: float = 3.0) -> dict:
    """Greedy episodes of the run's policy (``model``, else its model.zip) on ``commands``
    (pairs of words and their Problem, as :func:`~taskdecomp.train.anycommand.sampler.
    draw_problems` gives them), each from every start direction verify has an optimum for,
    cut at ``cap`` times it. Returns the totals and a row per command."""
    from taskdecomp.train.anycommand.run import env_for, load_policy

    if model is None:
        model = load_policy(run_dir)
    rows, ratios, successes, within, episodes = [], [], 0, 0, 0
    for words, problem in commands:
        env = env_for(run_dir, problem.scene, problem.subtasks, problem.task, problem.spec)
        optimum = {d: n for d, n in problem.optimum.items() if n}
        seeds = direction_seeds(env, optimum)
        row = {"command": words, "subtasks": len(problem.subtasks), "episodes": []}
        for direction, best in sorted(optimum.items()):
            success, steps, _ = episode(model, env, seeds[direction], True, int(cap * best))
            episodes += 1
            if success:
                successes += 1
                ratios.append(steps / best)
                within += steps <= WITHIN * best
            row["episodes"].append({"direction": direction, "success": success,
                                    "steps": steps, "optimum": best})  # fmt: skip
        env.close()
        rows.append(row)
    return {
        "commands": len(rows),
        "episodes": episodes,
        "success_rate": round(successes / episodes, 4) if episodes else None,
        "within_rate": round(within / episodes, 4) if episodes else None,
        "length_over_optimum": round(float(np.mean(ratios)), 4) if ratios else None,
        "longest_over_optimum": round(max(ratios), 4) if ratios else None,
        "rows": rows,
    }
