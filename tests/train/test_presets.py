"""Presets: what ``taskdecomp train`` does with no flags, the paper's one flag away."""

from __future__ import annotations

import pytest

from taskdecomp.cli import build_parser
from taskdecomp.cli.common import config_from
from taskdecomp.train.config import ConfigError, TrainConfig
from taskdecomp.train.presets import DEFAULT_PRESET, PRESETS, preset_config


def from_command(*argv: str) -> TrainConfig:
    return config_from(build_parser().parse_args(["train", *argv]))


def test_the_paper_preset_is_the_configs_own_defaults_so_published_runs_keep_their_names():
    assert preset_config("paper") == TrainConfig()
    assert from_command("--preset", "paper", "--scene", "hard").run_name == (
        TrainConfig(scene="hard").run_name
    )
    assert from_command("--preset", "paper").run_name.startswith("medium__dense__seed1__")


def test_train_with_no_flags_takes_the_recommended_preset_and_flags_go_over_it():
    assert DEFAULT_PRESET == "home"
    assert from_command("--scene", "hard") == preset_config("home", scene="hard")
    label = from_command("--scene", "hard").run_name.split("__")[1]
    assert label == "dense-nav-kind-route-paths"
    assert from_command("--no-navigation").run_name.split("__")[1] == "dense-kind-route-paths"
    assert from_command("--reward", "sparse").reward == "sparse"
    for name, (settings, text) in PRESETS.items():
        assert text and preset_config(name) == TrainConfig(**settings)


def test_an_unknown_preset_is_refused_with_the_known_ones():
    with pytest.raises(ConfigError, match="no preset called 'fast'; the presets: home, paper"):
        preset_config("fast")
    with pytest.raises(SystemExit):
        build_parser().parse_args(["train", "--preset", "fast"])
