"""The policy a run keeps, beside its last update's, for runs that keep their best greedy
check (``keep_best``).

Holds:
    kept_markdown -- per run: the check kept (its update; the mean and the longest greedy
        episode over verify's optimum, one episode from each start direction; a run none of
        whose checks succeeded from any start keeps its last update's policy), the greedy
        evaluation of the kept policy (model.zip) and of the last update's
        (last_model.zip), each as success and the mean greedy episode over the optimum; per
        variant, the runs whose greedy policy succeeds from every start within 1.1x of the
        optimum, kept (by the evaluation, by the check) and last.

Why: with keep_best the report's greedy columns are the kept policy's; this says what the
choice changed, run by run.
"""

from __future__ import annotations

from taskdecomp.experiments.aggregate import RunRecord, run_key

__all__ = ["NEAR", "kept_markdown"]

#: a greedy policy near-optimal: its mean episode within this factor of verify's optimum
NEAR = 1.1


def kept_markdown(records: list[RunRecord]) -> str | None:
    """The tables, or None when no run kept its best check and evaluated both policies."""
    runs = [r for r in records if r.summary and "evaluation_last" in r.summary]
    if not runs:
        return None
    # the training's measure of near-optimal (its import brings torch: only when needed)
    from taskdecomp.train.evaluation import GreedyCheck

    runs.sort(key=run_key)
    lines = [
        "| scene | variant | seed | check kept (update) | check: mean / optimum | check: "
        "longest / optimum | kept: greedy success | kept: greedy / optimum | last: greedy "
        "success | last: greedy / optimum |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    near: dict[str, list[int]] = {}
    for record in runs:
        summary = record.summary or {}
        kept, last = summary["evaluation"]["greedy"], summary["evaluation_last"]["greedy"]
        check = summary["best"]
        update = (
            "none succeeded: the last update's"
            if summary.get("kept") == "last update"
            else check["update"]
        )
        lines.append(
            f"| {record.config.scene_label} | {record.config.reward_label} | "
            f"{record.config.seed} | {update} | {_ratio(check['length_over_optimum'])} "
            f"| {_ratio(check.get('longest_over_optimum'))} | {_cells(kept)} | {_cells(last)} |"
        )
        counts = near.setdefault(record.config.reward_label, [0, 0, 0, 0])
        counts[0] += 1
        for index, greedy in enumerate((kept, check, last), 1):
            counts[index] += GreedyCheck.near_optimal(greedy, NEAR, "mean")
    lines += [
        "",
        f"| variant | runs | kept: every start, within {NEAR}x | by the check | last: every "
        f"start, within {NEAR}x |",
        "|---|---|---|---|---|",
    ]
    for label, counts in sorted(near.items()):
        lines.append(f"| {label} | " + " | ".join(map(str, counts)) + " |")
    return "\n".join(lines)


def _ratio(ratio: float | None) -> str:
    return f"{ratio:.3f}" if ratio is not None else "-"


def _cells(greedy: dict) -> str:
    return f"{greedy['success_rate']:.2f} | {_ratio(greedy.get('length_over_optimum'))}"
