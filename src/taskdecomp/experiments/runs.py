"""Run folders found by what they ran, never by their names.

Holds:
    identity_key -- a config's identity as one hashable string.
    index_runs -- identity key -> run folder, for every folder with a config.json under a
        folder (one level).
    read_config -- a run folder's config.json, or a RunsError naming it.
    RunsError -- a run folder whose config does not read, or that is in a new run's way.
"""

from __future__ import annotations

import json
from pathlib import Path

from taskdecomp.errors import TaskdecompError
from taskdecomp.train.config import ConfigError, TrainConfig, read_run_config

__all__ = ["RunsError", "identity_key", "index_runs", "read_config"]


class RunsError(TaskdecompError):
    """A run folder that cannot be read, or that stands where a new run must go."""


def identity_key(config: TrainConfig, without: tuple[str, ...] = ()) -> str:
    """The run's identity as a string; with ``without``, its settings less those (a
    variant: the runs of one setting but the seed, whichever preset spells them)."""
    if not without:
        return json.dumps(config.identity(), sort_keys=True)
    identity = {k: v for k, v in config.settings_identity().items() if k not in without}
    return json.dumps(identity, sort_keys=True)


def read_config(run_dir: Path) -> TrainConfig:
    try:
        return read_run_config(run_dir)
    except ConfigError as error:
        raise RunsError(str(error)) from error


def index_runs(runs_dir: str | Path) -> dict[str, Path]:
    """identity key -> folder of each run under ``runs_dir`` (folders without config.json
    are not runs and are left out)."""
    runs_dir = Path(runs_dir)
    index: dict[str, Path] = {}
    if not runs_dir.is_dir():
        return index
    for path in sorted(runs_dir.iterdir()):
        if path.is_dir() and (path / "config.json").is_file():
            index.setdefault(identity_key(read_config(path)), path)
    return index
