"""From run folders to the figures: frames to solve per run, median and range over seeds.

Holds:
    RunRecord, collect -- every run under a folder (config, log, summary).
    summarize -- one row per (scene, reward variant): frames to solve per seed, median and
        range, final success, learned episode length (greedy and sampled) over verify's
        optimum.
    markdown_table -- those rows as the README's table.
"""

from __future__ import annotations

import json
import math
import statistics
from dataclasses import dataclass, field
from pathlib import Path

from taskdecomp.train.config import TrainConfig
from taskdecomp.train.metrics import frames_to_solve, read_log

__all__ = ["SCENE_ORDER", "RunRecord", "collect", "markdown_table", "scene_key", "summarize"]

#: the paper's scenes in its order; any other scene comes after, by name
SCENE_ORDER = {"easy": 0, "medium": 1, "hard": 2}


def scene_key(scene: str) -> tuple:
    return (SCENE_ORDER.get(scene, len(SCENE_ORDER)), scene)


@dataclass
class RunRecord:
    path: Path
    config: TrainConfig
    rows: list[dict]
    summary: dict | None
    checks: list[dict] = field(default_factory=list)  # eval.csv: the greedy checks, if any

    @property
    def frames_to_solve(self) -> int | None:
        return frames_to_solve(self.rows)


def collect(runs_dir: str | Path) -> list[RunRecord]:
    records = []
    for path in sorted(Path(runs_dir).iterdir()):
        if not (path / "config.json").is_file() or not (path / "log.csv").is_file():
            continue
        config = TrainConfig.from_dict(json.loads((path / "config.json").read_text()), str(path))
        summary_path = path / "summary.json"
        summary = json.loads(summary_path.read_text()) if summary_path.is_file() else None
        checks = read_log(path / "eval.csv") if (path / "eval.csv").is_file() else []
        records.append(RunRecord(path, config, read_log(path / "log.csv"), summary, checks))
    return records


def _frames(value: float) -> str:
    return "never" if math.isinf(value) else f"{value / 1000:.1f}k"


def summarize(records: list[RunRecord]) -> list[dict]:
    groups: dict[tuple[str, str], list[RunRecord]] = {}
    for record in records:
        groups.setdefault((record.config.scene_label, record.config.reward_label), []).append(
            record
        )
    table = []
    for (scene, reward), runs in sorted(
        groups.items(), key=lambda g: (*scene_key(g[0][0]), g[0][1])
    ):
        runs.sort(key=lambda r: r.config.seed)
        solved = [r.frames_to_solve for r in runs]
        values = sorted(math.inf if s is None else s for s in solved)
        finished = [r for r in runs if r.summary]
        evaluations = [r.summary["evaluation"] for r in finished if r.summary.get("evaluation")]
        ratios = _present(e["sampled"].get("length_over_optimum") for e in evaluations)
        greedy_ratios = _present(e["greedy"].get("length_over_optimum") for e in evaluations)
        greedy = [e["greedy"]["success_rate"] for e in evaluations]
        finals = [
            r.summary["final_success_rate"]
            for r in finished
            if r.summary["final_success_rate"] is not None
        ]
        table.append(
            {
                "scene": scene,
                "reward": reward,
                "seeds": [r.config.seed for r in runs],
                "finished": len(finished),
                "frames_to_solve": solved,
                "median": statistics.median_low(values) if values else None,
                "range": (values[0], values[-1]) if values else None,
                "solved": sum(s is not None for s in solved),
                "final_success": statistics.fmean(finals) if finals else None,
                "greedy_success": statistics.fmean(greedy) if greedy else None,
                "length_over_optimum": statistics.fmean(ratios) if ratios else None,
                "greedy_length_over_optimum": statistics.fmean(greedy_ratios)
                if greedy_ratios
                else None,
                "max_frames": max(int(r.rows[-1]["frames"]) for r in runs if r.rows)
                if any(r.rows for r in runs)
                else 0,
            }
        )
    return table


def _present(values) -> list[float]:
    return [v for v in values if v]


def markdown_table(table: list[dict]) -> str:
    lines = [
        "| scene | reward | seeds | solved | frames to solve, median (range) | final success | "
        "greedy success | greedy length / optimum | sampled length / optimum |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for row in table:
        median = _frames(row["median"]) if row["median"] is not None else "-"
        low, high = row["range"] or (None, None)
        spread = (
            f" ({_frames(low)}-{_frames(high)})"
            if low is not None and len(row["seeds"]) > 1
            else ""
        )
        unfinished = (
            ""
            if row["finished"] == len(row["seeds"])
            else f", {len(row['seeds']) - row['finished']} running"
        )
        fmt = lambda v, spec: "-" if v is None else format(v, spec)  # noqa: E731
        lines.append(
            f"| {row['scene']} | {row['reward']} | {len(row['seeds'])}{unfinished} | "
            f"{row['solved']}/{len(row['seeds'])} | {median}{spread} | "
            f"{fmt(row['final_success'], '.2f')} | "
            f"{fmt(row['greedy_success'], '.2f')} | "
            f"{fmt(row['greedy_length_over_optimum'], '.2f')} | "
            f"{fmt(row['length_over_optimum'], '.2f')} |"
        )
    return "\n".join(lines)
