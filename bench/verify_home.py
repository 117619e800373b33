"""verify at the scale of a home: per home and command, the whole ``taskdecomp verify``
process (seconds and peak memory, its plan from an empty cache and again with the plan
cached), and per start direction the goal-alone search of Theorem 1 as verify runs it
(states kept, seconds, the bounds, proven or not).

The homes: the hand-drawn ones of the tests (``tests/data/homes``: a 14-room house with two
locks in a chain, keys in drawers, one under a sweater; an apartment with a locked study)
and the benches' (``bench/scenes``), or any given as ``SCENE=COMMAND``. The goal: at most
60 s and 1 GB, the goal-alone optimum proven or bounded within 5%, at the default budget.

    python bench/verify_home.py [--budget 200000] [SCENE=COMMAND ...]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from taskdecomp.ltl import resolve_task
from taskdecomp.planner import make_plan
from taskdecomp.scene import load_scene
from taskdecomp.scene.model import DIRECTIONS
from taskdecomp.verify import SceneDFA, Solution, solve
from taskdecomp.verify.search import DEFAULT_STATE_BUDGET

ROOT = Path(__file__).parents[1]
HOMES = ROOT / "tests" / "data" / "homes"
SCENES = ROOT / "bench" / "scenes"
CASES = [
    (HOMES / "house14.yaml", "put the hammer on the bookshelf"),
    (HOMES / "house14.yaml", "put the book on the bed"),
    (HOMES / "apartment.yaml", "put the notebook on the table"),
    (HOMES / "apartment.yaml", "put the notebook on the table and put the book on the bed"),
    (SCENES / "four_rooms.yaml", "put the book on the desk"),
    (SCENES / "house14.yaml", "put the jar on the dining table"),
    (SCENES / "house14.yaml", "put the towel in the laundry basket"),
    (SCENES / "house14.yaml",
     "put the jar on the dining table and put the towel in the laundry basket"),
]  # fmt: skip
SCRIPT = Path(sys.executable).with_name("taskdecomp")


def run_verify(
    scene: Path, command: str, cache: str, budget: int
) -> tuple[float, float, float, dict]:
    """(wall seconds, CPU seconds, peak resident MB, the JSON report) of one
    ``taskdecomp verify``."""
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "report.json"
        args = [str(SCRIPT), "verify", str(scene), command, "--budget", str(budget)]
        started = time.perf_counter()
        process = subprocess.Popen([*args, "--json", str(out)], stdout=subprocess.DEVNULL,
                                   env={**os.environ, "TASKDECOMP_CACHE": cache})  # fmt: skip
        _, status, usage = os.wait4(process.pid, 0)
        seconds = time.perf_counter() - started
        if os.waitstatus_to_exitcode(status) not in (0, 1):
            raise SystemExit(f"taskdecomp verify {scene} {command!r} failed")
        cpu = usage.ru_utime + usage.ru_stime
        return seconds, cpu, usage.ru_maxrss / 1024, json.loads(out.read_text())


def searches(scene: Path, command: str, budget: int) -> list[str]:
    """The goal-alone search from each start direction, as verify runs it (the sub-tasks'
    solution ends it once nothing shorter is left; after one not proven, the rest are not
    searched), one line each."""
    home = load_scene(scene)
    task, spec = resolve_task(home, command, None)
    plan = make_plan(home, [task] if spec is None else [], spec=spec)
    dfa = SceneDFA(home, task, spec)
    lines = []
    for start in dfa.start_states():
        ours = solve(dfa, start, plan.subtasks, budget)
        known = ours if isinstance(ours, Solution) else None
        started = time.perf_counter()
        free = solve(dfa, start, None, budget, known)
        seconds = time.perf_counter() - started
        head = f"  facing {DIRECTIONS[start.direction]:<5} {free.states_explored:>9,} states"
        head += f" {seconds:>7.2f} s   "
        upper = ours.length if known else None
        if isinstance(free, Solution):
            lines.append(f"{head}{free.length} actions, proven (with the sub-tasks {upper})")
            continue
        if free.lower is None:
            lines.append(f"{head}{free.reason}")
            break
        gap = f" ({(upper - free.lower) / upper:.0%} apart)" if upper else ""
        lines.append(f"{head}not proven: at least {free.lower}, at most {upper}{gap}")
        break  # verify searches no other direction then
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--budget", type=int, default=DEFAULT_STATE_BUDGET)
    parser.add_argument("cases", nargs="*", metavar="SCENE=COMMAND")
    args = parser.parse_args()
    cases = [(Path(c.split("=", 1)[0]), c.split("=", 1)[1]) for c in args.cases] or CASES
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"verify on homes, budget {args.budget:,} states (load average {load}; 2 cores)")
    print("  the process: wall and CPU seconds with an empty cache (cold) and the plan cached")
    print("  (warm), peak resident memory; the goal-alone search per start direction as verify")
    print("  runs it (seconds of wall time)")
    for scene, command in cases:
        with tempfile.TemporaryDirectory() as cache:
            cold, cold_cpu, cold_mb, _ = run_verify(scene, command, cache, args.budget)
            warm, warm_cpu, warm_mb, report = run_verify(scene, command, cache, args.budget)
            os.environ["TASKDECOMP_CACHE"] = cache  # the in-process plan reads the cache
            lines = searches(scene, command, args.budget)
        name = scene.relative_to(ROOT) if scene.is_relative_to(ROOT) else scene
        print(f"{name}: {command}")
        verdict = "PASS" if report["passed"] else "FAIL"
        print(f"  process {verdict}: cold {cold:.1f} s ({cold_cpu:.1f} s of CPU), "
              f"warm {warm:.1f} s ({warm_cpu:.1f} s of CPU), "
              f"{max(cold_mb, warm_mb):.0f} MB")  # fmt: skip
        print("\n".join(lines))


if __name__ == "__main__":
    main()
