"""What a person waits for before the reading of a command: ``taskdecomp task SCENE "TEXT"``
and ``taskdecomp --help`` from a fresh process, and ``taskdecomp plan``'s first line (the
reading, printed before TextWorld, Gymnasium or torch are loaded).

    python bench/task_latency.py [--runs 15] [--idle 120]

Each run is a fresh process with its bytecode cached (in a temporary folder, as an installed
package has it, after one run to write it). For each command: the wall seconds to the line
``understood: ...`` and to the process's end, and its CPU seconds (user + system), medians of
``--runs`` (plan: 3 runs), and the least wall time (the run that waited least for a core).
On a shared machine the wall time is the CPU time plus the wait for a core: ``--idle`` waits
up to that many seconds for the load average to fall below the cores, and the load is printed
beside the figures. Then the modules ``task`` imports, the costliest first (``-X
importtime``), and whether any heavy one (torch, gymnasium, textworld, numpy) is among them.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).parents[1]
#: (label, arguments): the commands timed
COMMANDS = [
    ("--help", ["--help"]),
    ("task medium, one objective", ["task", "medium", "put the apple on the table"]),
    ("task hard, polite and ordered", ["task", "hard", "would you mind putting the key in the "
                                       "fridge, then the apple on the table?"]),
    ("task house14, two constraints", ["task", str(ROOT / "tests/data/homes/house14.yaml"),
                                       "put the book on the bookshelf avoiding the garage and "
                                       "keep the office door locked"]),
    ("task studio, 'instead' and 'where'", ["task", str(ROOT / "tests/data/language/studio.yaml"),
                                            "put the milk where the book is, and the socks on "
                                            "the sofa, actually put the socks on the bed instead"]),
]  # fmt: skip
PLAN = ("plan medium (reading, then the game)", ["plan", "medium", "put the apple on the table"])
HEAVY = ("torch", "gymnasium", "textworld", "numpy")


def run(args: list[str], env: dict) -> tuple[float | None, float, float]:
    """(wall seconds to the 'understood:' line or None, to the end, CPU seconds) of one
    fresh ``taskdecomp ARGS``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    reading = None
    with subprocess.Popen([sys.executable, "-m", "taskdecomp.cli", *args], env=env, text=True,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE) as process:  # fmt: skip
        assert process.stdout is not None and process.stderr is not None
        for line in process.stdout:
            if reading is None and line.startswith("understood:"):
                reading = time.perf_counter() - started
        error = process.stderr.read()
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if process.returncode != 0:
        raise SystemExit(f"taskdecomp {' '.join(args)} failed:\n{error[-2000:]}")
    cpu = after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime
    return reading, wall, cpu


def timed(args: list[str], runs: int, env: dict) -> tuple[float | None, float, float, float]:
    """(median seconds to the reading, median wall, least wall, median CPU) of ``runs``."""
    results = [run(args, env) for _ in range(runs)]
    readings = [r for r, _, _ in results if r is not None]
    walls = [w for _, w, _ in results]
    return (statistics.median(readings) if readings else None, statistics.median(walls),
            min(walls), statistics.median(c for _, _, c in results))  # fmt: skip


def imports(args: list[str], env: dict, top: int = 8) -> tuple[list[tuple[int, str]], set[str]]:
    """(the costliest modules a fresh ``taskdecomp ARGS`` imports at the top level, as
    (microseconds with what they import, name); the heavy modules among all it imports)."""
    done = subprocess.run([sys.executable, "-X", "importtime", "-m", "taskdecomp.cli", *args],
                          env=env, capture_output=True, text=True, check=True)  # fmt: skip
    rows, names = [], set()
    for line in done.stderr.splitlines():
        if not line.startswith("import time:") or "|" not in line or "cumulative" in line:
            continue
        _, cumulative, name = line.split("|")
        names.add(name.strip().split(".")[0])
        if not name.startswith("  "):  # imported by the command itself, not by a module
            rows.append((int(cumulative), name.strip()))
    return sorted(rows, reverse=True)[:top], names & set(HEAVY)


def wait_for_idle(seconds: float) -> None:
    deadline = time.monotonic() + seconds
    while os.getloadavg()[0] >= (os.cpu_count() or 1) and time.monotonic() < deadline:
        time.sleep(5)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=15, help="fresh processes per command")
    parser.add_argument("--idle", type=float, default=120, help="seconds to wait for idle")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        env = {key: value for key, value in os.environ.items()
               if key != "PYTHONDONTWRITEBYTECODE"}  # fmt: skip
        env |= {"PYTHONPYCACHEPREFIX": str(Path(folder) / "pyc"),
                "TASKDECOMP_CACHE": str(Path(folder) / "cache")}  # fmt: skip
        for _, command in [*COMMANDS, PLAN]:
            run(command, env)  # writes the bytecode (and plan's game, as a second run has it)
        wait_for_idle(args.idle)
        load = os.getloadavg()[0]
        print(
            f"a fresh process each run, seconds: median of {args.runs} runs (plan: 3), the "
            f"least wall time; load average {load:.1f} on {os.cpu_count()} cores at the start"
        )
        print(f"  {'command':<40} {'reading':>8} {'wall':>6} {'least':>6} {'CPU':>6}")
        for label, command in [*COMMANDS, PLAN]:
            reading, wall, least, cpu = timed(command, 3 if command is PLAN[1] else args.runs,
                                              env)  # fmt: skip
            shown = "-" if reading is None else f"{reading:.2f}"
            print(f"  {label:<40} {shown:>8} {wall:6.2f} {least:6.2f} {cpu:6.2f}")
        print(f"load average {os.getloadavg()[0]:.1f} at the end")
        rows, heavy = imports(COMMANDS[1][1], env)
        print("task medium's imports, the costliest first (ms, with what each imports; one run):")
        for microseconds, name in rows:
            print(f"  {name:<40} {microseconds / 1000:6.1f}")
        print(
            f"heavy modules imported by task: {', '.join(sorted(heavy)) or 'none'} "
            f"(of {', '.join(HEAVY)})"
        )


if __name__ == "__main__":
    main()
