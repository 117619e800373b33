"""Real training, small: PPO + LSTM learns easy; a killed run resumes into the same log."""

from __future__ import annotations

import csv
import json
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch

from run_folders import seed_columns, train_killed_writing
from taskdecomp.errors import TaskdecompError
from taskdecomp.train.config import ConfigError, TrainConfig
from taskdecomp.train.metrics import frames_to_solve, solved_for
from taskdecomp.train.trainer import RunError, train

DATA = Path(__file__).parents[1] / "data"


@pytest.mark.slow
def test_a_short_training_on_easy_with_the_dense_reward_reaches_success(tmp_path):
    # max_steps 100 so that a random walk does not already succeed; over seeds 1-3 this
    # config solved easy by 16k-25k frames, so 41k is the reliable budget
    config = TrainConfig(
        preset="paper",
        scene="easy",
        reward="dense",
        frames=20 * 2048,
        max_steps=100,
        seed=1,
        eval_episodes=5,
    )
    summary = train(config, tmp_path / "run", progress=False)
    assert summary["frames_to_solve"] is not None and summary["frames_to_solve"] <= 40_960
    rows = seed_columns(tmp_path / "run" / "log.csv")
    assert len(rows) == 20 and float(rows[0]["length_mean"]) > float(rows[-1]["length_mean"])
    assert summary["evaluation"]["sampled"]["success_rate"] >= 0.6
    assert (tmp_path / "run" / "model.zip").is_file()
    assert any((tmp_path / "run" / "tensorboard").iterdir())


def _train_command(runs_dir: Path, *extra: str) -> list[str]:
    return [
        sys.executable, "-m", "taskdecomp.cli", "train", "--scene", "easy", "--frames", str(12 * 2048),
        "--save-interval", "5", "--no-progress", "--eval-episodes", "0", "--runs-dir", str(runs_dir), *extra,
    ]  # fmt: skip


