"""Published runs moved to the run names of presets (schema 2): run once on docs/results.

A run written before presets has a config.json of every setting and no preset; its name
was ``scene__<every setting off the paper's>__seedN__<hash of all settings>``. Migrated,
its config.json names its preset (the paper's, as every default then was, unless a grid
file that made it names another: forget.yaml's home-v1), its summary.json the new run name,
and its folder is renamed to that name; a report naming the run (report.md, of its GIF)
names it by its new name. Nothing else changes: the report's tables describe the variants
by their settings, as before.

    python -m taskdecomp.experiments.migrate docs/results [GRID.yaml ...]

The same command then writes each config.json's settings of an earlier name
(:data:`taskdecomp.train.settings.RENAMED`: ``procs``, ``discount``, ...) under its name now,
in its place; the run's identity and name stay (the identity spells a renamed setting by its
first name), which it checks.

Holds:
    migrate_runs -- the run folders under a root, migrated; returns (old, new) names.
    rename_in_reports -- the old names in the reports under a root replaced by the new.
    rename_settings -- the settings of earlier names in the config.json files under a root
        written under their names now; returns the files rewritten.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from taskdecomp.experiments.grid import bundled_grids, load_grid
from taskdecomp.files import write_json
from taskdecomp.train.config import TrainConfig
from taskdecomp.train.settings import RENAMED, current_names

__all__ = ["migrate_runs", "rename_in_reports", "rename_settings"]


def _grid_presets(grid_files: list[Path]) -> dict[str, str]:
    """The settings (as JSON) of every run of the grids -> the preset its grid names."""
    grids = [*bundled_grids().values(), *(load_grid(path) for path in grid_files)]
    return {
        json.dumps(config.resolved(), sort_keys=True): config.preset
        for grid in grids
        for config in grid.configs()
    }


def migrate_runs(root: Path, grid_files: list[Path]) -> list[tuple[str, str]]:
    """Every run folder under ``root`` whose config.json names no preset, migrated."""
    presets = _grid_presets(grid_files)
    moved = []
    for config_path in sorted(root.rglob("config.json")):
        run_dir = config_path.parent
        data = json.loads(config_path.read_text())
        if "preset" in data:
            continue
        legacy = TrainConfig.from_dict(data, str(config_path))
        preset = presets.get(json.dumps(legacy.resolved(), sort_keys=True), "paper")
        config = TrainConfig.from_dict({"preset": preset, **data}, str(config_path))
        write_json(config_path, {"preset": preset, **data})
        summary = run_dir / "summary.json"
        if summary.is_file():
            record = json.loads(summary.read_text())
            record["run"] = config.run_name
            write_json(summary, record)
        target = run_dir.with_name(config.run_name)
        if target != run_dir:
            if target.exists():
                raise SystemExit(f"{target}: two published runs of one identity")
            run_dir.rename(target)
        moved.append((run_dir.name, config.run_name))
    rename_in_reports(root, moved)
    return moved


def rename_in_reports(root: Path, moved: list[tuple[str, str]]) -> None:
    """The old run names in the reports under ``root`` (report.md names the run of its
    GIF) replaced by the new ones, as the reports rebuilt from the renamed logs write them."""
    for report in sorted(root.rglob("*.md")):
        text = original = report.read_text()
        for old, new in moved:
            text = text.replace(f"`{old}`", f"`{new}`")
        if text != original:
            report.write_text(text)


def rename_settings(root: Path) -> list[Path]:
    """Each config.json under ``root`` with a setting of an earlier name, rewritten with it
    under its name now (the others as they are, in their order); a run whose name would
    change is refused (SystemExit) before anything is written."""
    rewritten = []
    for config_path in sorted(root.rglob("config.json")):
        data = json.loads(config_path.read_text())
        if not set(data) & set(RENAMED):
            continue
        renamed = current_names(data, str(config_path))
        before = TrainConfig.from_dict(data, str(config_path))
        after = TrainConfig.from_dict(renamed, str(config_path))
        if (before.identity(), before.run_name) != (after.identity(), after.run_name):
            raise SystemExit(f"{config_path}: its run would be renamed")
        write_json(config_path, renamed)
        rewritten.append(config_path)
    return rewritten


if __name__ == "__main__":
    root, *grids = sys.argv[1:]
    for old, new in migrate_runs(Path(root), [Path(g) for g in grids]):
        print(f"{old} -> {new}")
    print(f"{len(rename_settings(Path(root)))} config.json files: settings under their names now")
