"""Run folders as ``train`` writes them, for the tests of what reads them (no model); a
log's columns that a seed fixes; a training killed while it writes a checkpoint."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from taskdecomp.train.config import TrainConfig
from taskdecomp.train.metrics import LOG_COLUMNS

#: columns that depend on the machine's speed, not on the seed
TIMING_COLUMNS = ("fps", "seconds")


def write_run(runs: Path, config: TrainConfig, rates, seconds_per_update: int = 1) -> Path:
    """``runs/<run name>`` with config.json and a log of one update per rate (success
    ``rate`` of 4 episodes, return ``rate``, 2048 frames and ``seconds_per_update`` each)."""
    run = runs / config.run_name
    run.mkdir(parents=True)
    (run / "config.json").write_text(json.dumps(config.to_dict()))
    with open(run / "log.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, LOG_COLUMNS)
        writer.writeheader()
        for update, rate in enumerate(rates, 1):
            writer.writerow({"update": update, "frames": 2048 * update, "fps": 1000,
                             "seconds": seconds_per_update * update, "episodes": 4,
                             "return_mean": rate, "success_rate": rate})  # fmt: skip
    return run


def seed_columns(path: Path) -> list[dict]:
    """log.csv without the columns that depend on the machine's speed."""
    with open(path, newline="") as handle:
        return [
            {k: v for k, v in row.items() if k not in TIMING_COLUMNS}
            for row in csv.DictReader(handle)
        ]


def train_killed_writing(
    config: TrainConfig, run_dir: Path, stem: str, monkeypatch, torn: bool = False
) -> None:
    """``train(config, run_dir)`` killed (KeyboardInterrupt) as it writes checkpoint
    ``stem``'s state (its .json, written after its arrays), leaving half a file beside it
    when ``torn``."""
    import taskdecomp.train.checkpoint as checkpoint
    from taskdecomp.train.trainer import train

    real = checkpoint.write_atomically

    def dying(path, write):
        if path.name == f"{stem}.json":
            if torn:
                (path.parent / f".{stem}.json.torn").write_bytes(b'{"format": 2, "upd')
            raise KeyboardInterrupt
        return real(path, write)

    monkeypatch.setattr(checkpoint, "write_atomically", dying)
    with pytest.raises(KeyboardInterrupt):
        train(config, run_dir, progress=False)
    monkeypatch.setattr(checkpoint, "write_atomically", real)


def published_run_name(folder: Path, config=None) -> str:
    """The name the project gives the published run in ``folder``: an any-command run's
    (its anycommand.json beside config.json: taskdecomp.train.anycommand.run_name), else its
    config's ``run_name``; ``config``: the run's config as read (or read here)."""
    from taskdecomp.train.anycommand.run import AnyCommand, run_name
    from taskdecomp.train.config import read_run_config

    config = config if config is not None else read_run_config(folder)
    kept = folder / "anycommand.json"
    if not kept.is_file():
        return config.run_name
    data = json.loads(kept.read_text())["any_command"]
    lists = {key: tuple(data[key]) for key in ("scenes", "held_out_scenes")}
    return run_name(config, AnyCommand(**{**data, **lists}))
