"""What a user waits for at the command line: ``plan`` on a home from a fresh process (cold:
nothing planned yet; warm: the plan cache holds it), the time to its first line of output,
``taskdecomp --help`` and ``taskdecomp task``.

Every call is a fresh process running the ``taskdecomp`` script, so the imports count. The
scenes: ``bench/scenes/house14.yaml`` (14 rooms, two locked doors in a chain, two objectives)
and ``bench/scenes/four_rooms.yaml``, or any given. Per scene:

- ``first``: the very first ``plan`` with an empty ``TASKDECOMP_CACHE`` (TextWorld's text
  grammar parsed and kept, the game built, the search run);
- ``new home``: ``plan`` with the plan cache, the kept groundings and homes emptied before each
  call (a home never planned; TextWorld's logic and text grammar kept);
- ``cold``: ``plan`` with the plan cache emptied before each call (a new command on a home
  planned before: the home kept, ``taskdecomp.planner.homes``; TextWorld not loaded);
- ``warm``: ``plan`` again (the plan read from the cache: no TextWorld, no game built).

Each is wall time to the first line (``scene: ...``) and to exit, and the process's CPU
time (user + system: about what wall time would be on an idle machine), median of
``--repeat`` calls. ``--tree NAME=SRC`` runs the same calls on another source tree
(``PYTHONPATH=SRC``, e.g. a ``git archive`` of an older commit), interleaved with this one,
to compare side by side under the same load.

    python bench/plan_latency.py [--repeat 5] [--tree before=/tmp/old/src] [SCENE ...]
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).parent
SCENES = [HERE / "scenes" / "house14.yaml", HERE / "scenes" / "four_rooms.yaml"]
SCRIPT = Path(sys.executable).with_name("taskdecomp")


def cpu() -> float:
    used = resource.getrusage(resource.RUSAGE_CHILDREN)
    return used.ru_utime + used.ru_stime


def call(args: list[str], env: dict) -> tuple[float, float, float]:
    """(seconds to the first line of stdout, seconds to exit, CPU seconds) of one fresh
    process."""
    command = [str(SCRIPT)] if SCRIPT.exists() else [sys.executable, "-m", "taskdecomp.cli"]
    spent = cpu()
    started = time.perf_counter()
    process = subprocess.Popen([*command, *args], env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)  # fmt: skip
    assert process.stdout is not None
    process.stdout.readline()
    first = time.perf_counter() - started
    _, err = process.communicate()
    done = time.perf_counter() - started
    if process.returncode != 0:
        raise SystemExit(f"taskdecomp {' '.join(args)} failed:\n{err[-2000:]}")
    return first, done, cpu() - spent


def load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def median(values: list[float]) -> str:
    return f"{statistics.median(values):.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="*", default=[str(s) for s in SCENES])
    parser.add_argument("--repeat", type=int, default=5, help="calls per figure (median)")
    parser.add_argument("--tree", action="append", default=[], metavar="NAME=SRC",
                        help="also time the source tree SRC, labelled NAME")  # fmt: skip
    args = parser.parse_args()
    trees = {"this tree": None} | dict(item.split("=", 1) for item in args.tree)
    folder = Path(tempfile.mkdtemp(prefix="plan-latency-"))
    envs = {}
    for number, (name, src) in enumerate(trees.items()):
        env = {**os.environ, "TASKDECOMP_CACHE": str(folder / f"cache{number}")}
        if src is not None:
            env["PYTHONPATH"] = str(Path(src).resolve())
        envs[name] = env
    times: dict[tuple[str, str], list[tuple[float, float, float]]] = {}

    def run(name: str, what: str, argv: list[str]) -> None:
        times.setdefault((name, what), []).append(call(argv, envs[name]))

    print(f"seconds of wall time, each call a fresh process, median of {args.repeat}; "
          f"load average before: {load()} on {os.cpu_count()} cores")  # fmt: skip
    try:
        for name in trees:
            for scene in args.scenes:
                run(name, f"first {scene}", ["plan", scene])
        for _ in range(args.repeat):
            for name, env in envs.items():
                run(name, "--help", ["--help"])
                run(name, "task", ["task", "medium", "put the apple on the table"])
                for scene in args.scenes:
                    for kept in ("plans", "grounded", "homes"):
                        shutil.rmtree(Path(env["TASKDECOMP_CACHE"]) / kept, ignore_errors=True)
                    run(name, f"new home {scene}", ["plan", scene])
                    shutil.rmtree(Path(env["TASKDECOMP_CACHE"]) / "plans", ignore_errors=True)
                    run(name, f"cold {scene}", ["plan", scene])
                    run(name, f"warm {scene}", ["plan", scene])
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    print(f"{'command':<52} {'tree':<10} {'1st line':>8} {'exit':>6} {'cpu':>6}")
    for what in dict.fromkeys(what for _, what in times):
        label = {
            "--help": "taskdecomp --help",
            "task": 'taskdecomp task medium "put the apple on the table"',
        }.get(what, what)
        for scene in args.scenes:
            label = label.replace(scene, f"plan {Path(scene).name}")
        for name in trees:
            got = times[name, what]
            firsts, exits, cpus = ([g[i] for g in got] for i in range(3))
            print(f"{label:<52} {name:<10} {median(firsts):>8} {median(exits):>6} "
                  f"{median(cpus):>6}")  # fmt: skip
    print(f"load average after: {load()}")


if __name__ == "__main__":
    main()
