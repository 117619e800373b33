"""What a user waits for on a house of their own before anything trains: plan, verify, and
train's start-up to its first update.

The house is ``bench/scenes/four_rooms.yaml`` (four rooms, the study locked, its key in a
closed drawer, the book on a shelf, two distractors: a 14-command plan), or any scene given.
Each step runs in a fresh process, as a user's command does, so the imports count:

- ``plan``: ``taskdecomp plan`` with an empty plan cache (the first run: the TextWorld game
  built and compiled) and again (the cached game);
- ``verify``: ``taskdecomp verify`` (A1-A4, the abstraction, Theorem 1 and the goal alone
  from every start direction);
- ``train start-up``: a one-update ``taskdecomp train`` (dense, and sparse: its search is
  the goal alone's), its wall time less the update's own (the log's ``seconds``) and less
  nothing else: resolving the problem, building the envs and the model, writing the run
  folder, saving the model.

    python bench/startup.py [SCENE ...]
"""

from __future__ import annotations

import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HOUSE = Path(__file__).parent / "scenes" / "four_rooms.yaml"


def timed(args: list[str], env: dict) -> float:
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "taskdecomp.cli", *args], env=env,
                          capture_output=True, text=True)  # fmt: skip
    seconds = time.perf_counter() - started
    if done.returncode not in (0, 1):  # verify exits 1 on a failed check: still timed
        raise SystemExit(f"taskdecomp {' '.join(args)} failed:\n{done.stderr[-2000:]}")
    return seconds


def startup(scene: str, reward: str, env: dict, folder: Path) -> float:
    runs = folder / f"runs-{reward}"
    wall = timed(["train", "--scene", scene, "--reward", reward, "--frames", "2048",
                  "--eval-episodes", "0", "--no-progress", "--runs-dir", str(runs)],
                 env)  # fmt: skip
    (run,) = [path for path in runs.iterdir() if (path / "log.csv").exists()]
    with open(run / "log.csv") as handle:
        update = float(next(csv.DictReader(handle))["seconds"])
    return wall - update


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="*", default=[str(HOUSE)])
    args = parser.parse_args()
    print("seconds of wall time on this machine, each step a fresh process")
    print(f"{'scene':<28} {'plan 1st':>9} {'plan':>7} {'verify':>7} {'train dense':>12} "
          f"{'train sparse':>13}")  # fmt: skip
    for scene in args.scenes:
        with tempfile.TemporaryDirectory() as folder:
            env = {**os.environ, "TASKDECOMP_CACHE": str(Path(folder) / "cache")}
            first = timed(["plan", scene], env)
            cached = timed(["plan", scene], env)
            checked = timed(["verify", scene], env)
            dense = startup(scene, "dense", env, Path(folder))
            sparse = startup(scene, "sparse", env, Path(folder))
            shutil.rmtree(Path(folder) / "cache", ignore_errors=True)
        print(f"{Path(scene).name:<28} {first:>9.1f} {cached:>7.1f} {checked:>7.1f} "
              f"{dense:>12.1f} {sparse:>13.1f}", flush=True)  # fmt: skip


if __name__ == "__main__":
    main()
