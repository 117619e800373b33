"""From run folders to the figures: frames to solve per run, median and range over seeds.

Holds:
    RunRecord, collect -- every run under a folder (config, log, summary).
    variants -- the runs of each variant (settings that differ in the seed alone), named.
    summarize -- one row per variant (runs whose settings differ in the seed alone): frames
        to solve per seed, median and range, final success, learned episode length (greedy
        and sampled) over verify's optimum. Rows are named by scene and reward label; two
        variants that share those names are told apart by the settings they differ in.
    markdown_table -- those rows as the README's table.
"""

from __future__ import annotations

import csv
import json
import math
import statistics
from dataclasses import dataclass, field
from pathlib import Path

from taskdecomp.experiments.runs import RunsError, identity_key, read_config
from taskdecomp.train.config import TrainConfig
from taskdecomp.train.metrics import frames_to_solve, read_log

__all__ = [
    "SCENE_ORDER",
    "RunRecord",
    "collect",
    "markdown_table",
    "run_key",
    "scene_key",
    "summarize",
    "variants",
]

#: the paper's scenes in its order; any other scene comes after, by name
SCENE_ORDER = {"easy": 0, "medium": 1, "hard": 2}


def scene_key(scene: str) -> tuple:
    return (SCENE_ORDER.get(scene, len(SCENE_ORDER)), scene)


def run_key(record: RunRecord) -> tuple:
    """The order of a report's per-run tables: scene, variant, seed."""
    return (scene_key(record.config.scene_label), record.config.reward_label, record.config.seed)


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


def collect(runs_dir: str | Path, skipped: list[str] | None = None) -> list[RunRecord]:
    """The runs under ``runs_dir``. A run with a damaged file (config.json, summary.json,
    log.csv, eval.csv) raises RunsError naming it, or with ``skipped`` is
    left out and named there."""
    records = []
    for path in sorted(Path(runs_dir).iterdir()):
        if not (path / "config.json").is_file() or not (path / "log.csv").is_file():
            continue
        try:
            records.append(_record(path))
        except RunsError as error:
            if skipped is None:
                raise
            skipped.append(str(error))
    return records


def _record(path: Path) -> RunRecord:
    config = read_config(path)
    summary_path = path / "summary.json"
    summary = None
    if summary_path.is_file():
        try:
            summary = json.loads(summary_path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, ValueError) as error:
            raise RunsError(f"{summary_path}: not a readable summary JSON ({error})") from error
        if not isinstance(summary, dict):
            raise RunsError(f"{summary_path}: not a summary (a JSON object)")
    checks = _log(path / "eval.csv", EVAL_READ) if (path / "eval.csv").is_file() else []
    return RunRecord(path, config, _log(path / "log.csv", LOG_READ), summary, checks)


#: the columns of log.csv and eval.csv that reports read
LOG_READ = ("update", "frames", "return_mean", "success_rate")
EVAL_READ = ("update", "frames", "success_rate", "length_over_optimum", "longest_over_optimum")


def _log(path: Path, columns: tuple[str, ...]) -> list[dict]:
    """A run's CSV log, every value a number (or empty), with ``columns``."""
    try:
        rows = read_log(path)
        with open(path, newline="", encoding="utf-8") as handle:
            header = next(csv.reader(handle), [])
    except (OSError, UnicodeDecodeError, ValueError, TypeError, csv.Error) as error:
        raise RunsError(f"{path}: not a readable log ({error})") from error
    missing = [c for c in columns if c not in header]
    if missing:
        raise RunsError(f"{path}: not a run's log (no column {', '.join(missing)})")
    return rows


def _frames(value: float) -> str:
    return "never" if math.isinf(value) else f"{value / 1000:.1f}k"


def _names(groups: dict[str, list[RunRecord]]) -> dict[str, tuple[str, str]]:
    """variant key -> (scene, reward) as the table shows them; where two variants share
    both, each reward name gains the settings that set it apart ('dense [frames=4096]'), and
    two scene files of one stem their hashes."""
    names = {
        key: (runs[0].config.scene_label, runs[0].config.reward_label)
        for key, runs in groups.items()
    }
    clashes: dict[tuple[str, str], list[str]] = {}
    for key, name in names.items():
        clashes.setdefault(name, []).append(key)
    for (scene, reward), keys in clashes.items():
        if len(keys) == 1:
            continue
        identities = {key: groups[key][0].config.settings_identity() for key in keys}
        differing = sorted(
            {f for key in keys for f, v in identities[key].items() if f != "seed"
             and any(identities[other].get(f) != v for other in keys)}
        )  # fmt: skip
        for key in keys:
            parts = [
                f"{f}={identities[key][f] if f != 'scene_sha256' else identities[key][f][:8]}"
                for f in differing
            ]
            names[key] = (scene, f"{reward} [{', '.join(parts)}]")
    return names


def variants(records: list[RunRecord]) -> list[tuple[str, str, list[RunRecord]]]:
    """(scene, reward as the table names them, the runs by seed) per variant, in the
    table's order."""
    groups: dict[str, list[RunRecord]] = {}
    for record in records:
        groups.setdefault(identity_key(record.config, without=("seed",)), []).append(record)
    names = _names(groups)
    ordered = sorted(groups.items(), key=lambda g: (*scene_key(names[g[0]][0]), names[g[0]][1]))
    return [(*names[key], sorted(runs, key=lambda r: r.config.seed)) for key, runs in ordered]


def summarize(records: list[RunRecord]) -> list[dict]:
    table = []
    for scene, reward, runs in variants(records):
        solved = [r.frames_to_solve for r in runs]
        values = sorted(math.inf if s is None else s for s in solved)
        summaries = [r.summary for r in runs if r.summary]
        finished = summaries
        evaluations = [s["evaluation"] for s in summaries if s.get("evaluation")]
        ratios = _present(e["sampled"].get("length_over_optimum") for e in evaluations)
        greedy_ratios = _present(e["greedy"].get("length_over_optimum") for e in evaluations)
        greedy = [e["greedy"]["success_rate"] for e in evaluations]
        finals = [s["final_success_rate"] for s in summaries if s["final_success_rate"] is not None]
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
            if low is not None and high is not None and len(row["seeds"]) > 1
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
