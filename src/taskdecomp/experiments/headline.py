"""The headline of a report: does the trained greedy policy do the task near the optimum?

Holds:
    headline_markdown -- per variant: the runs whose greedy (argmax) policy succeeds in every
        evaluation episode with the mean episode within 1.1x of verify's optimum, the greedy
        success and length over the optimum, and beside them the paper's frames to solve.
    near_optimal_runs -- those runs of a variant, counted.

Why: the paper's "frames to solve" reads the training episodes (sampled actions), so a run
can reach it while its greedy policy never finishes; the headline is what a user gets from
the policy, the frames to solve its cost in the paper's terms.
"""

from __future__ import annotations

import math

from taskdecomp.experiments.aggregate import RunRecord, variants
from taskdecomp.experiments.kept import NEAR

__all__ = ["headline_markdown", "near_optimal_runs"]


def _greedy(record: RunRecord) -> dict | None:
    evaluation = (record.summary or {}).get("evaluation") or {}
    return evaluation.get("greedy")


def near_optimal_runs(runs: list[RunRecord], factor: float = NEAR) -> int:
    """How many of ``runs`` have a greedy evaluation with every episode a success and the
    mean length within ``factor`` of the optimum."""
    count = 0
    for record in runs:
        greedy = _greedy(record)
        ratio = greedy.get("length_over_optimum") if greedy else None
        count += bool(greedy and greedy["success_rate"] == 1.0 and ratio and ratio <= factor)
    return count


def _mean(values: list[float]) -> str:
    return f"{sum(values) / len(values):.2f}" if values else "-"


def headline_markdown(records: list[RunRecord]) -> str | None:
    """The headline table, or None when no run has a greedy evaluation (none finished)."""
    rows = []
    for scene, reward, runs in variants(records):
        evaluated = [r for r in runs if _greedy(r)]
        if not evaluated:
            continue
        greedy = [_greedy(r) for r in evaluated]
        success = [g["success_rate"] for g in greedy if g]
        ratios = [g["length_over_optimum"] for g in greedy if g and g.get("length_over_optimum")]
        solve = sorted(math.inf if r.frames_to_solve is None else r.frames_to_solve for r in runs)
        median = solve[(len(solve) - 1) // 2]
        frames = "never" if math.isinf(median) else f"{median / 1000:.1f}k"
        rows.append(
            f"| {scene} | {reward} | **{near_optimal_runs(evaluated)}/{len(evaluated)}** | "
            f"{_mean(success)} | {_mean(ratios)} | {frames} |"
        )
    if not rows:
        return None
    return "\n".join([
        f"| scene | variant | greedy near-optimal (every episode, within {NEAR}x) | greedy "
        "success | greedy length / optimum | frames to solve, median (the paper's) |",
        "|---|---|---|---|---|---|",
        *rows,
    ])  # fmt: skip
