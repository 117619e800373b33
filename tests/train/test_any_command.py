"""train --any-command: the seeded task sampler, the pool and its held-out split, the
multi-task env (one observation space for every task, the current sub-task observed) and the
env the executor gets for a plan."""

from __future__ import annotations

import json
import random
from pathlib import Path

import numpy as np
import pytest

from taskdecomp.abstraction.realize import realize
from taskdecomp.cli import main
from taskdecomp.files import write_json
from taskdecomp.reward.wrapper import core_of
from taskdecomp.scene import load_scene
from taskdecomp.train.anycommand import (
    AnyCommand,
    any_command_config,
    build_pool,
    draw_command,
    draw_problems,
    env_for,
    read_tasks,
    run_name,
    task_key,
)
from taskdecomp.train.config import ConfigError
from taskdecomp.train.envs import env_factory
from taskdecomp.train.presets import preset_config

ROOT = Path(__file__).resolve().parents[2]
HOUSE = str(ROOT / "docs" / "results" / "houses" / "scenes" / "house4.yaml")


def config_of(level: str = "way", **settings):
    return any_command_config(
        preset_config("any-command", scene=HOUSE, n_envs=2, n_steps=16, batch_size=32, **settings),
        AnyCommand(observe=level),
    )


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    """A run folder holding only the config an env is read from."""
    folder = tmp_path_factory.mktemp("run")
    write_json(folder / "config.json", config_of().to_dict())
    return folder


@pytest.fixture(scope="module")
def pool():
    settings = AnyCommand(tasks=4, held_out=2, scenes=("hard",))  # two homes, in turn
    return build_pool(config_of(), settings, progress=False)


def test_draw_command_is_seeded_and_names_one_to_three_things_of_the_home():
    scene = load_scene(HOUSE)
    drawn = [draw_command(scene, random.Random(f"1/{n}")) for n in range(60)]
    assert drawn == [draw_command(scene, random.Random(f"1/{n}")) for n in range(60)]
    assert drawn != [draw_command(scene, random.Random(f"2/{n}")) for n in range(60)]
    movables = [o.name for o in scene.objects if o.is_movable]
    counts = {sum(f"the {name} " in words for name in movables) for words in drawn}
    assert counts == {1, 2, 3}
    assert any(", then put " in words for words in drawn)
    assert any("without entering" in words or "keep the" in words for words in drawn)
    assert all(words.startswith("put the ") for words in drawn)
    single = [draw_command(scene, random.Random(n), max_objectives=1) for n in range(20)]
    assert all(sum(f"the {name} " in w for name in movables) == 1 for w in single)


def test_the_pool_is_planned_seeded_and_its_held_out_tasks_are_none_of_its_own(pool, tmp_path):
    assert len(pool.problems) == 4 and len(pool.held_out) == 2
    for _, problem in pool.trained + list(pool.held_out):
        assert problem.subtasks and problem.optimum and all(problem.optimum.values())
    trained = {task_key(p) for p in pool.problems}
    held = {task_key(p) for _, p in pool.held_out}
    assert len(trained) == 4 and len(held) == 2 and not trained & held
    assert sorted(p.scene.name for p in pool.problems) == ["hard", "hard", "house4-s1", "house4-s1"]
    again = draw_problems(config_of(), [HOUSE, "hard"], 2, seed=1)  # the plans are cached now
    assert [w for w, _ in again.tasks] == list(pool.words[:2])
    assert [p.commands for _, p in again.tasks] == [p.commands for p in pool.problems[:2]]
    # tasks.json: which commands were trained on and which held out, read back the same
    pool.write(tmp_path)
    data = json.loads((tmp_path / "tasks.json").read_text())
    assert [t["command"] for t in data["tasks"]] == list(pool.words)
    assert [t["command"] for t in data["held_out"]] == [w for w, _ in pool.held_out]
    back = read_tasks(tmp_path)
    assert back.words == pool.words and back.problems == pool.problems
    assert back.held_out == pool.held_out and back.settings == pool.settings


def test_one_observation_space_for_every_task_home_and_both_levels(pool):
    for level, keys in (("way", {"image", "kind", "identity", "route"}),
                        ("task", {"image", "kind", "identity"})):  # fmt: skip
        env = env_factory(config_of(level), pool)()
        space = env.observation_space
        assert set(space.spaces) == keys
        seen = set()
        for index in range(len(pool.problems)):
            obs, info = env.reset(seed=index, options={"task": index})
            assert info["task_index"] == index and space.contains(obs)
            # the episode's task all through the stack: its scene env, its reward core
            assert env.unwrapped.scene is pool.problems[index].scene
            assert core_of(env).subtasks == pool.problems[index].subtasks
            seen.add(info["subtask"])
            for _ in range(5):
                obs, *_ = env.step(int(env.action_space.sample()))
                assert space.contains(obs)
        assert len(seen) > 1  # the tasks and homes differ, the space does not
        drawn = {env.reset(seed=seed)[1]["task_index"] for seed in range(20)}
        assert len(drawn) > 1
        with pytest.raises(ValueError, match="not one of the pool's"):
            env.reset(options={"task": len(pool.problems)})


