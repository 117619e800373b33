"""Experiments as data: a grid of scenes x rewards x shields x seeds -> training runs.

Holds:
    Grid -- the grid and the settings every run shares, from flags or a small YAML file.
    load_grid -- a YAML grid file, checked field by field.
"""

from __future__ import annotations

import dataclasses
import difflib
import itertools
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from taskdecomp.errors import TaskdecompError
from taskdecomp.train.config import TrainConfig

__all__ = ["Grid", "GridError", "load_grid"]


class GridError(TaskdecompError):
    """A grid file or flag that names no valid run."""


@dataclass(frozen=True)
class Grid:
    """Every combination of scenes, rewards, shields and seeds; ``settings`` are TrainConfig
    fields shared by all runs (frames, algorithm, ...). A shield of None is the reward's own."""

    scenes: tuple[str, ...] = ("medium",)
    rewards: tuple[str, ...] = ("dense", "sparse")
    shields: tuple[bool | None, ...] = (None,)
    seeds: tuple[int, ...] = (1,)
    settings: dict = field(default_factory=dict)

    def configs(self) -> list[TrainConfig]:
        configs, names = [], set()
        for scene, reward, shield, seed in itertools.product(
            self.scenes, self.rewards, self.shields, self.seeds
        ):
            config = TrainConfig(
                scene=scene, reward=reward, shield=shield, seed=seed, **self.settings
            ).check()
            if config.run_name not in names:  # shield None and the default are one run
                names.add(config.run_name)
                configs.append(config)
        return configs


def load_grid(path: str | Path) -> Grid:
    """A grid file:

    scenes: [medium, hard]
    rewards: [dense, sparse]
    shields: [default, true, false]   # default: the reward's own
    seeds: [1, 2, 3]
    settings: {frames: 614400}
    """
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as error:
        raise GridError(f"{path}: not a readable YAML grid ({error})") from error
    if not isinstance(data, dict):
        raise GridError(f"{path}: a grid is a mapping of scenes, rewards, shields, seeds, settings")
    known = [f.name for f in dataclasses.fields(Grid)]
    for key in data:
        if key not in known:
            close = difflib.get_close_matches(str(key), known, n=1)
            hint = f" Did you mean '{close[0]}'?" if close else ""
            raise GridError(f"{path}: unknown field '{key}'.{hint} Allowed: {', '.join(known)}")
    values = {}
    for key in ("scenes", "rewards", "seeds", "shields"):
        if key in data:
            items = data[key] if isinstance(data[key], list) else [data[key]]
            if key == "shields":
                items = [None if item in ("default", None) else bool(item) for item in items]
            values[key] = tuple(items)
    settings = data.get("settings") or {}
    fields = {f.name for f in dataclasses.fields(TrainConfig)} - {
        "scene",
        "reward",
        "shield",
        "seed",
    }
    for key in settings:
        if key not in fields:
            raise GridError(
                f"{path}: settings.{key} is not a training setting; "
                f"known: {', '.join(sorted(fields))}"
            )
    grid = Grid(settings=dict(settings), **values)
    try:
        grid.configs()
    except TaskdecompError as error:
        raise GridError(f"{path}: {error}") from error
    return grid
