"""The experiment runner and the report: grids, skipping finished runs, Ray, fixture logs."""

from __future__ import annotations

import csv
import importlib.util
import json
from pathlib import Path

import pytest

from taskdecomp.cli import main
from taskdecomp.experiments.aggregate import collect, markdown_table, summarize
from taskdecomp.experiments.grid import Grid, GridError, load_grid
from taskdecomp.experiments.report import build_report
from taskdecomp.experiments.runner import plan_runs, run_grid
from taskdecomp.experiments.runs import RunsError, identity_key
from taskdecomp.train.config import TrainConfig
from taskdecomp.train.metrics import LOG_COLUMNS

TINY = {
    "preset": "paper",
    "frames": 256,
    "n_envs": 2,
    "n_steps": 128,
    "batch_size": 128,
    "eval_episodes": 2,
}


def fake_run(
    runs_dir: Path,
    config: TrainConfig,
    successes: list[float],
    finished: bool = True,
    name: str | None = None,
) -> None:
    """A run folder as train writes it, without a model, named the old way (scene, variant,
    seed; no hash): runs are found by their config, never by their names."""
    run = runs_dir / (name or f"{config.scene_label}__{config.reward_label}__seed{config.seed}")
    run.mkdir(parents=True)
    (run / "config.json").write_text(json.dumps(config.to_dict()))
    with open(run / "log.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, LOG_COLUMNS)
        writer.writeheader()
        for update, success in enumerate(successes, start=1):
            writer.writerow({"update": update, "frames": 2048 * update, "fps": 1000, "seconds": update,
                             "episodes": 10, "return_mean": 100 * success, "return_std": 5, "return_min": 0,
                             "return_max": 100, "length_mean": 100 - 50 * success,
                             "success_rate": success, "subtasks_mean": 3 * success})  # fmt: skip
    if finished:
        evaluation = {"greedy": {"success_rate": 1.0, "length_over_optimum": 1.0 + config.seed / 100},
                      "sampled": {"length_over_optimum": 1.05}}  # fmt: skip
        (run / "summary.json").write_text(json.dumps(
            {"run": config.run_name, "final_success_rate": successes[-1], "evaluation": evaluation}
        ))  # fmt: skip


@pytest.fixture
def fixture_runs(tmp_path):
    runs = tmp_path / "runs"
    for seed, dense in (
        (1, [0.2, 0.95, 1.0, 1.0]),
        (2, [0.1, 0.5, 0.92, 1.0]),
        (3, [0.0, 0.3, 0.6, 0.95]),
    ):
        fake_run(
            runs, TrainConfig(preset="paper", scene="medium", reward="dense", seed=seed), dense
        )
        fake_run(
            runs,
            TrainConfig(preset="paper", scene="medium", reward="sparse", seed=seed),
            [0.0, 0.1, 0.2, 0.3],
        )
    return runs


def test_the_table_from_fixture_logs(fixture_runs):
    table = {row["reward"]: row for row in summarize(collect(fixture_runs))}
    dense, sparse = table["dense"], table["sparse"]
    assert dense["frames_to_solve"] == [4096, 6144, 8192]
    assert dense["median"] == 6144 and dense["range"] == (4096, 8192) and dense["solved"] == 3
    assert sparse["solved"] == 0 and sparse["median"] == float("inf")
    text = markdown_table(summarize(collect(fixture_runs)))
    assert "| medium | dense | 3 | 3/3 | 6.1k (4.1k-8.2k) | 0.98 | 1.00 | 1.02 | 1.05 |" in text
    assert "| medium | sparse | 3 | 0/3 | never (never-never) |" in text


def test_the_report_is_built_from_fixture_logs(fixture_runs, tmp_path):
    report = build_report(fixture_runs, tmp_path / "report", "fixture")
    text = report.read_text()
    assert "# fixture" in text and "6.1k (4.1k-8.2k)" in text
    assert "PASS  Theorem 1" in text and "open door; 2. open fridge" in text
    for picture in ("return.png", "success.png"):
        assert (tmp_path / "report" / picture).stat().st_size > 5000
    assert "greedy.png" not in text  # no run checked its greedy policy
    assert "## Aggregates with their uncertainty" in text and "IQM [95% CI]" in text
    aggregate = (tmp_path / "report" / "aggregate.md").read_text()
    assert aggregate in text and (tmp_path / "report" / "profile.png").stat().st_size > 5000
    (fixture_runs / "medium__dense__seed1" / "eval.csv").write_text(
        "update,frames,success_rate,length_over_optimum,longest_over_optimum,best\n"
        "5,10240,0.75,1.2,1.3,1\n10,20480,1.0,1.1,1.2,1\n15,30720,1.0,1.0,1.05,1\n"
    )
    checks = {r.path.name: r.checks for r in collect(fixture_runs)}
    assert [c["longest_over_optimum"] for c in checks["medium__dense__seed1"]] == [1.3, 1.2, 1.05]
    assert checks["medium__dense__seed2"] == []
    text = build_report(fixture_runs, tmp_path / "report", "fixture").read_text()
    assert "![greedy checks](greedy.png)" in text
    assert (tmp_path / "report" / "greedy.png").stat().st_size > 5000


def test_dry_run_lists_the_grid_and_finished_runs_are_skipped(fixture_runs, capsys):
    assert main(["experiment", "--preset", "paper", "--scenes", "medium", "hard", "--seeds", "1",
                 "4", "--dry-run", "--runs-dir", str(fixture_runs)]) == 0  # fmt: skip
    out = capsys.readouterr().out
    assert "skip   " + str(fixture_runs / "medium__dense__seed1") in out
    assert (
        "start  " + str(fixture_runs / TrainConfig(preset="paper", scene="medium", seed=4).run_name)
        in out
    )
    assert out.count("start") == 6 and out.count("skip") == 2


def test_publishing_copies_the_compact_logs_of_the_finished_runs_asked_for(fixture_runs, tmp_path):
    from taskdecomp.experiments.publish import compact_copy

    fake_run(fixture_runs, TrainConfig(preset="paper", scene="hard", seed=1), [0.5], finished=False)
    checked = fixture_runs / "medium__dense__seed2"
    (checked / "eval.csv").write_text(
        "update,frames,success_rate,length_over_optimum,longest_over_optimum,best\n"
        "5,10240,1.0,1.1,1.2,1\n"
    )
    (checked / "model.zip").write_bytes(b"not copied: only seed 1's model goes")
    dest = tmp_path / "published"
    keys = {identity_key(TrainConfig(preset="paper", scene=s, reward=r, seed=n))
            for s, r, n in (("medium", "dense", 2), ("medium", "sparse", 1), ("hard", "dense", 1))}  # fmt: skip
    assert compact_copy(fixture_runs, dest, keys) == 2  # the hard run is not finished
    assert sorted(p.name for p in dest.iterdir()) == [
        "medium__dense__seed2",
        "medium__sparse__seed1",
    ]
    assert sorted(p.name for p in (dest / "medium__dense__seed2").iterdir()) == [
        "config.json", "eval.csv", "log.csv", "summary.json"
    ]  # fmt: skip
    assert (dest / "medium__dense__seed2" / "log.csv").read_text() == (
        checked / "log.csv"
    ).read_text()
    assert not (dest / "medium__sparse__seed1" / "eval.csv").exists()


def test_a_run_with_a_checkpoint_is_resumed(tmp_path):
    config = TrainConfig(preset="paper", scene="medium", seed=9)
    fake_run(tmp_path, config, [0.1], finished=False)
    (tmp_path / "medium__dense__seed9" / "checkpoint.json").write_text("{}")
    assert [action for _, _, action in plan_runs([config], tmp_path)] == ["resume"]


def test_grid_files(tmp_path):
    path = tmp_path / "grid.yaml"
    path.write_text(
        "preset: paper\nscenes: [medium, hard]\nrewards: [dense]\nshields: [default, false]\n"
        "seeds: [1, 2]\nsettings: {frames: 4096}\n"
    )
    names = [c.run_name[:-10] for c in load_grid(path).configs()]
    assert names == [
        "medium__paper__seed1", "medium__paper__seed2", "medium__paper-noshield__seed1",
        "medium__paper-noshield__seed2", "hard__paper__seed1", "hard__paper__seed2",
        "hard__paper-noshield__seed1", "hard__paper-noshield__seed2",
    ]  # fmt: skip
    path.write_text("scenes: [medium]\nseedz: [1]\n")
    with pytest.raises(GridError, match="Did you mean 'seeds'"):
        load_grid(path)
    path.write_text("rewards: [shaped]\n")
    with pytest.raises(GridError, match="unknown reward 'shaped'"):
        load_grid(path)


@pytest.mark.slow
@pytest.mark.skipif(
    importlib.util.find_spec("ray") is None, reason="Ray, the extra: pip install 'taskdecomp[ray]'"
)
def test_the_ray_backend_runs_two_tiny_runs_on_a_local_ray(tmp_path):
    grid = Grid.of(("easy",), ("dense", "sparse"), (None,), (1,), TINY)
    summaries = run_grid(grid.configs(), tmp_path, backend="ray", say=lambda _: None)
    names = sorted(s["run"] for s in summaries)
    assert names == sorted(config.run_name for config in grid.configs())
    assert ["sparse" in name.split("__")[1] for name in names] == [False, True]
    assert all((tmp_path / s["run"] / "summary.json").is_file() for s in summaries)
    assert run_grid(grid.configs(), tmp_path, backend="ray", say=lambda _: None) == []


@pytest.mark.slow
def test_the_local_pool_runs_and_an_unknown_scene_fails_first(tmp_path, capsys):
    assert main(["experiment", "--scenes", "easy", "--rewards", "dense", "--frames", "256",
                 "--set", "n_envs=2", "--set", "batch_size=128", "--set", "eval_episodes=2", "--runs-dir", str(tmp_path / "runs"),
                 "--workers", "1"]) == 0  # fmt: skip
    assert len(list((tmp_path / "runs").glob("easy__home-v1*__seed1__*/summary.json"))) == 1
    assert (tmp_path / "runs" / "report" / "report.md").is_file()
    assert main(["experiment", "--scenes", "attic", "--runs-dir", str(tmp_path / "other")]) == 2
    assert "no scene 'attic'" in capsys.readouterr().err and not (tmp_path / "other").exists()


def test_runs_are_matched_by_their_whole_config_never_by_name(fixture_runs):
    # the same label and seed with another learning rate is another run: never skipped
    other = TrainConfig(preset="paper", scene="medium", reward="dense", seed=1, learning_rate=3e-4)
    [(config, run_dir, action)] = plan_runs([other], fixture_runs)
    assert action == "start" and run_dir == fixture_runs / other.run_name
    # the shield the reward takes anyway is the same run as the default one
    [(_, run_dir, action)] = plan_runs(
        [TrainConfig(preset="paper", seed=1, shield=True)], fixture_runs
    )
    assert action == "skip" and run_dir.name == "medium__dense__seed1"
    # a folder of the new run's name holding some other run is refused, not overwritten
    squatter = fixture_runs / other.run_name
    squatter.mkdir()
    (squatter / "config.json").write_text(json.dumps(TrainConfig(preset="paper", seed=7).to_dict()))
    with pytest.raises(RunsError, match="holds another run"):
        plan_runs([other], fixture_runs)


def test_the_table_keeps_runs_that_differ_in_an_unnamed_setting_apart(fixture_runs):
    for seed in (1, 2):
        fake_run(
            fixture_runs,
            TrainConfig(preset="paper", seed=seed, learning_rate=3e-4),
            [1.0, 1.0],
            name=f"lr{seed}",
        )
    rewards = sorted(row["reward"] for row in summarize(collect(fixture_runs)))
    assert rewards == ["dense [learning_rate=0.0003]", "dense [learning_rate=0.001]", "sparse"]


def test_grids_sweep_any_setting_with_variants(tmp_path):
    path = tmp_path / "grid.yaml"
    path.write_text(
        "preset: paper\naxes: {learning_rate: [0.001, 0.0003], seed: [1, 2]}\n"
        "settings: {scene: hard, frames: 4096}\n"
        "variants: [{}, {navigation: true}]\n"
    )
    configs = load_grid(path).configs()
    assert [(c.reward_label, c.learning_rate, c.seed) for c in configs] == [
        ("dense", 0.001, 1), ("dense", 0.001, 2), ("dense", 0.0003, 1), ("dense", 0.0003, 2),
        ("dense-nav", 0.001, 1), ("dense-nav", 0.001, 2), ("dense-nav", 0.0003, 1),
        ("dense-nav", 0.0003, 2),
    ]  # fmt: skip
    assert all(c.scene == "hard" and c.frames == 4096 for c in configs)
    assert len({c.run_name for c in configs}) == 8
    path.write_text("axes: {learning_rat: [0.1]}\n")
    with pytest.raises(
        GridError, match="axes.learning_rat: not a training setting. Did you mean 'learning_rate'"
    ):
        load_grid(path)
    path.write_text("shields: ['yes']\n")
    with pytest.raises(GridError, match="a shield is true, false or default, got 'yes'"):
        load_grid(path)


def test_the_report_describes_the_task_each_run_trained_on(fixture_runs, tmp_path):
    from taskdecomp.problem import resolve

    config = TrainConfig(preset="paper", scene="hard", task="put the key in the fridge", seed=1)
    fake_run(fixture_runs, config, [1.0, 1.0])
    problem = resolve(config)
    (
        fixture_runs / f"{config.scene_label}__{config.reward_label}__seed1" / "problem.json"
    ).write_text(json.dumps(problem.to_dict()))
    text = build_report(fixture_runs, tmp_path / "report", "fixture").read_text()
    assert "### hard: put the key in the fridge in the kitchen" in text
    assert "### medium: put the apple on the table in the living room" in text


@pytest.mark.parametrize(
    "study",
    [
        "houses",
        "houses/stable",
        "houses/heldout",
        "houses/drops",
        "houses/heldout-routed",
        "houses/stopped",
        "houses/guard",
        "houses/heldout-guard",
        "houses/separate",
        "houses/forget",
        "houses/heldout-forget",
        "houses/three",
        "temporal",
        "trainer",
    ],
)
def test_a_published_run_keeps_the_identity_its_folder_is_named_by(study, monkeypatch):
    # a new setting must not change the ids of runs made before it: the runner would train
    # them again, and --resume would not find them. (The studies of 2026-12-14, under
    # docs/results/logs and long/, were named by the identities of their day.)
    from taskdecomp.train.config import read_run_config

    root = Path(__file__).parents[2]
    monkeypatch.chdir(root)  # the scenes of published runs are named from the repository
    logs = root / "docs" / "results" / study / "logs"
    folders = sorted(p.parent for p in logs.glob("*/config.json"))
    assert folders
    for folder in folders:
        assert read_run_config(folder).run_name == folder.name, folder


def test_a_grid_on_local_workers_reports_each_runs_frames_as_it_moves(tmp_path):
    # the demo's three runs trained for minutes with nothing printed between their starts
    # and their ends
    import time

    from taskdecomp.experiments.runner import Progress

    run = tmp_path / "medium__home-v1__seed1__00000000"
    run.mkdir()
    log = run / "log.csv"
    log.write_text(",".join(LOG_COLUMNS) + "\n")

    def row(frames: int, success: str) -> str:
        values = {c: "1" for c in LOG_COLUMNS} | {"frames": str(frames), "success_rate": success}
        return ",".join(values[c] for c in LOG_COLUMNS) + "\n"

    said: list[str] = []
    progress = Progress([({"frames": 409600}, str(run), "start")], said.append, every=0.05)
    assert progress.lines() == []  # no update yet
    log.write_text(log.read_text() + row(2048, ""))
    assert progress.lines() == [f"  {run.name}: 2,048 of 409,600 frames (0%), success -"]
    assert progress.lines() == []  # nothing moved
    log.write_text(log.read_text() + row(204800, "0.75") + "3,206848,1")  # the last row cut
    (line,) = progress.lines()
    assert line.endswith("204,800 of 409,600 frames (50%), success 0.75")
    log.write_text(log.read_text() + "\n" + row(409600, "1.0"))  # the cut row is an odd one
    with progress:
        time.sleep(0.3)
    assert said and said[-1].endswith("409,600 of 409,600 frames (100%), success 1.00")