def test_the_sub_task_observed_changes_when_a_sub_task_completes(pool, run_dir):
    problem = next(p for p in pool.problems if len(p.subtasks) > 1)
    env = env_for(run_dir, problem.scene, problem.subtasks, problem.task, problem.spec)
    shadow = env_for(run_dir, problem.scene, problem.subtasks, problem.task, problem.spec)
    obs, info = env.reset(seed=3)
    shadow.reset(seed=3)
    actions = []
    for command in problem.commands:
        actions += realize(shadow.unwrapped, command)
    done, changes = 0, 0
    for action in actions:
        before = obs
        obs, _, terminated, _, info = env.step(int(action))
        if info["subtasks_done"] > done:
            done = info["subtasks_done"]
            changed = not all(np.array_equal(before[k], obs[k]) for k in ("kind", "identity"))
            changes += changed or done == len(problem.subtasks)
        if terminated:
            break
    assert done == len(problem.subtasks) and info["success"]
    assert changes == len(problem.subtasks)


def test_settings_an_any_command_run_cannot_take_are_refused():
    with pytest.raises(ConfigError, match="takes no --task"):
        any_command_config(preset_config(scene=HOUSE, task="put the cup on the desk"),
                           AnyCommand())  # fmt: skip
    with pytest.raises(ConfigError, match="--observe must be one of way, task"):
        AnyCommand(observe="map").check()
    name = run_name(config_of(), AnyCommand())
    assert name.startswith("house4-anyway__any-command-v1") and len(name) <= 48
    assert run_name(config_of(), AnyCommand(task_seed=2)) != name


@pytest.mark.slow
def test_train_any_command_from_the_command_line(tmp_path, capsys):
    code = main(["train", "--scene", HOUSE, "--any-command", "--tasks", "2", "--held-out", "1",
                 "--frames", "64", "--n-envs", "2", "--n-steps", "32", "--batch-size", "64",
                 "--runs-dir", str(tmp_path), "--no-progress"])  # fmt: skip
    out = capsys.readouterr().out
    assert code == 0 and "2 trained on" in out and "1 held out" in out
    (run_dir,) = tmp_path.glob("house4-anyway__*")
    pool = read_tasks(run_dir)
    assert len(pool.problems) == 2 and len(pool.held_out) == 1
    assert (run_dir / "model.zip").is_file()
    summary = json.loads((run_dir / "summary.json").read_text())
    assert summary["run"] == run_dir.name and summary["frames"] == 64
    config = json.loads((run_dir / "config.json").read_text())
    assert config["preset"] == "any-command-v1" and config["observe_identity"]
    # taskdecomp run carries out a held-out command with the run's policy (its env and
    # observation are training's: load_policy checks the model observes what it gives)
    words, _ = pool.held_out[0]
    code = main(["run", str(run_dir), words, "--max-replans", "0", "--json",
                 str(tmp_path / "run.json")])  # fmt: skip
    out = capsys.readouterr().out
    assert code in (0, 3) and "understood: " in out
    result = json.loads((tmp_path / "run.json").read_text())
    assert result["success"] == (code == 0) and result["trace"]
    # a flag of --any-command alone is refused, naming the flag
    assert main(["train", "--scene", HOUSE, "--tasks", "3"]) != 0
    assert "--tasks is a setting of --any-command" in capsys.readouterr().err


def test_env_for_a_plan_is_the_env_the_policy_trained_on(pool, run_dir):
    words, problem = pool.held_out[0]
    env = env_for(run_dir, problem.scene, problem.subtasks, words)
    trained = env_factory(config_of(), pool)()
    assert env.observation_space == trained.observation_space
    obs, info = env.reset(seed=1)
    assert info["subtask"] == problem.subtasks[0].text and env.observation_space.contains(obs)
    assert core_of(env).subtasks == problem.subtasks
    # the words read as the sampler read them: the same task
    meant = problem.spec.text if problem.spec is not None else problem.task.mission
    scene_env = env.unwrapped
    assert (scene_env.task_spec.text if scene_env.task_spec else scene_env.task.mission) == meant


def test_a_checkpoint_replays_the_pool_envs_episodes(pool):
    """A checkpoint keeps each env's record (seed, generators, actions): a pool env made
    anew is brought to the same task and the same observation, mid-episode too."""
    from taskdecomp.train.replay import EpisodeRecord, replayed

    thunk = env_factory(config_of(), pool)
    records, last = [], []
    for seed in (None, 4):
        env = EpisodeRecord(thunk())
        env.reset(seed=7)  # the episode before: its draws move the pool's generator on
        env.step(0)
        obs, info = env.reset(seed=seed)
        for action in (2, 1, 2, 3, 2):
            obs, *_, info = env.step(action)
        records.append(env.record())
        last.append((obs, info["task_index"]))
    for (env, obs), (shown, index) in zip(replayed([thunk, thunk], records), last, strict=True):
        assert env.env.unwrapped.scene is pool.problems[index].scene
        assert all(np.array_equal(obs[k], shown[k]) for k in shown)
