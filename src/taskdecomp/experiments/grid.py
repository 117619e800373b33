"""Experiments as data: sweep axes over any training setting, variants, shared settings.

Holds:
    Grid -- ``axes`` (a TrainConfig setting -> the values to sweep, crossed), ``variants``
        (setting overrides, each crossed with the axes) and ``settings`` (shared by all).
    load_grid -- a YAML grid file, checked field by field.
    bundled_grids -- the grid files that ship with taskdecomp (``experiments/grids``): the
        paper's protocol, the shield study, ours and the long runs.
    GridError -- a grid file or flag that names no valid run.

A grid file::

    title: The paper's protocol            # optional: the report's title
    publish: .                             # optional: reproduce's folder under --publish
    preset: paper                          # optional: the settings go over it (home-v1)
    axes: {scene: [medium, hard], reward: [dense, sparse], seed: [1, 2, 3]}
    settings: {frames: 614400, stop_when_solved: 50}
    variants: [{}, {navigation: true}]     # optional

``scenes``, ``rewards``, ``shields`` (default, true, false) and ``seeds`` at the top level are
the axes ``scene``, ``reward``, ``shield`` and ``seed`` written the short way.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from taskdecomp.errors import TaskdecompError
from taskdecomp.inputs import InputError, load_yaml, read_text
from taskdecomp.scene.errors import did_you_mean
from taskdecomp.train.config import TrainConfig
from taskdecomp.train.settings import ConfigError, current_names

__all__ = ["Grid", "GridError", "bundled_grids", "load_grid"]

SHORT_AXES = {"scenes": "scene", "rewards": "reward", "shields": "shield", "seeds": "seed"}
FILE_FIELDS = ("title", "publish", "preset", "axes", "settings", "variants", *SHORT_AXES)
MAX_GRID_BYTES = 100_000
#: the most runs one grid may ask for (a typo in an axis should not start a million runs)
MAX_RUNS = 10_000


class GridError(TaskdecompError):
    """A grid file or flag that names no valid run."""


@dataclass(frozen=True)
class Grid:
    """Every combination of the axes' values, for each variant; later axes vary fastest.
    A shield of None is the reward's own (one run with the shield it takes anyway)."""

    axes: dict[str, tuple] = field(default_factory=dict)
    settings: dict[str, Any] = field(default_factory=dict)
    variants: tuple[dict[str, Any], ...] = ({},)
    title: str = "taskdecomp experiment"
    publish: str = "."

    @classmethod
    def of(cls, scenes=("medium",), rewards=("dense", "sparse"), shields=(None,), seeds=(1,),
           settings=None) -> Grid:  # fmt: skip
        """The classic grid: scenes x rewards x shields x seeds."""
        axes = {"scene": tuple(scenes), "reward": tuple(rewards), "shield": tuple(shields),
                "seed": tuple(seeds)}  # fmt: skip
        return cls(axes=axes, settings=dict(settings or {}))

    def with_axis(self, name: str, values: tuple) -> Grid:
        return dataclasses.replace(self, axes={**self.axes, name: tuple(values)})

    def configs(self) -> list[TrainConfig]:
        """The runs, each once (by identity), checked."""
        configs, seen = [], set()
        names = list(self.axes)
        count = len(self.variants) * math.prod(len(self.axes[n]) for n in names)
        if count > MAX_RUNS:
            raise GridError(f"the grid asks for {count:,} runs, more than {MAX_RUNS:,}")
        for variant in self.variants:
            for values in itertools.product(*(self.axes[n] for n in names)):
                config = TrainConfig(
                    **{**self.settings, **variant, **dict(zip(names, values, strict=True))}
                )
                config.check()
                key = config.run_name
                if key not in seen:
                    seen.add(key)
                    configs.append(config)
        return configs


def _shield(value: Any, where: str) -> bool | None:
    if value in ("default", None):
        return None
    if isinstance(value, bool):
        return value
    raise GridError(f"{where}: a shield is true, false or default, got {value!r}")


