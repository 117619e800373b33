"""Rollouts of a policy beside verify's optimum: the greedy check during training and the
evaluation after it.

Holds:
    episode -- one episode of a model from a seeded reset.
    direction_seeds -- the seeds whose resets face each start direction.
    GreedyCheck -- the greedy episode from each start direction, the check of eval.csv.
    evaluate -- greedy and sampled rollouts of a trained model beside verify's optimum.

Both read the optimum from the run's Problem, so neither searches again.
"""

from __future__ import annotations

import numpy as np
import torch

from taskdecomp.train.config import OPTIMAL_MEASURES, TrainConfig
from taskdecomp.train.envs import env_factory

__all__ = ["GreedyCheck", "direction_seeds", "episode", "evaluate"]


def episode(model, env, seed: int, greedy: bool, limit: int | None = None):
    """One episode from ``env.reset(seed=seed)``: (success, steps, start direction); one cut
    at ``limit`` steps is not a success. SB3's ``predict`` takes the state and the episode
    start for recurrent and feed-forward policies alike (the latter ignore them)."""
    obs, _ = env.reset(seed=seed)
    direction = int(env.unwrapped.agent_dir)
    state, start, done, steps, info = None, np.ones((1,), dtype=bool), False, 0, {}
    while not done:
        action, state = model.predict(obs, state=state, episode_start=start, deterministic=greedy)
        obs, _, terminated, truncated, info = env.step(int(action))
        start = np.zeros((1,), dtype=bool)
        steps += 1
        done = terminated or truncated or (limit is not None and steps >= limit)
    return bool(info.get("success")), steps, direction


def direction_seeds(env, directions, first_seed: int = 10_000) -> dict[int, int]:
    """The first seeds from ``first_seed`` whose reset faces each of ``directions`` (the
    start is the scene's, the direction random): direction -> seed."""
    seeds: dict[int, int] = {}
    for seed in range(first_seed, first_seed + 1000):
        env.reset(seed=seed)
        seeds.setdefault(int(env.unwrapped.agent_dir), seed)
        if set(seeds) >= set(directions):
            break
    return seeds


class GreedyCheck:
    """The greedy (argmax) episode from each start direction of the task, the first seeds
    from 10,000 that draw it: the whole start distribution, since the scene is fixed. An
    episode past twice verify's optimum counts as failed (a greedy policy that long is
    looping), so a check costs at most twice the optimum's steps per direction."""

    def __init__(self, config: TrainConfig, problem, first_seed: int = 10_000) -> None:
        self.env = env_factory(config, problem, evaluation=True)()
        self.optimum = problem.optimum
        self.seeds = direction_seeds(self.env, self.optimum, first_seed)

    def __call__(self, model) -> dict:
        successes, ratios = 0, []
        for direction, optimum in sorted(self.optimum.items()):
            limit = 2 * optimum if optimum else None
            success, steps, _ = episode(model, self.env, self.seeds[direction], True, limit)
            if success:
                successes += 1
                if optimum:
                    ratios.append(steps / optimum)
        return {
            "success_rate": round(successes / len(self.optimum), 4),
            "length_over_optimum": round(float(np.mean(ratios)), 4) if ratios else None,
            "longest_over_optimum": round(max(ratios), 4) if ratios else None,
        }

    @staticmethod
    def near_optimal(result: dict, factor: float, measure: str = "longest") -> bool:
        """Every start succeeded, each within ``factor`` of its optimum (``measure``
        'longest'), or their mean within it ('mean')."""
        ratio = result[OPTIMAL_MEASURES[measure]]
        return result["success_rate"] == 1.0 and ratio is not None and ratio <= factor

    @staticmethod
    def score(result: dict) -> tuple:
        ratio = result["length_over_optimum"]
        return (result["success_rate"], -ratio if ratio is not None else -np.inf)


def evaluate(
    config: TrainConfig,
    model,
    episodes: int,
    problem,
    seed: int = 10_000,
    progress: str | None = None,
) -> dict:
    """Rollouts of the trained policy, greedy (argmax) and sampled (as rl-starter-files'
    evaluate does): success rate and mean length, beside verify's optimum for the same start
    directions (with the sub-tasks when the shield is on, of the goal alone when it is off).
    ``progress``: a bar of that title over the episodes (an episode that fails runs to the
    step limit, so the evaluation of a poor policy takes a while)."""
    env = env_factory(config, problem, evaluation=True)()
    optimum = problem.optimum
    result = {"episodes": episodes, "optimum_by_direction": {str(k): v for k, v in optimum.items()}}
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=2 * episodes, unit="episodes", desc=progress)
    for mode in ("greedy", "sampled"):
        result[mode] = _rollouts(model, env, optimum, episodes, seed, mode == "greedy", bar)
    if bar is not None:
        bar.close()
    env.close()
    return result


def _rollouts(model, env, optimum, episodes: int, seed: int, greedy: bool, bar=None) -> dict:
    successes, lengths, ratios = 0, [], []
    torch.manual_seed(seed)  # sampled actions: the same every evaluation
    for number in range(episodes):
        success, steps, direction = episode(model, env, seed + number, greedy)
        if bar is not None:
            bar.set_postfix_str(f"{'greedy' if greedy else 'sampled'}, {steps} steps")
            bar.update()
        if success:
            successes += 1
            lengths.append(steps)
            if optimum.get(direction):
                ratios.append(steps / optimum[direction])
    return {
        "success_rate": successes / episodes,
        "mean_length": float(np.mean(lengths)) if lengths else None,
        "length_over_optimum": float(np.mean(ratios)) if ratios else None,
    }
