"""A run killed at random points resumes into the uninterrupted run's log, for each algorithm.

For each algorithm: one uninterrupted ``train`` of a small run (medium, 4 envs of 64 frames,
12 updates, a checkpoint every 2), then ``--points`` runs each killed (SIGKILL or SIGTERM, at
random) at a random moment of the uninterrupted run's duration, and resumed (``--resume``
once its config.json is written, else started again, as ``experiment`` does); the resumed
log.csv is compared with the uninterrupted one row for row, the columns that depend on the
machine's speed left out. Prints, per algorithm, how many points resumed into the same log.

    python bench/kill_resume.py [--points 20] [--algorithms ppo ...] [--seed 0]
"""

from __future__ import annotations

import argparse
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))

from run_folders import seed_columns  # noqa: E402

ALGORITHMS = ("recurrent-ppo", "recurrent-ppo-segment", "ppo")
UPDATES = 12


def command(runs: Path, algorithm: str, *extra: str) -> list[str]:
    return [
        sys.executable, "-m", "taskdecomp.cli", "train", "--scene", "medium", "--seed", "5",
        "--algorithm", algorithm, "--n-envs", "4", "--n-steps", "64", "--batch-size", "64",
        "--frames", str(UPDATES * 256), "--max-steps", "150", "--save-interval", "2",
        "--no-progress", "--eval-episodes", "0", "--runs-dir", str(runs), *extra,
    ]  # fmt: skip


def killed_and_resumed(runs: Path, algorithm: str, after: float, how: int) -> tuple[str, Path]:
    """Start a run, kill it ``after`` seconds in with ``how``, resume it; (what happened,
    the run's log)."""
    process = subprocess.Popen(command(runs, algorithm), stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL, start_new_session=True)  # fmt: skip
    try:
        process.wait(timeout=after)
        outcome = "finished before the kill"
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, how)  # the run and its rollout workers, as a shell's kill would
        process.wait()
        outcome = "killed"
    runs.mkdir(parents=True, exist_ok=True)
    folders = [p for p in runs.iterdir() if p.is_dir()]
    run = folders[0] if folders else runs / "none"
    if outcome == "killed":
        resume = ("--resume",) if (run / "config.json").is_file() else ()
        done = subprocess.run(command(runs, algorithm, *resume), capture_output=True, text=True)
        if done.returncode != 0:
            return f"resume failed: {done.stderr.strip()[-200:]}", run / "log.csv"
        if not folders:
            run = next(p for p in runs.iterdir() if p.is_dir())
    return outcome, run / "log.csv"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--points", type=int, default=20)
    parser.add_argument("--algorithms", nargs="+", default=list(ALGORITHMS), choices=ALGORITHMS)
    parser.add_argument("--seed", type=int, default=0, help="seed of the kill points")
    args = parser.parse_args()
    os.environ.setdefault("TASKDECOMP_CACHE", tempfile.mkdtemp(prefix="taskdecomp-bench-"))
    chance = random.Random(args.seed)
    print(f"kill and resume: {args.points} random points per algorithm, {UPDATES} updates a run")
    for algorithm in args.algorithms:
        with tempfile.TemporaryDirectory() as folder:
            tmp = Path(folder)
            started = time.monotonic()
            subprocess.run(command(tmp / "whole", algorithm), check=True, capture_output=True)
            seconds = time.monotonic() - started
            (whole_log,) = (tmp / "whole").glob("*/log.csv")
            whole = seed_columns(whole_log)
            kills, same, early, wrong = 0, 0, 0, []
            for attempt in range(4 * args.points):
                if kills == args.points:
                    break
                after = chance.uniform(0.2, 0.95 * seconds)
                how = chance.choice((signal.SIGKILL, signal.SIGTERM))
                outcome, log = killed_and_resumed(tmp / f"try{attempt}", algorithm, after, how)
                if outcome == "finished before the kill":  # not a point: another is drawn
                    early += 1
                    continue
                kills += 1
                matched = log.is_file() and seed_columns(log) == whole
                same += matched
                if not matched:
                    wrong.append(f"    {how.name} at {after:.1f} s: {outcome}")
            print(
                f"  {algorithm:<22} {same}/{kills} killed runs resumed into the same log "
                f"({early} more finished before their kill; the whole run {seconds:.0f} s)"
            )
            print(*wrong, sep="\n") if wrong else None


if __name__ == "__main__":
    main()
