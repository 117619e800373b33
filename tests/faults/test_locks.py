"""Two processes on one run: the second is refused with the holder's pid; the lock ends
with its holder, a SIGKILL included, so that a resume works."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from run_folders import seed_columns
from taskdecomp.files import RunLock
from taskdecomp.train.config import TrainConfig
from taskdecomp.train.trainer import RunError, train

ROOT = Path(__file__).parents[2]
HOLD = (
    "import sys, time; from taskdecomp.files import RunLock; "
    "assert RunLock(sys.argv[1]).acquire(); print('held', flush=True); time.sleep(120)"
)


def _holder(folder: Path) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    process = subprocess.Popen([sys.executable, "-c", HOLD, str(folder)], env=env,
                               stdout=subprocess.PIPE, text=True)  # fmt: skip
    assert process.stdout is not None and process.stdout.readline() == "held\n"
    return process


def test_a_run_held_by_another_process_is_refused_with_its_pid_and_left_alone(tmp_path):
    run = tmp_path / "run"
    holder = _holder(run)
    try:
        with pytest.raises(RunError, match=f"being trained by process {holder.pid}"):
            train(TrainConfig(scene="easy", frames=2048), run, progress=False)
        assert sorted(p.name for p in run.iterdir()) == [".lock"]
    finally:
        holder.kill()
        holder.wait()


@pytest.mark.parametrize("how", [signal.SIGKILL, signal.SIGTERM])
def test_the_lock_ends_with_its_holder_however_it_is_killed(tmp_path, how):
    holder = _holder(tmp_path / "run")
    lock = RunLock(tmp_path / "run")
    assert not lock.acquire(wait=0)
    holder.send_signal(how)
    holder.wait()
    assert lock.acquire(wait=5)
    assert lock.holder() == str(os.getpid())
    lock.release()


def test_a_forked_child_does_not_keep_its_parents_lock(tmp_path):
    lock = RunLock(tmp_path / "run")
    assert lock.acquire()
    child = os.fork()
    if child == 0:  # a rollout worker, say: lives on after its parent lets go
        time.sleep(4)
        os._exit(0)
    try:
        lock.release()
        assert RunLock(tmp_path / "run").acquire(wait=2)  # the child's copy is closed
    finally:
        os.waitpid(child, 0)


def test_a_refused_run_leaves_no_folder_behind(tmp_path):
    with pytest.raises(RunError, match="nothing to resume"):
        train(TrainConfig(scene="easy", frames=2048), tmp_path / "a" / "run", resume=True,
              progress=False)  # fmt: skip
    assert list(tmp_path.iterdir()) == []


def test_force_deletes_a_run_never_a_folder_of_other_files(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    (run / "thesis.txt").write_text("mine")
    with pytest.raises(RunError, match=r"holds files that are not a run's \(thesis.txt\)"):
        train(TrainConfig(scene="easy", frames=2048), run, force=True, progress=False)
    assert (run / "thesis.txt").read_text() == "mine"


def _command(runs: Path) -> list[str]:
    return [sys.executable, "-m", "taskdecomp.cli", "train", "--scene", "easy", "--algorithm",
            "ppo", "--n-envs", "2", "--n-steps", "64", "--batch-size", "64", "--frames",
            str(2000 * 128), "--no-progress", "--eval-episodes", "0", "--runs-dir", str(runs)]  # fmt: skip


@pytest.mark.slow
def test_the_same_train_started_twice_at_once_is_refused_while_the_first_trains(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    runs = tmp_path / "runs"
    first = subprocess.Popen(_command(runs), env=env, stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True)  # fmt: skip
    deadline = time.monotonic() + 300
    while not list(runs.glob("*/log.csv")):
        assert time.monotonic() < deadline and first.poll() is None
        time.sleep(0.05)
    for extra in ((), ("--resume",), ("--force",)):  # none of them may touch the run
        second = subprocess.run([*_command(runs), *extra], env=env, capture_output=True,
                                text=True)  # fmt: skip
        assert first.poll() is None  # the first still trains (2,000 updates)
        assert second.returncode == 2
        assert f"is being trained by process {first.pid}" in second.stderr
    first.send_signal(signal.SIGKILL)
    first.wait()
    (log,) = runs.glob("*/log.csv")
    updates = [int(r["update"]) for r in seed_columns(log)]
    assert updates == list(range(1, len(updates) + 1))  # one writer: no update twice
