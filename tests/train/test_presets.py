"""Presets: one default everywhere (the recommended preset), the paper's one flag away; a
run's identity is its preset and its overrides, so an added setting renames no run."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import pytest
from tests.run_folders import published_run_name

from taskdecomp.cli import build_parser
from taskdecomp.cli.common import config_from
from taskdecomp.experiments.grid import parse_grid
from taskdecomp.experiments.migrate import migrate_runs
from taskdecomp.files import write_json
from taskdecomp.train.config import (
    SB3_ARGUMENTS,
    ConfigError,
    Setting,
    TrainConfig,
    read_run_config,
)
from taskdecomp.train.presets import DEFAULT_PRESET, PRESETS, preset_config
from taskdecomp.train.run_names import MAX_RUN_NAME
from taskdecomp.train.settings import RENAMED

RENAMED_BACK = {now: first for first, now in RENAMED.items()}

ROOT = Path(__file__).resolve().parents[2]
PUBLISHED = sorted((ROOT / "docs" / "results").rglob("config.json"))


def from_command(*argv: str) -> TrainConfig:
    return config_from(build_parser().parse_args(["train", *argv]))


def label(*argv: str) -> str:
    return from_command(*argv).run_name.split("__")[1]


def test_one_default_everywhere_the_recommended_preset_and_home_its_alias():
    assert DEFAULT_PRESET == "home-v1" and TrainConfig() == preset_config("home")
    assert from_command() == TrainConfig() == preset_config("home-v1")
    assert from_command("--preset", "home").preset == "home-v1"
    grid = parse_grid({"scenes": ["hard"], "seeds": [2]}, "grid")
    assert grid.configs() == [TrainConfig(scene="hard", seed=2)]
    # the paper's is a flag away: the settings' own defaults, Table A2
    paper = TrainConfig(preset="paper")
    fields = [s for s in TrainConfig.settings() if s.name != "preset"]
    assert all(getattr(paper, s.name) == s.default for s in fields)
    assert from_command("--preset", "paper") == paper
    assert parse_grid({"preset": "paper"}, "grid").configs() == [paper]
    for preset in PRESETS.values():
        config = TrainConfig(preset=preset.name)
        assert preset.text and all(getattr(config, k) == v for k, v in preset.settings.items())


def test_the_run_label_is_the_preset_and_its_overrides_short():
    home = from_command("--scene", "hard")
    assert (
        home.label == "home-v1" and len(home.label) <= 20 and home.overrides() == {"scene": "hard"}
    )
    assert label("--no-navigation") == "home-v1-nonav"
    assert label("--preset", "paper", "--reward", "sparse") == "paper-sparse"
    assert label("--preset", "paper", "--navigation") == "paper-nav"
    long = from_command("--preset", "paper", "--task", "put the apple in the fridge",
                        "--algorithm", "ppo", "--observe-subtask", "--seed", "4294967000",
                        "--n-envs", "2")  # fmt: skip
    assert len(long.run_name) <= MAX_RUN_NAME
    assert len(TrainConfig(seed=123).run_name) <= MAX_RUN_NAME


def test_train_help_shows_what_runs_the_presets_values():
    text = build_parser()._subparsers._group_actions[0].choices["train"].format_help()
    flat = " ".join(text.split())
    assert "(default 10; paper: 0)" in flat  # --eval-interval
    assert "(default 50; paper: 0)" in flat  # --solved-hold
    assert "(default 0.001)" in flat  # the learning rate, the same in both


def test_an_unknown_preset_is_refused_with_the_known_ones():
    with pytest.raises(ConfigError, match="no preset called 'fast'; the presets: home-v1, paper"):
        preset_config("fast")
    with pytest.raises(SystemExit):
        build_parser().parse_args(["train", "--preset", "fast"])


def test_the_presets_guard_is_left_out_where_it_cannot_act_or_is_turned_off():
    # the memoryless PPO has no guard, so no hold nor memory to clear either
    ppo = from_command("--algorithm", "ppo")
    assert (ppo.solved_guard, ppo.solved_hold, ppo.guard_forget) == (0.0, 0, False)
    off = ("--solved-guard", "0", "--no-route-drops", "--eval-interval", "0")
    assert (
        from_command(*off).settings_identity()
        == TrainConfig(
            preset="paper", navigation=True, keep_paths=True, observe_kind=True, observe_route=True
        ).settings_identity()
    )
    with pytest.raises(ConfigError, match="keep_best needs an eval_interval"):
        from_command("--eval-interval", "0", "--keep-best")
    with pytest.raises(ConfigError, match="give solved_guard too"):
        from_command("--solved-guard", "0", "--guard-forget")
    kept = from_command("--solved-guard", "0", "--solved-learning-rate", "1e-4")
    assert kept.solved_hold == 50 and kept.solved_learning_rate == 1e-4
    with pytest.raises(ConfigError, match="solved_hold 50 is the hold before"):
        from_command("--solved-guard", "0", "--solved-hold", "50")
    with pytest.raises(ConfigError, match="needs the recurrent-ppo algorithm"):
        from_command("--algorithm", "ppo", "--solved-guard", "1.5")


def test_the_core_is_at_most_25_settings_in_sb3s_words_and_earlier_names_still_load(tmp_path):
    import inspect

    from stable_baselines3 import PPO

    core = [s.name for s in TrainConfig.settings() if s.group == "core"]
    assert len(core) <= 25 and core == [f.name for f in dataclasses.fields(TrainConfig)]
    assert set(SB3_ARGUMENTS) <= set(inspect.signature(PPO).parameters) and set(
        SB3_ARGUMENTS
    ) <= set(core)
    # a config.json and a grid written with torch-ac's names are read as the same run
    config = TrainConfig(n_envs=4, n_steps=64, gamma=0.9, ent_coef=0.02, batch_size=64)
    data = {RENAMED_BACK.get(k, k): v for k, v in config.to_dict().items()}
    assert {"procs", "frames_per_proc", "discount", "entropy_coef"} <= set(data)
    assert TrainConfig.from_dict(data) == config
    grid = parse_grid({"settings": {"procs": 4, "frames_per_proc": 64, "discount": 0.9,
                                    "entropy_coef": 0.02, "batch_size": 64}}, "grid")  # fmt: skip
    assert grid.configs() == [config]
    with pytest.raises(ConfigError, match="procs is the earlier name of n_envs; give one"):
        TrainConfig.from_dict({"procs": 4, "n_envs": 4})
    # the identity spells a renamed setting by its first name: renaming changed no hash
    assert config.identity()["overrides"] == {"procs": 4, "frames_per_proc": 64,
                                              "discount": 0.9, "entropy_coef": 0.02,
                                              "batch_size": 64}  # fmt: skip
    assert config.overrides() == {"n_envs": 4, "n_steps": 64, "gamma": 0.9, "ent_coef": 0.02,
                                  "batch_size": 64}  # fmt: skip
    # and its label too: a run trained before the rename (--procs 2 --frames-per-proc 64
    # --discount 0.95) is found under the folder it was given then
    before = TrainConfig(scene="medium", seed=3, n_envs=2, n_steps=64, gamma=0.95, batch_size=64,
                         frames=512, eval_interval=0, eval_episodes=0, max_steps=200)  # fmt: skip
    assert before.run_name == "medium__home-v1-p2-fpp64-d0.95__seed3__4dda93d9"


def test_the_published_configs_earlier_names_are_rewritten_and_no_run_renamed(tmp_path):
    from taskdecomp.experiments.migrate import rename_settings

    config = TrainConfig(preset="paper", scene="easy", n_envs=8, batch_size=128)
    data = {RENAMED_BACK.get(k, k): v for k, v in config.to_dict().items()}
    folder = tmp_path / "logs" / config.run_name
    folder.mkdir(parents=True)
    write_json(folder / "config.json", data)
    assert rename_settings(tmp_path) == [folder / "config.json"]
    written = json.loads((folder / "config.json").read_text())
    assert list(written) == [RENAMED.get(k, k) for k in data]  # in place, in order
    assert read_run_config(folder) == config and config.run_name == folder.name
    assert rename_settings(tmp_path) == []  # once renamed, left alone
    assert not any(set(json.loads(p.read_text())) & set(RENAMED) for p in PUBLISHED)


def test_a_registered_component_setting_renames_no_published_run(monkeypatch):
    from taskdecomp.train import settings

    compass = Setting("guard_patience", "int", 0, "a callback's setting, off at 0", None,
                      "after solve")  # fmt: skip
    monkeypatch.setitem(settings.SETTINGS, compass.name, compass)
    assert TrainConfig().guard_patience == 0 and TrainConfig(guard_patience=3).overrides() == {
        "guard_patience": 3
    }
    flags = build_parser()._subparsers._group_actions[0].choices["train"].format_help()
    assert "--guard-patience" in flags
    for path in PUBLISHED[::7]:
        assert published_run_name(path.parent) == path.parent.name


def test_every_published_run_is_found_under_its_name_and_a_new_setting_renames_none():
    assert len(PUBLISHED) > 300
    # a component added later: one more setting, with a default that leaves it off
    extended = dataclasses.make_dataclass(
        "Extended",
        [("observe_compass", bool, dataclasses.field(default=False, metadata={"help": "",
                                                                            "range": None}))],
        bases=(TrainConfig,), frozen=True, init=False,
    )  # fmt: skip
    for path in PUBLISHED:
        config = read_run_config(path.parent)
        data = json.loads(path.read_text())
        assert "preset" in data and published_run_name(path.parent, config) == path.parent.name
        later = extended.from_dict(data, str(path))
        assert later.observe_compass is False
        assert later.identity() == config.identity() and later.run_name == config.run_name
        assert published_run_name(path.parent, later) == path.parent.name


def test_a_run_from_before_presets_is_migrated_to_its_name(tmp_path):
    home = TrainConfig(scene="easy")
    paper = TrainConfig(preset="paper", scene="easy", reward="sparse")
    for config, old in ((home, "easy__dense-nav-kind__seed1__0"), (paper, "easy__sparse__x")):
        folder = tmp_path / "logs" / old
        folder.mkdir(parents=True)
        data = config.to_dict()
        del data["preset"]
        write_json(folder / "config.json", data)
        write_json(folder / "summary.json", {"run": old, "frames": 1})
    grid = tmp_path / "home.yaml"
    grid.write_text("preset: home-v1\naxes: {scene: [easy]}\n")
    (tmp_path / "report.md").write_text("A sampled episode of `easy__sparse__x`:\n")
    moved = dict(migrate_runs(tmp_path, [grid]))
    assert (tmp_path / "report.md").read_text() == f"A sampled episode of `{paper.run_name}`:\n"
    assert moved == {"easy__dense-nav-kind__seed1__0": home.run_name,
                     "easy__sparse__x": paper.run_name}  # fmt: skip
    for config in (home, paper):
        folder = tmp_path / "logs" / config.run_name
        assert read_run_config(folder) == config
        assert json.loads((folder / "summary.json").read_text()) == {
            "run": config.run_name,
            "frames": 1,
        }
    assert migrate_runs(tmp_path, [grid]) == []  # once migrated, left alone
