"""Publishing an experiment: the compact per-run logs a report is rebuilt from.

Holds:
    compact_copy -- config.json, problem.json, log.csv, summary.json and, where the run
        checked its greedy policy, eval.csv of every finished run (and the model of each
        scene's dense seed-1 run, for the GIF) into a folder that can be committed;
        ``taskdecomp report`` rebuilds the table and plots from it.
"""

from __future__ import annotations

import shutil
from collections.abc import Collection
from pathlib import Path

from taskdecomp.experiments.aggregate import collect
from taskdecomp.experiments.runs import identity_key
from taskdecomp.files import write_atomically

__all__ = ["compact_copy"]

FILES = ("config.json", "log.csv", "summary.json")
OPTIONAL_FILES = ("eval.csv", "problem.json")


def _copy(source: Path, target: Path) -> None:
    """A whole copy or none (a kill midway leaves the old file)."""
    write_atomically(target, lambda tmp: shutil.copy2(source, tmp))


def compact_copy(
    runs_dir: str | Path, dest: str | Path, keys: Collection[str] | None = None
) -> int:
    """Copy the compact logs (of the runs whose identity keys are ``keys``, or all) into
    folders of the same names; returns how many."""
    dest = Path(dest)
    count = 0
    if not Path(runs_dir).is_dir():
        return 0
    for record in collect(runs_dir):
        if record.summary is None or (keys is not None and identity_key(record.config) not in keys):
            continue
        target = dest / record.path.name
        target.mkdir(parents=True, exist_ok=True)
        for name in FILES:
            _copy(record.path / name, target / name)
        for name in OPTIONAL_FILES:
            if (record.path / name).is_file():
                _copy(record.path / name, target / name)
        config = record.config
        if (
            config.reward_label in ("dense", "dense-nav")
            and config.seed == 1
            and (record.path / "model.zip").is_file()
        ):
            _copy(record.path / "model.zip", target / "model.zip")
        count += 1
    return count
