"""docs/extending.md's worked example, done as the page says: a new observation is its
wrapper module and its row in reward/addons.py, and nothing else; it is then a setting, a
flag, a grid key, a label part, an env keyword and a vector the network reads, and no
published run changes its name."""

from __future__ import annotations

import json
import sys
import types
from pathlib import Path

import pytest
from tests.run_folders import published_run_name

from doc_blocks import code_blocks
from taskdecomp.reward import addons
from taskdecomp.reward.addons import ADDONS

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "docs" / "extending.md"


@pytest.fixture
def progress(monkeypatch):
    """The page's two blocks: the module observations/progress.py, and its row run in
    reward/addons.py's namespace; the registry as it was afterwards."""
    blocks = [b for b in code_blocks(PAGE) if b.lang == "python" and "progress" in b.text]
    wrapper, row = blocks  # the page's two pieces, in its order
    module = types.ModuleType("taskdecomp.observations.progress")
    exec(compile(wrapper.text, wrapper.where, "exec"), module.__dict__)
    monkeypatch.setitem(sys.modules, module.__name__, module)
    saved = dict(ADDONS)
    exec(compile(row.text, row.where, "exec"), dict(vars(addons)))
    yield module.ObserveProgress
    ADDONS.clear()
    ADDONS.update(saved)


def test_a_new_observation_is_two_pieces_and_every_part_takes_it(progress):
    import gymnasium as gym
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv

    from taskdecomp.cli import build_parser
    from taskdecomp.cli.common import config_from
    from taskdecomp.experiments.grid import parse_grid
    from taskdecomp.problem import resolve
    from taskdecomp.train.config import TrainConfig
    from taskdecomp.train.envs import env_factory
    from taskdecomp.train.network import policy_kwargs

    config = TrainConfig(observe_progress=True)
    assert config.label == "home-v1-progress" and config.check() == config
    assert TrainConfig.from_dict(config.to_dict()) == config
    train = build_parser()._subparsers._group_actions[0].choices["train"]
    assert config_from(train.parse_args(["--observe-progress"])) == config
    heading = next(g for g in train._action_groups if "observations" in (g.title or ""))
    assert "--observe-progress" in [a.option_strings[0] for a in heading._group_actions]
    grid = parse_grid({"axes": {"observe_progress": [False, True]}}, "grid")
    assert [c.observe_progress for c in grid.configs()] == [False, True]

    env = gym.make("taskdecomp/Medium-Dense-v0", observe_progress=True)
    assert env.spec.kwargs["observe_progress"] is True
    obs, _ = env.reset(seed=1)
    assert obs["progress"].tolist() == [0.0]
    # the policy reads it: the training env keeps it, the network appends it
    small = TrainConfig(preset="paper", observe_progress=True, algorithm="ppo")
    thunk = env_factory(small, resolve(small))
    assert "progress" in thunk().observation_space.spaces
    model = PPO("MultiInputPolicy", DummyVecEnv([thunk]), n_steps=8, batch_size=8,
                policy_kwargs=policy_kwargs(64, 1e-8, recurrent=False))  # fmt: skip
    assert model.policy.features_extractor.vectors == ["progress"]
    plain = PPO("MultiInputPolicy", DummyVecEnv([env_factory(small.replace(
        observe_progress=False), resolve(small))]), n_steps=8, batch_size=8,
        policy_kwargs=policy_kwargs(64, 1e-8, recurrent=False))  # fmt: skip
    extractor, before = model.policy.features_extractor, plain.policy.features_extractor
    assert extractor.features_dim == before.features_dim + 1


def test_the_new_observation_renames_no_published_run(progress):
    from taskdecomp.train.config import read_run_config

    published = sorted((ROOT / "docs" / "results").rglob("config.json"))
    assert len(published) > 300
    for path in published:
        config = read_run_config(path.parent)
        assert config.observe_progress is False
        assert published_run_name(path.parent, config) == path.parent.name
        assert json.loads(path.read_text()).get("observe_progress") is None


def test_a_setting_registered_again_as_written_is_no_clash_and_another_of_its_name_is():
    """pytest's doctests import a module afresh: its settings registered a second time are
    the same settings; a different setting under a registered name is refused."""
    import importlib.util

    from taskdecomp.train import components
    from taskdecomp.train.settings import SETTINGS, ConfigError, Setting, register_setting

    before = dict(SETTINGS)
    spec = importlib.util.spec_from_file_location("components_again", components.__file__)
    assert spec is not None and spec.loader is not None
    spec.loader.exec_module(importlib.util.module_from_spec(spec))  # registers them again
    assert before == SETTINGS
    taken = next(iter(SETTINGS.values()))
    with pytest.raises(ConfigError, match=f"'{taken.name}' is already registered"):
        register_setting(Setting(taken.name, "int", 7, "another meaning"))
    assert before == SETTINGS
