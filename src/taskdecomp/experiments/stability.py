"""Whether a run stays solved once it first reaches the threshold.

Holds:
    AfterSolve, after_solve -- one log: the solve (the first update from which success held
        the threshold for HOLD updates), the updates with episodes after it, how many of
        those fell below, the lowest, and the first fall.
    stability_markdown -- per run of the runs trained on past their first solve, and per
        variant, as Markdown tables.
    undone_markdown -- per run of the runs with the solved guard: the updates it undid, the
        longest run of them one after another, the releases.

Why: frames to solve (the first update after which success stays at or above 0.9 to the
end of the log) folds a fall after the first solve into a late solve; a run stopped soon
after its solve cannot show a fall at all. A recommended variant is asked not to fall: this
says, for runs that trained on, whether they did.
"""

from __future__ import annotations

from dataclasses import dataclass

from taskdecomp.experiments.aggregate import RunRecord, run_key
from taskdecomp.train.metrics import SOLVED

__all__ = ["HOLD", "AfterSolve", "after_solve", "stability_markdown", "undone_markdown"]

#: updates in a row at the threshold that make a solve (the studies' stop_when_solved)
HOLD = 50


@dataclass(frozen=True)
class AfterSolve:
    first: int | None  # frames of the solve: the hold's first update (None: never)
    updates: int  # updates with episodes after it
    below: int  # of those, below the threshold
    lowest: float | None  # the lowest success among them (None: none)
    first_fall: int | None  # frames of the first of them below the threshold


def after_solve(rows: list[dict], threshold: float = SOLVED, hold: int = HOLD) -> AfterSolve:
    """``rows`` a training log (updates without episodes are skipped): the solve is the
    first update from which success held ``threshold`` for ``hold`` updates in a row (the
    studies' stop rule), so one lucky early update is not a solve.

    >>> rows = [{"frames": f, "success_rate": s} for f, s in
    ...         [(100, 1.0), (200, 0.2), (300, 0.95), (400, None), (500, 0.9), (600, 0.5)]]
    >>> after_solve(rows, hold=2)
    AfterSolve(first=300, updates=2, below=1, lowest=0.5, first_fall=600)
    """
    rates = [
        (int(r["frames"]), r["success_rate"]) for r in rows if r.get("success_rate") is not None
    ]
    run, start = 0, None
    for i, (_, rate) in enumerate(rates):
        run = run + 1 if rate >= threshold else 0
        if run == hold:
            start = i - hold + 1
            break
    if start is None:
        return AfterSolve(None, 0, 0, None, None)
    later = rates[start + 1 :]
    falls = [frames for frames, rate in later if rate < threshold]
    return AfterSolve(
        rates[start][0],
        len(later),
        len(falls),
        min((rate for _, rate in later), default=None),
        falls[0] if falls else None,
    )


def _k(frames: int | None) -> str:
    return "-" if frames is None else f"{frames / 1000:.1f}k"


def stability_markdown(
    records: list[RunRecord], threshold: float = SOLVED, hold: int = HOLD
) -> str:
    """Per run, and per variant how many solved and never fell below ``threshold`` after."""
    rows: list[str] = []
    variants: dict[str, tuple[int, int, int]] = {}  # label -> (kept, solved, runs)
    for record in sorted(records, key=run_key):
        after = after_solve(record.rows, threshold, hold)
        label = record.config.reward_label
        kept, reached, total = variants.get(label, (0, 0, 0))
        variants[label] = (
            kept + (after.first is not None and after.below == 0),
            reached + (after.first is not None),
            total + 1,
        )
        trained = int(record.rows[-1]["frames"]) if record.rows else 0
        lowest = "-" if after.lowest is None else f"{after.lowest:.2f}"
        rows.append(
            f"| {record.config.scene_label} | {label} | {record.config.seed} | "
            f"{_k(after.first)} | {_k(record.frames_to_solve)} | {after.below} of "
            f"{after.updates} | {lowest} | {_k(after.first_fall)} | {_k(trained)} |"
        )
    lines = [
        f"| scene | variant | seed | solve ({hold} held) | frames to solve | updates "
        f"below {threshold:g} after | lowest after | first fall | trained |",
        "|---|---|---|---|---|---|---|---|---|",
        *rows,
        "",
        f"| variant | runs | solved ({hold} held) | never below {threshold:g} after |",
        "|---|---|---|---|",
    ]
    for label, (kept, reached, total) in sorted(variants.items()):
        lines.append(f"| {label} | {total} | {reached} | {kept} |")
    return "\n".join(lines)


def undone_markdown(records: list[RunRecord]) -> str | None:
    """The table, or None when no run has the guard's ``undone_updates`` in its summary."""
    runs = [r for r in records if r.summary and "undone_updates" in r.summary]
    if not runs:
        return None
    runs.sort(key=run_key)
    lines = [
        "| scene | variant | seed | updates undone | longest run in a row | released |",
        "|---|---|---|---|---|---|",
    ]
    for record in runs:
        summary = record.summary or {}
        undone, longest, run = summary["undone_updates"], 0, 0
        for i, update in enumerate(undone):
            run = run + 1 if i and update == undone[i - 1] + 1 else 1
            longest = max(longest, run)
        released = ", ".join(map(str, summary.get("guard_released", []))) or "-"
        lines.append(
            f"| {record.config.scene_label} | {record.config.reward_label} | "
            f"{record.config.seed} | {len(undone)} | {longest} | {released} |"
        )
    return "\n".join(lines)