def _check_settings(data: Any, where: str) -> dict:
    """A mapping of training settings, each under its name now (an earlier one is read)."""
    if not isinstance(data, dict):
        raise GridError(f"{where}: must be a mapping of training settings, got {data!r}")
    names = [setting.name for setting in TrainConfig.settings()]
    try:
        data = current_names(data, where)
    except ConfigError as error:
        raise GridError(str(error)) from None
    for key in data:
        if key not in names:
            raise GridError(f"{where}.{key}: not a training setting. {did_you_mean(key, names)}")
    return data


def parse_grid(data: Any, where: str) -> Grid:
    """A grid from the mapping of a grid file (``where`` names it in messages)."""
    if not isinstance(data, dict):
        raise GridError(f"{where}: a grid is a mapping of {', '.join(FILE_FIELDS)}")
    for key in data:
        if key not in FILE_FIELDS:
            raise GridError(f"{where}: unknown field '{key}'. {did_you_mean(key, FILE_FIELDS)}")
    axes: dict[str, tuple] = {}
    raw_axes = _check_settings(data.get("axes") or {}, f"{where}: axes")
    for short, name in SHORT_AXES.items():
        if short in data:
            if name in raw_axes:
                raise GridError(f"{where}: '{short}' and axes.{name} both sweep {name}; give one")
            raw_axes[name] = data[short]
    for name, values in raw_axes.items():
        items = values if isinstance(values, list) else [values]
        if not items:
            raise GridError(f"{where}: axis '{name}' has no values")
        if name == "shield":
            items = [_shield(item, f"{where}: shields") for item in items]
        axes[name] = tuple(items)
    settings = _check_settings(data.get("settings") or {}, f"{where}: settings")
    if "preset" in data:
        settings = {"preset": data["preset"], **settings}
    variants = data.get("variants") or [{}]
    if not isinstance(variants, list):
        raise GridError(f"{where}: variants is a list of settings mappings")
    variants = tuple(
        _check_settings(v or {}, f"{where}: variants[{i}]") for i, v in enumerate(variants)
    )
    for place, given in [("settings", settings)] + [
        (f"variants[{i}]", v) for i, v in enumerate(variants)
    ]:
        for name in sorted(set(given) & set(axes)):
            flag = {v: k for k, v in SHORT_AXES.items()}.get(name, name)
            if where == "--set":  # the command line's own axes: --scenes, --seeds, ...
                raise GridError(f"--set {name}: {name} is swept by --{flag}; give --{flag}")
            raise GridError(
                f"{where}: {place}.{name} is also an axis, whose values would replace it in every "
                f"run; sweep {name} on the axis or set it in {place}, not both"
            )
    for key in ("title", "publish"):
        if key in data and not isinstance(data[key], str):
            raise GridError(f"{where}: {key} must be text, got {data[key]!r}")
    grid = Grid(
        axes=axes, settings=settings, variants=variants,
        title=str(data.get("title", Grid.title)), publish=str(data.get("publish", ".")),
    )  # fmt: skip
    try:
        grid.configs()
    except (TaskdecompError, TypeError, ValueError) as error:
        raise GridError(f"{where}: {error}") from error
    return grid


def load_grid(path: str | Path) -> Grid:
    """A grid file (see the module's docstring)."""
    path = Path(path)
    try:
        if path.is_dir():
            raise GridError(f"{path}: a folder, not a grid file")
        text = read_text(path, "YAML grid", MAX_GRID_BYTES)
    except InputError as error:
        raise GridError(str(error)) from None
    try:
        data, _ = load_yaml(text, str(path), what="grid file")
    except InputError as error:
        raise GridError(str(error)) from None
    return parse_grid(data, str(path))


def bundled_grids() -> dict[str, Grid]:
    """name -> the grid of each file in ``taskdecomp/experiments/grids``, sorted by name."""
    folder = resources.files("taskdecomp.experiments") / "grids"
    grids = {}
    for item in sorted(folder.iterdir(), key=lambda p: p.name):
        if item.name.endswith(".yaml"):
            where = f"grids/{item.name}"
            grids[item.name[: -len(".yaml")]] = parse_grid(
                load_yaml(item.read_text(), where)[0], where
            )
    return grids
