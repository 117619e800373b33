"""Kills at random points (SIGKILL, SIGTERM) of train, experiment and report: nothing lost,
nothing mixed, and an exact resume. (bench/kill_resume.py runs 20 points per algorithm.)"""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bad_input_cases import make_output_fixtures
from run_folders import seed_columns
from taskdecomp.outputs import REPORT_FILES

ROOT = Path(__file__).parents[2]
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "src")}


def _cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "taskdecomp.cli", *args]


def _killed(command: list[str], after: float, how: int, cwd: Path | None = None) -> bool:
    """Run ``command``, killing it and its children ``after`` seconds in; whether it was
    still running then."""
    process = subprocess.Popen(command, env=ENV, cwd=cwd, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL, start_new_session=True)  # fmt: skip
    try:
        process.wait(timeout=after)
        return False
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, how)
        process.wait()
        return True


def _train(runs: Path, *extra: str) -> list[str]:
    return _cli("train", "--scene", "medium", "--seed", "5", "--algorithm", "ppo", "--n-envs", "4",
                "--n-steps", "64", "--batch-size", "64", "--frames", str(8 * 256),
                "--max-steps", "150", "--save-interval", "2", "--no-progress", "--eval-episodes",
                "0", "--runs-dir", str(runs), *extra)  # fmt: skip


@pytest.mark.slow
def test_train_killed_at_random_moments_resumes_into_the_same_log(tmp_path):
    started = time.monotonic()
    subprocess.run(_train(tmp_path / "whole"), env=ENV, check=True, capture_output=True)
    seconds = time.monotonic() - started
    (whole,) = (tmp_path / "whole").glob("*/log.csv")
    chance = random.Random(31)
    for how in (signal.SIGKILL, signal.SIGTERM):
        runs = tmp_path / how.name
        if not _killed(_train(runs), chance.uniform(0.3, 0.9) * seconds, how):
            continue  # finished first: nothing to resume
        resume = ("--resume",) if list(runs.glob("*/config.json")) else ()
        done = subprocess.run(_train(runs, *resume), env=ENV, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        (log,) = runs.glob("*/log.csv")
        assert seed_columns(log) == seed_columns(whole), how.name


def _experiment(runs: Path) -> list[str]:
    settings = ["n_envs=4", "n_steps=64", "batch_size=64", "save_interval=2",
                "eval_episodes=0", "max_steps=150"]  # fmt: skip
    return _cli("experiment", "--scenes", "medium", "--rewards", "dense", "sparse", "--frames",
                str(6 * 256), "--workers", "1", "--runs-dir", str(runs),
                *[f"--set={s}" for s in settings])  # fmt: skip


@pytest.mark.slow
def test_an_experiment_killed_midway_runs_on_into_the_same_logs(tmp_path):
    started = time.monotonic()
    subprocess.run(_experiment(tmp_path / "whole"), env=ENV, check=True, capture_output=True)
    seconds = time.monotonic() - started
    killed = tmp_path / "killed"
    assert _killed(_experiment(killed), random.Random(7).uniform(0.4, 0.7) * seconds,
                   signal.SIGKILL)  # fmt: skip
    done = subprocess.run(_experiment(killed), env=ENV, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    whole = {p.parent.name: seed_columns(p) for p in (tmp_path / "whole").glob("*/log.csv")}
    again = {p.parent.name: seed_columns(p) for p in killed.glob("*/log.csv")}
    assert len(whole) == 2 and again == whole
    assert (killed / "report" / "report.md").is_file()


@pytest.mark.slow
def test_a_report_killed_midway_leaves_the_old_report_or_the_new_one_whole(tmp_path):
    make_output_fixtures(tmp_path)
    report = _cli("report", "runs", "--out", "out")
    subprocess.run([*report, "--title", "old"], env=ENV, cwd=tmp_path, check=True,
                   capture_output=True)  # fmt: skip
    old = (tmp_path / "out" / "report.md").read_text()
    started = time.monotonic()
    subprocess.run([*report, "--title", "timed"], env=ENV, cwd=tmp_path, check=True,
                   capture_output=True)  # fmt: skip
    seconds = time.monotonic() - started
    chance = random.Random(5)
    for how in (signal.SIGKILL, signal.SIGTERM):
        subprocess.run([*report, "--title", "old"], env=ENV, cwd=tmp_path, check=True,
                       capture_output=True)  # fmt: skip
        _killed([*report, "--title", "new"], chance.uniform(0.5, 1.0) * seconds, how, tmp_path)
        names = {p.name for p in (tmp_path / "out").iterdir()}
        assert names <= REPORT_FILES and "report.md" in names
        text = (tmp_path / "out" / "report.md").read_text()
        assert text == old or text.startswith("# new\n")
    done = subprocess.run(report, env=ENV, cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "docs" / "thesis.txt").read_text() == "a user's thesis\n"
