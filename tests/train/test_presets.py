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
    assert label == "dense-nav-kind-route-drops-paths-hold50-guard1.5"
    assert from_command("--no-navigation").run_name.split("__")[1] == (
        "dense-kind-route-drops-paths-hold50-guard1.5"
    )
    assert from_command("--reward", "sparse").reward == "sparse"
    for name, (settings, text) in PRESETS.items():
        assert text and preset_config(name) == TrainConfig(**settings)


def test_an_unknown_preset_is_refused_with_the_known_ones():
    with pytest.raises(ConfigError, match="no preset called 'fast'; the presets: home, paper"):
        preset_config("fast")
    with pytest.raises(SystemExit):
        build_parser().parse_args(["train", "--preset", "fast"])


def test_the_presets_guard_is_left_out_where_it_cannot_act_or_is_turned_off():
    def label(*argv: str) -> str:
        return from_command(*argv).run_name.split("__")[1]

    # the memoryless PPO has no guard, so no hold either
    assert label("--algorithm", "ppo") == "dense-nav-kind-route-drops-paths-ppo"
    # the guard off: the hold goes with it, unless the lower rate uses it or it is given
    before = "dense-nav-kind-route-paths"  # the home preset before the guard and the drops
    assert label("--solved-guard", "0", "--no-route-drops") == before
    assert from_command("--solved-guard", "0", "--no-route-drops") == TrainConfig(
        navigation=True, keep_paths=True, observe_kind=True, observe_route=True
    )
    assert label("--solved-guard", "0", "--solved-learning-rate", "1e-4").endswith(
        "-slr0.0001-hold50"
    )
    with pytest.raises(ConfigError, match="solved_hold 50 is the hold before"):
        from_command("--solved-guard", "0", "--solved-hold", "50")
    with pytest.raises(ConfigError, match="needs the recurrent-ppo algorithm"):
        from_command("--algorithm", "ppo", "--solved-guard", "1.5")