@pytest.mark.slow
def test_a_killed_run_resumes_into_one_unbroken_log_identical_to_an_uninterrupted_one(tmp_path):
    # the killed run also checks its greedy policy every 2 updates: that must not change
    # what it learns, and its eval.csv must come out whole after the resume
    checked = ("--eval-interval", "2")
    subprocess.run(_train_command(tmp_path / "whole"), check=True, capture_output=True)
    killed = subprocess.Popen(
        _train_command(tmp_path / "killed", *checked),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + 300
    logs: list[Path] = []
    while not (logs and len(logs[0].read_text().splitlines()) >= 8):  # 7 updates logged
        logs = list((tmp_path / "killed").glob("easy__home-v1*__seed1__*/log.csv"))
        assert time.monotonic() < deadline and killed.poll() is None
        time.sleep(0.1)
    killed.send_signal(signal.SIGKILL)
    killed.wait()
    log = logs[0]
    run = log.parent
    assert json.loads((run / "checkpoint.json").read_text())["update"] == 5
    assert not (run / "summary.json").exists()
    done = subprocess.run(
        _train_command(tmp_path / "killed", *checked, "--resume"), capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    (whole_log,) = (tmp_path / "whole").glob("easy__home-v1*__seed1__*/log.csv")
    whole = seed_columns(whole_log)
    resumed = seed_columns(log)
    assert [int(r["update"]) for r in resumed] == list(range(1, 13))  # no gap, no duplicate
    assert resumed == whole  # same seed, same log
    with open(run / "eval.csv", newline="") as handle:
        checks = list(csv.DictReader(handle))
    assert [int(r["update"]) for r in checks] == [2, 4, 6, 8, 10, 12]
    # the kept best is the policy its row describes, and the final row the last model's
    from sb3_contrib import RecurrentPPO

    from taskdecomp.problem import read_problem
    from taskdecomp.train.trainer import GreedyCheck

    config = TrainConfig.from_dict(json.loads((run / "config.json").read_text()))
    check = GreedyCheck(config, read_problem(run / "problem.json"))
    best = [r for r in checks if r["best"] == "1"][-1]
    summary = json.loads((run / "summary.json").read_text())
    assert summary["best"]["update"] == int(best["update"])
    # the home preset keeps the best check as the run's policy if some start of it
    # succeeded, else the last update's; the last one is kept beside it
    kept = best if float(best["success_rate"]) > 0 else checks[-1]
    assert summary["kept"] == ("best check" if kept is best else "last update")
    for row, model in (
        (best, "best_model.zip"),
        (kept, "model.zip"),
        (checks[-1], "last_model.zip"),
    ):
        result = check(RecurrentPPO.load(run / model, device="cpu"))
        assert result["success_rate"] == float(row["success_rate"])
        assert str(result["length_over_optimum"] or "") == row["length_over_optimum"]


@pytest.mark.slow
def test_an_existing_run_is_never_overwritten_unless_asked(tmp_path):
    config = TrainConfig(
        preset="paper",
        scene="easy",
        frames=2048,
        n_envs=4,
        n_steps=128,
        batch_size=128,
        eval_episodes=0,
    )
    train(config, tmp_path / "run", progress=False)
    before = (tmp_path / "run" / "log.csv").read_text()
    with pytest.raises(RunError, match="--resume to continue it or --force"):
        train(config, tmp_path / "run", progress=False)
    with pytest.raises(RunError, match="the run is finished"):
        train(config, tmp_path / "run", resume=True, progress=False)
    assert (tmp_path / "run" / "log.csv").read_text() == before
    with pytest.raises(RunError, match="nothing to resume"):
        train(config, tmp_path / "other", resume=True, progress=False)


def test_a_task_the_planner_refuses_fails_before_any_file(tmp_path):
    scene = tmp_path / "locked.yaml"
    scene.write_text(
        (DATA / "key_locked_in_kitchen.yaml").read_text()
        + "task: {object: apple, support: table, room: living room}\n"
    )
    with pytest.raises(TaskdecompError, match="cannot be done"):
        train(
            TrainConfig(preset="paper", scene=str(scene), frames=2048),
            tmp_path / "run",
            progress=False,
        )
    assert not (tmp_path / "run").exists()


def test_bad_settings_are_refused():
    with pytest.raises(ConfigError, match="choose one of: sparse, dense, potential"):
        TrainConfig(preset="paper", reward="shaped").check()
    with pytest.raises(ConfigError, match="must divide"):
        TrainConfig(preset="paper", batch_size=300).check()
    with pytest.raises(
        ConfigError, match=r"frames \(--frames\) must be in \[1, 10000000000\], got 0"
    ):
        TrainConfig(preset="paper", frames=0).check()
    with pytest.raises(ConfigError, match="unknown setting"):
        TrainConfig.from_dict({"frame": 10})
    with pytest.raises(
        ConfigError, match=r"target_kl \(--target-kl\) must be more than 0, got 0.0"
    ):
        TrainConfig(preset="paper", target_kl=0.0).check()
    with pytest.raises(ConfigError, match=r"idle_penalty \(--idle-penalty\) must be at least 0"):
        TrainConfig(preset="paper", idle_penalty=-0.1).check()


def test_run_names_are_readable_and_exact(tmp_path):
    name = TrainConfig(preset="paper", scene="medium", reward="dense").run_name
    assert re.fullmatch(r"medium__paper__seed1__[0-9a-f]{8}", name)
    assert TrainConfig(preset="paper", reward="dense", shield=False, seed=2).label == (
        "paper-noshield"
    )
    # the shield the reward takes anyway is the same run; any other setting is another run
    assert TrainConfig(preset="paper", shield=True).run_name == name
    other = TrainConfig(preset="paper", learning_rate=3e-4)
    assert other.label == "paper-lr0.0003" and other.run_name != name
    # two scene files of one stem, and one file edited, are different runs
    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "house.yaml").write_text((DATA / "medium_with_pear.yaml").read_text())
    (tmp_path / "b" / "house.yaml").write_text((DATA / "medium_with_pear.yaml").read_text() + "\n")
    a, b = (TrainConfig(preset="paper", scene=str(tmp_path / f / "house.yaml")) for f in "ab")
    assert a.label == b.label == "paper" and a.run_name != b.run_name
    assert a.run_name.startswith("house__paper__seed1__")
    assert TrainConfig(preset="paper", reward="sparse", shield=True).reward_label == "sparse-shield"
    assert TrainConfig(preset="paper", reward="sparse", shield=False).reward_label == "sparse"
    assert (
        TrainConfig(preset="paper", algorithm="ppo", observe_subtask=True).reward_label
        == "dense-subtask-ppo"
    )
    assert (
        TrainConfig(preset="paper", navigation=True, target_kl=0.02).reward_label
        == "dense-nav-kl0.02"
    )
    assert (
        TrainConfig(preset="paper", navigation=True, anneal_lr=True).reward_label
        == "dense-nav-anneal"
    )
    assert (
        TrainConfig(preset="paper", navigation=True, idle_penalty=0.1).reward_label
        == "dense-nav-idle0.1"
    )


@pytest.mark.slow
def test_the_lstm_policy_takes_the_sub_task_index_too(tmp_path):
    config = TrainConfig(
        preset="paper", scene="medium", observe_subtask=True, frames=2048, eval_episodes=1
    )
    summary = train(config, tmp_path / "run", progress=False)
    assert (
        summary["run"] == config.run_name
        and config.reward_label == "dense-subtask"
        and summary["updates"] == 1
    )


@pytest.mark.slow
def test_the_lstm_policy_takes_the_target_too(tmp_path):
    config = TrainConfig(
        preset="paper", scene="medium", observe_target=True, frames=2048, eval_episodes=1
    )
    summary = train(config, tmp_path / "run", progress=False)
    assert (
        summary["run"] == config.run_name
        and config.reward_label == "dense-target"
        and summary["updates"] == 1
    )


@pytest.mark.slow
def test_the_lstm_policy_takes_the_kind_and_the_route(tmp_path):
    config = TrainConfig(
        preset="paper",
        scene="medium",
        observe_kind=True,
        observe_route=True,
        frames=2048,
        eval_episodes=1,
    )
    summary = train(config, tmp_path / "run", progress=False)
    assert summary["run"] == config.run_name and config.reward_label == "dense-kind-route"
    assert summary["updates"] == 1


def test_a_model_that_cannot_be_built_leaves_no_run_folder(tmp_path, monkeypatch):

    def broken(config):
        def build(*args, **kwargs):
            raise TypeError("input_size should be of type int")

        return build

    from taskdecomp.train.backends import BACKENDS, Backend

    class Broken(Backend):
        @property
        def cls(self):
            return broken(None)

    monkeypatch.setitem(BACKENDS, "recurrent-ppo", Broken("recurrent-ppo", "", "", True))
    with pytest.raises(TypeError, match="input_size"):
        train(
            TrainConfig(preset="paper", scene="easy", frames=2048), tmp_path / "run", progress=False
        )
    assert not (tmp_path / "run").exists()


@pytest.mark.slow
def test_the_navigation_potential_annealing_and_target_kl_reach_the_trained_model(tmp_path):
    from sb3_contrib import RecurrentPPO

    config = TrainConfig(
        preset="paper",
        scene="easy",
        navigation=True,
        target_kl=0.02,
        anneal_lr=True,
        frames=2 * 2048,
        eval_episodes=1,
    )
    summary = train(config, tmp_path / "run", progress=False)
    assert summary["run"] == config.run_name and config.reward_label == "dense-nav-anneal-kl0.02"
    assert json.loads((tmp_path / "run" / "config.json").read_text())["navigation"] is True
    model = RecurrentPPO.load(tmp_path / "run" / "model.zip", device="cpu")
    assert model.target_kl == 0.02
    # the rate falls linearly over the run's frames: half of it halfway, and 0 at the end
    assert model.lr_schedule(0.5) == pytest.approx(config.learning_rate / 2)
    rates = [group["lr"] for group in model.policy.optimizer.param_groups]
    assert rates and all(rate < config.learning_rate for rate in rates)
    from taskdecomp.problem import read_problem
    from taskdecomp.train.envs import env_factory

    env = env_factory(config, read_problem(tmp_path / "run" / "problem.json"))()
    assert env.get_wrapper_attr("_phi") is not None  # the navigation add-on is on
    env.reset(seed=0)
    assert "shaping" in env.step(2)[4]


def test_the_greedy_check_prefers_success_then_shorter_episodes():
    from taskdecomp.train.trainer import GreedyCheck

    ranked = [
        {"success_rate": 0.0, "length_over_optimum": None},
        {"success_rate": 0.5, "length_over_optimum": 1.0},
        {"success_rate": 1.0, "length_over_optimum": 1.3},
        {"success_rate": 1.0, "length_over_optimum": 1.05},
    ]
    assert sorted(ranked, key=GreedyCheck.score) == ranked
    from taskdecomp.problem import resolve

    check = GreedyCheck(
        TrainConfig(preset="paper", scene="hard"),
        resolve(TrainConfig(preset="paper", scene="hard")),
    )
    assert sorted(check.seeds) == sorted(check.optimum) == [0, 1, 2, 3]
    for direction, seed in check.seeds.items():
        check.env.reset(seed=seed)
        assert check.env.unwrapped.agent_dir == direction


@pytest.mark.slow
@pytest.mark.parametrize(
    "measure, label, stop_update, ratio",
    [("longest", "opt1.1", 6, ("longest_over_optimum", 1.08)),
     ("mean", "optmean1.1", 4, ("length_over_optimum", 1.05))],
)  # fmt: skip
def test_a_near_optimal_greedy_check_stops_the_run_with_that_policy(
    tmp_path, monkeypatch, measure, label, stop_update, ratio
):
    import torch
    from sb3_contrib import RecurrentPPO

    from taskdecomp.train.trainer import GreedyCheck

    # the check's verdicts are scripted (a real one needs a long run); training is real
    verdicts = iter([(0.5, 1.0, 1.0), (1.0, 1.05, 1.3), (1.0, 1.02, 1.08), (1.0, 1.0, 1.0)])
    checked = {}

    def scripted(self, model):
        success, mean, longest = next(verdicts)
        checked[model.num_timesteps] = {k: v.clone() for k, v in model.policy.state_dict().items()}
        return {"success_rate": success, "length_over_optimum": mean,
                "longest_over_optimum": longest}  # fmt: skip

    monkeypatch.setattr(GreedyCheck, "__call__", scripted)
    config = TrainConfig(preset="paper", scene="easy", frames=20 * 2048, eval_interval=2, stop_when_optimal=1.1,
                         optimal_measure=measure, eval_episodes=0)  # fmt: skip
    summary = train(config, tmp_path / "run", progress=False)
    # 'longest': the third check is the first with every start within 1.1x; 'mean': the
    # second already has the mean within it (its longest start at 1.3x). The run ends there.
    assert summary["run"] == config.run_name and config.reward_label == f"dense-{label}"
    assert summary["stopped_early"] and summary["updates"] == stop_update
    assert summary["best"]["update"] == stop_update and summary["best"][ratio[0]] == ratio[1]
    final = RecurrentPPO.load(tmp_path / "run" / "model.zip", device="cpu").policy.state_dict()
    at_check = checked[max(checked)]
    assert all(torch.equal(final[k], at_check[k]) for k in final)
    with pytest.raises(ConfigError, match="needs a factor of 1 or more and an eval_interval"):
        TrainConfig(preset="paper", stop_when_optimal=1.1).check()
    with pytest.raises(ConfigError, match="unknown optimal_measure 'median'; choose one of"):
        TrainConfig(
            preset="paper", stop_when_optimal=1.1, eval_interval=5, optimal_measure="median"
        ).check()


@pytest.mark.slow
@pytest.mark.parametrize(
    ("settings", "label"),
    [
        ({"stop_when_solved": 3, "eval_interval": 2, "stop_when_optimal": 1.1}, "slr0.0001-opt1.1"),
        ({"solved_hold": 3}, "slr0.0001-hold3"),  # its own hold, in a run trained to its frames
    ],
    ids=["the-stop's-hold", "its-own-hold"],
)
def test_the_solved_learning_rate_takes_over_at_the_end_of_the_hold(
    tmp_path, monkeypatch, settings, label
):
    from sb3_contrib import RecurrentPPO

    from taskdecomp.train.trainer import GreedyCheck

    rates = []
    original = RecurrentPPO.train

    def recording(self):
        original(self)
        rates.append(self.policy.optimizer.param_groups[0]["lr"])

    monkeypatch.setattr(RecurrentPPO, "train", recording)
    monkeypatch.setattr(GreedyCheck, "__call__", lambda self, model: {
        "success_rate": 0.5, "length_over_optimum": 1.0, "longest_over_optimum": 1.0})  # fmt: skip
    # easy with the shield is solved from the first update: the hold of 3 ends at update 3
    config = TrainConfig(preset="paper", scene="easy", frames=6 * 2048, solved_learning_rate=1e-4, save_interval=4,
                         eval_episodes=0, **settings)  # fmt: skip
    summary = train(config, tmp_path / "run", progress=False)
    assert summary["run"] == config.run_name and config.reward_label == f"dense-{label}"
    assert rates == [1e-3, 1e-3, 1e-4, 1e-4, 1e-4, 1e-4] and summary["updates"] == 6
    # the checkpoint a resumed run starts from keeps the new rate
    saved = json.loads((tmp_path / "run" / "checkpoints" / "update00004.json").read_text())
    assert saved["learning_rate"] == 1e-4
    with pytest.raises(ConfigError, match="stop_when_optimal to train on past it"):
        TrainConfig(preset="paper", stop_when_solved=50, solved_learning_rate=1e-4).check()
    with pytest.raises(ConfigError, match="give one of them too"):
        TrainConfig(preset="paper", solved_hold=50).check()


@pytest.mark.slow
def test_the_best_check_kept_is_the_runs_policy_and_its_evaluation(tmp_path, monkeypatch):
    from sb3_contrib import RecurrentPPO

    from taskdecomp.problem import read_problem
    from taskdecomp.train.evaluation import GreedyCheck, evaluate

    # the checks at updates 2, 4 and 6 (and the last, 6, once): scripted so that update 4's
    # is best; training and the evaluations are real
    scripted = iter([(0.5, 1.3), (1.0, 1.0), (0.75, 1.2)] * 2)

    def scripted_check(self, model):
        success, ratio = next(scripted)
        return {"success_rate": success, "length_over_optimum": ratio,
                "longest_over_optimum": ratio}  # fmt: skip

    monkeypatch.setattr(GreedyCheck, "__call__", scripted_check)
    settings = dict(scene="easy", frames=6 * 2048, max_steps=100, eval_interval=2, eval_episodes=6)
    runs = {}
    for keep in (False, True):
        config = TrainConfig(preset="paper", **settings, keep_best=keep)
        runs[keep] = (config, train(config, tmp_path / str(keep), progress=False))
    (config, kept), (_, last) = runs[True], runs[False]
    assert kept["run"] == config.run_name and config.reward_label == "dense-best"
    assert kept["best"] == last["best"]
    assert kept["best"]["update"] == 4
    # the same training; only which policy is the run's differs
    assert seed_columns(tmp_path / "True" / "log.csv") == seed_columns(
        tmp_path / "False" / "log.csv"
    )
    assert kept["evaluation"] == last["evaluation_best"]
    assert kept["evaluation_last"] == last["evaluation"]
    assert "evaluation_best" not in kept and "evaluation_last" not in last
    folder = tmp_path / "True"
    assert (folder / "model.zip").read_bytes() == (folder / "best_model.zip").read_bytes()
    problem = read_problem(folder / "problem.json")
    model = RecurrentPPO.load(folder / "last_model.zip", device="cpu")
    assert evaluate(config, model, 6, problem) == kept["evaluation_last"]
    assert not (tmp_path / "False" / "last_model.zip").exists()
    assert kept["kept"] == "best check" and kept["best"]["success_rate"] > 0 and "kept" not in last


@pytest.mark.slow
def test_a_run_none_of_whose_checks_succeeded_keeps_its_last_policy(tmp_path):
    from sb3_contrib import RecurrentPPO

    # two updates on hard: the greedy policy succeeds from no start at either check
    config = TrainConfig(preset="paper", scene="hard", frames=2 * 2048, eval_interval=1, keep_best=True,
                         eval_episodes=2, max_steps=50)  # fmt: skip
    summary = train(config, tmp_path / "run", progress=False)
    assert summary["best"]["success_rate"] == 0 and summary["best"]["update"] == 1
    assert summary["kept"] == "last update"
    assert summary["evaluation_last"] == summary["evaluation"]
    kept, last = (RecurrentPPO.load(tmp_path / "run" / name, device="cpu").policy.state_dict()
                  for name in ("model.zip", "last_model.zip"))  # fmt: skip
    first = RecurrentPPO.load(tmp_path / "run" / "best_model.zip", device="cpu").policy
    assert all(torch.equal(kept[k], last[k]) for k in kept)
    assert not all(torch.equal(kept[k], v) for k, v in first.state_dict().items())


@pytest.mark.slow
def test_a_run_stopped_by_the_solved_hold_still_checks_its_final_policy(tmp_path):
    # easy with the shield is solved from the first update; the hold of 2 ends it at update 2,
    # before the first interval's check at 5
    config = TrainConfig(preset="paper", scene="easy", frames=10 * 2048, stop_when_solved=2, eval_interval=5,
                         eval_episodes=0)  # fmt: skip
    summary = train(config, tmp_path / "run", progress=False)
    assert summary["stopped_early"] and summary["updates"] == 2
    with open(tmp_path / "run" / "eval.csv", newline="") as handle:
        assert [int(row["update"]) for row in csv.DictReader(handle)] == [2]
    assert summary["best"]["update"] == 2 and (tmp_path / "run" / "best_model.zip").is_file()


def test_frames_to_solve_by_hand():
    rows = [
        {"frames": 2048 * i, "success_rate": s}
        for i, s in enumerate([0.1, 0.9, 0.95, 0.8, 0.92, 1.0], 1)
    ]
    assert frames_to_solve(rows) == 5 * 2048
    assert frames_to_solve(rows[:3]) == 2 * 2048
    assert frames_to_solve(rows[:1]) is None
    assert solved_for(rows) == 2


@pytest.mark.slow
def test_the_train_command_refuses_bad_flags():
    done = subprocess.run(
        [sys.executable, "-m", "taskdecomp.cli", "train", "--reward", "shaped"],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 2 and "choose one of: sparse, dense, potential" in done.stderr
    done = subprocess.run(
        [sys.executable, "-m", "taskdecomp.cli", "train", "--scene", "kitchenn"],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 2 and "not a bundled scene" in done.stderr


def test_a_task_in_words_and_sub_tasks_that_block_every_solution(tmp_path, monkeypatch):
    config = TrainConfig(
        preset="paper", scene="hard", task="put the key in the fridge", frames=2048
    )
    assert config.run_name.startswith("hard-key-in-fridge__paper__seed1__")
    scene, task, _ = config.scene_task_spec()
    assert (task.object, task.support, task.relation) == ("key", "fridge", "in")
    # hard's sub-tasks without putting the key down (the seed code's fault): verify refuses
    import taskdecomp.planner.cache as cache
    from taskdecomp.planner import SubTask

    broken = (SubTask("take", "key"), SubTask("open", "door", key="key"), SubTask("open", "fridge"),
              SubTask("take", "apple", "fridge"), SubTask("put", "apple", "table"))  # fmt: skip
    plan = {"plan": [], "subtasks": [s.to_dict() for s in broken]}
    monkeypatch.setattr(cache, "cached_plan", lambda scene, tasks, **kwargs: plan)
    with pytest.raises(TaskdecompError, match="verify finds no solution: sub-task 4 of 5"):
        train(
            TrainConfig(preset="paper", scene="hard", frames=2048), tmp_path / "run", progress=False
        )
    assert not (tmp_path / "run").exists()


def _small_command(runs_dir: Path, algorithm: str, *extra: str) -> list[str]:
    return [
        sys.executable, "-m", "taskdecomp.cli", "train", "--scene", "medium", "--seed", "5",
        "--algorithm", algorithm, "--n-envs", "4", "--n-steps", "64", "--batch-size", "64",
        "--frames", str(12 * 256), "--max-steps", "150", "--save-interval", "2", "--no-progress",
        "--eval-episodes", "0", "--runs-dir", str(runs_dir), *extra,
    ]  # fmt: skip


def _kill_after(command: list[str], runs_dir: Path, rows: int) -> Path:
    """Start ``command``, SIGKILL it once its log has ``rows`` rows; the run's folder."""
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 300
    while True:
        logs = list(runs_dir.glob("*/log.csv"))
        if logs and len(logs[0].read_bytes().splitlines()) > rows:
            break
        assert time.monotonic() < deadline and process.poll() is None
        time.sleep(0.02)
    process.send_signal(signal.SIGKILL)
    process.wait()
    # its rollout workers, forked with its command line, end on their own
    deadline = time.monotonic() + 15
    while _processes_naming(runs_dir):
        assert time.monotonic() < deadline, "a worker outlived the killed run"
        time.sleep(0.2)
    return logs[0].parent


def _processes_naming(path: Path) -> list[int]:
    found = []
    for cmdline in Path("/proc").glob("[0-9]*/cmdline"):
        try:
            if str(path).encode() in cmdline.read_bytes():
                found.append(int(cmdline.parent.name))
        except OSError:
            continue
    return found


@pytest.mark.slow
@pytest.mark.parametrize(
    "algorithm, extra",
    [
        ("recurrent-ppo", ()),
        ("ppo", ()),
        ("recurrent-ppo", ("--rollout-workers", "2")),
        ("recurrent-ppo", ("--rollout-workers", "2", "--separate-critic")),
    ],
    ids=["recurrent-ppo", "ppo", "recurrent-ppo-2-workers", "separate-critic-2-workers"],
)
def test_a_run_killed_at_any_update_resumes_into_the_uninterrupted_log(tmp_path, algorithm, extra):
    # medium with short episodes: episodes end inside rollouts, and the first step after a
    # resume is where an exact copy of the last observation matters (its memory layout too)
    whole_command = _small_command(tmp_path / "whole", algorithm, *extra)
    subprocess.run(whole_command, check=True, capture_output=True)
    (whole_log,) = (tmp_path / "whole").glob("*/log.csv")
    whole = seed_columns(whole_log)
    # the default algorithm killed early, midway and late; the others midway (the suite's
    # time: bench/kill_resume.py draws 20 random points per algorithm)
    for rows in (3, 6, 9) if not extra and algorithm == "recurrent-ppo" else (6,):
        runs = tmp_path / f"killed{rows}"
        run = _kill_after(_small_command(runs, algorithm, *extra), runs, rows)
        assert not (run / "summary.json").exists()
        done = subprocess.run(
            _small_command(runs, algorithm, *extra, "--resume"), capture_output=True, text=True
        )
        assert done.returncode == 0, done.stderr
        assert seed_columns(run / "log.csv") == whole, f"killed after {rows} updates"
        assert b"\r\n" in (raw := (run / "log.csv").read_bytes()) and raw.count(b"\n") == raw.count(
            b"\r\n"
        )


@pytest.mark.slow
def test_a_damaged_checkpoint_or_log_is_refused_and_nothing_is_touched(tmp_path):
    runs = tmp_path / "runs"
    run = _kill_after(_small_command(runs, "ppo"), runs, 5)
    before = {p: p.read_bytes() for p in run.rglob("*") if p.is_file()}
    pointer = json.loads((run / "checkpoint.json").read_text())
    state, tensors = (
        run / "checkpoints" / f"{pointer['stem']}{suffix}" for suffix in (".json", ".pt")
    )

    def refused(*says: str) -> None:  # one line naming the file and what to do, no traceback
        done = subprocess.run(
            _small_command(runs, "ppo", "--resume"), capture_output=True, text=True
        )
        assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
        assert all(said in done.stderr for said in says), done.stderr

    # torn, as a kill mid-write would not leave them (each part is written whole or not at all)
    tensors.write_bytes(tensors.read_bytes()[:100])
    refused(f"{tensors}: the checkpoint is damaged", "start the run again with --force")
    tensors.write_bytes(before[tensors])
    state.write_text(state.read_text()[:100])
    refused(f"{state}: the checkpoint is damaged", "--force")
    document = json.loads(before[state])
    state.write_text(json.dumps({**document, "format": 99}))  # a taskdecomp to come
    refused(f"{state}: a checkpoint of format 99", "this taskdecomp (format 2) does not read")
    state.write_bytes(before[state])
    (run / "log.csv").write_text("update,frames\n")  # fewer rows than the checkpoint's update
    done = subprocess.run(_small_command(runs, "ppo", "--resume"), capture_output=True, text=True)
    assert done.returncode == 2 and "the log is damaged" in done.stderr
    (run / "checkpoint.json").write_text("{not json")
    done = subprocess.run(_small_command(runs, "ppo", "--resume"), capture_output=True, text=True)
    assert done.returncode == 2 and "checkpoint.json is damaged" in done.stderr
    # the pointer of a run checkpointed by the taskdecomp that pickled (no format)
    old = {k: v for k, v in pointer.items() if k != "format"}
    (run / "checkpoint.json").write_text(json.dumps(old))
    refused(f"{run / 'checkpoint.json'}: the checkpoint was written by an older taskdecomp")
    (run / "checkpoint.json").write_bytes(before[run / "checkpoint.json"])
    assert sorted(p for p in run.rglob("*") if p.is_file()) == sorted(before)


@pytest.mark.slow
def test_a_run_killed_while_writing_a_checkpoint_resumes_from_the_one_before(tmp_path, monkeypatch):
    config = TrainConfig(preset="paper", scene="medium", seed=5, n_envs=4, n_steps=64, batch_size=64,
                         frames=8 * 256, max_steps=150, save_interval=2, eval_episodes=0)  # fmt: skip
    train(config, tmp_path / "whole", progress=False)
    # the process dies half-way through this file
    train_killed_writing(config, tmp_path / "killed", "update00004", monkeypatch, torn=True)
    assert json.loads((tmp_path / "killed" / "checkpoint.json").read_text())["update"] == 2
    train(config, tmp_path / "killed", resume=True, progress=False)
    assert seed_columns(tmp_path / "killed" / "log.csv") == seed_columns(
        tmp_path / "whole" / "log.csv"
    )


def test_episodes_started_along_the_plan_are_trained_on_not_counted(tmp_path):
    from taskdecomp.problem import resolve
    from taskdecomp.train.envs import env_factory

    def episodes(plan_starts: float) -> list[int]:
        # 40 steps an episode: many end within an update, by the time limit if not sooner
        config = TrainConfig(preset="paper", scene="medium", plan_starts=plan_starts, frames=2048,
                             max_steps=40, eval_episodes=0)  # fmt: skip
        train(config, tmp_path / config.run_name, progress=False)
        with open(tmp_path / config.run_name / "log.csv") as handle:
            return [int(row["episodes"]) for row in csv.DictReader(handle)]

    assert episodes(0.0)[0] > 16 and episodes(1.0) == [0]  # every episode a plan start
    config = TrainConfig(preset="paper", scene="medium", plan_starts=1.0)
    assert config.reward_label == "dense-starts1"
    problem = resolve(config)
    assert "plan_start" in env_factory(config, problem)().reset(seed=0)[1]
    assert "plan_start" not in env_factory(config, problem, evaluation=True)().reset(seed=0)[1]
