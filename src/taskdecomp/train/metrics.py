"""What a training log says: frames to solve, and the per-update statistics.

Holds:
    LOG_COLUMNS -- the columns of a run's ``log.csv``, one row per update.
    update_row -- one row from the episodes that ended in an update.
    frames_to_solve -- the frames of the first update after which success stays at 0.9 or
        more, on a list of rows.
    read_log -- a run's log.csv as a list of dicts of floats (None for empty cells).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

__all__ = ["LOG_COLUMNS", "SOLVED", "frames_to_solve", "read_log", "solved_for", "update_row"]

LOG_COLUMNS = (
    "update",
    "frames",
    "fps",
    "seconds",
    "episodes",
    "return_mean",
    "return_std",
    "return_min",
    "return_max",
    "length_mean",
    "success_rate",
    "subtasks_mean",
)
#: the success rate an update must hold to count as solved
SOLVED = 0.9


def update_row(update: int, frames: int, fps: float, seconds: float, episodes: list[dict]) -> dict:
    """Statistics of the episodes (Monitor's ``info["episode"]``) that ended in one update."""
    row = {"update": update, "frames": frames, "fps": round(fps, 1), "seconds": round(seconds, 2)}
    row["episodes"] = len(episodes)
    if episodes:
        returns = [e["r"] for e in episodes]
        mean = sum(returns) / len(returns)
        row.update(
            return_mean=round(mean, 4),
            return_std=round(math.sqrt(sum((r - mean) ** 2 for r in returns) / len(returns)), 4),
            return_min=round(min(returns), 4),
            return_max=round(max(returns), 4),
            length_mean=round(sum(e["l"] for e in episodes) / len(episodes), 2),
            success_rate=round(sum(bool(e["success"]) for e in episodes) / len(episodes), 4),
            subtasks_mean=round(sum(e["subtasks_done"] for e in episodes) / len(episodes), 3),
        )
    else:
        row.update(dict.fromkeys(LOG_COLUMNS[5:], None))  # type: ignore[arg-type]
    return row


def frames_to_solve(rows: list[dict], threshold: float = SOLVED) -> int | None:
    """The frames of the first update after which the success rate of the episodes that end
    in each later update stays at or above ``threshold`` to the end of the log (updates in
    which no episode ends are skipped); None for 'never'.

    >>> rows = [{"frames": f, "success_rate": s} for f, s in
    ...         [(100, 0.0), (200, 0.95), (300, 0.5), (400, 0.9), (500, None), (600, 1.0)]]
    >>> frames_to_solve(rows)
    400
    """
    solved_at = None
    for row in rows:
        rate = row.get("success_rate")
        if rate is None:
            continue
        if rate >= threshold:
            if solved_at is None:
                solved_at = row["frames"]
        else:
            solved_at = None
    return solved_at


def solved_for(rows: list[dict], threshold: float = SOLVED) -> int:
    """How many of the last updates with episodes all held the threshold."""
    held = 0
    for row in reversed(rows):
        rate = row.get("success_rate")
        if rate is None:
            continue
        if rate < threshold:
            break
        held += 1
    return held


def read_log(path: str | Path) -> list[dict]:
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    return [
        {k: (float(v) if v not in ("", None) else None) for k, v in row.items()} for row in rows
    ]
