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
    assert label == "dense-nav-kind-route-drops-paths-hold50-guard1.5-forget-best"
    assert from_command("--no-navigation").run_name.split("__")[1] == (
        "dense-kind-route-drops-paths-hold50-guard1.5-forget-best"
    )
    home = from_command()
    assert home.eval_interval == 10 and home.keep_best and home.guard_forget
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

    # the memoryless PPO has no guard, so no hold nor memory to clear either
    assert label("--algorithm", "ppo") == "dense-nav-kind-route-drops-paths-ppo-best"
    # the guard off: the hold and the clearing go with it, unless the lower rate uses the
    # hold or they are given; no greedy checks: no best check kept
    off = ("--solved-guard", "0", "--no-route-drops", "--eval-interval", "0")
    before = "dense-nav-kind-route-paths"  # the home preset before the guard and the drops
    assert label(*off) == before
    assert from_command(*off) == TrainConfig(
        navigation=True, keep_paths=True, observe_kind=True, observe_route=True
    )
    # the home preset before the memory cleared and the best check kept
    assert from_command("--no-guard-forget", "--eval-interval", "0") == TrainConfig(
        **{k: v for k, v in PRESETS["home"][0].items()
           if k not in ("guard_forget", "eval_interval", "keep_best")}
    )  # fmt: skip
    with pytest.raises(ConfigError, match="keep_best needs an eval_interval"):
        from_command("--eval-interval", "0", "--keep-best")
    with pytest.raises(ConfigError, match="give solved_guard too"):
        from_command("--solved-guard", "0", "--guard-forget")
    assert label("--solved-guard", "0", "--solved-learning-rate", "1e-4").endswith(
        "-slr0.0001-hold50-best"
    )
    with pytest.raises(ConfigError, match="solved_hold 50 is the hold before"):
        from_command("--solved-guard", "0", "--solved-hold", "50")
    with pytest.raises(ConfigError, match="needs the recurrent-ppo algorithm"):
        from_command("--algorithm", "ppo", "--solved-guard", "1.5")
