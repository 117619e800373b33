"""Run folders as ``train`` writes them, for the tests of what reads them (no model)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

from taskdecomp.train.config import TrainConfig
from taskdecomp.train.metrics import LOG_COLUMNS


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
