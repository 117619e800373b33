"""The command parser on its corpus (tests/data/commands.yaml): how many phrasings are read
right, misread (another task, or another order or constraint), wrongly refused, rightly
refused; the time per command with the scene loaded; and what a user waits for, each a fresh
process: ``taskdecomp task SCENE "TEXT"`` and ``taskdecomp --help``.

    python bench/language.py [--rounds 20] [--cold 15] [--corpus FILE] [--show]

``--corpus`` runs another file of that format (its own scenes): the held-out phrasings,
``tests/data/heldout/commands.yaml``, kept apart from the grammar's corpus; ``--show`` lists
each phrasing not read or refused as expected, with what it got.

The fresh processes run with their bytecode cached (in a temporary folder, as an installed
package has it) after one run to write it; wall and CPU seconds (user + system) are the
medians of ``--cold`` runs. The load average is printed beside them: on a shared machine the
wall time is the CPU time plus the wait for a core.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).parents[1]
sys.path.insert(0, str(ROOT / "tests" / "task"))

import yaml  # noqa: E402
from test_commands import CORPUS, REFUSALS  # noqa: E402

from taskdecomp.scene import load_scene  # noqa: E402
from taskdecomp.task import TaskError, parse_command  # noqa: E402

OUTCOMES = ("read right", "MISREAD (another task, order or constraint)", "wrongly refused",
            "rightly refused", "read, though it should be refused",
            "refused, for another reason")  # fmt: skip
#: the commands timed from a fresh process
COLD = [
    ("medium", "put the apple on the table"),
    ("hard", "would you mind putting the key in the fridge, then the apple on the table?"),
    ("tests/data/homes/house14.yaml",
     "put the book on the bookshelf avoiding the garage and keep the office door locked"),
]  # fmt: skip


class Corpus:
    """A corpus file: its scenes (loaded once each) and its commands."""

    def __init__(self, data: dict) -> None:
        self.commands, self.sources, self.loaded = data["commands"], data["scenes"], {}

    def scene(self, name: str):
        if name not in self.loaded:
            source = self.sources[name]
            self.loaded[name] = load_scene(ROOT / source if source.endswith(".yaml") else source)
        return self.loaded[name]

    def expected(self, entry) -> list[tuple[str, str, str]]:
        found = self.scene(entry["scene"])
        pairs = [(part.strip() for part in text.split("->")) for text in entry["tasks"]]
        return [(o, s, found.room_of(found.object(s).cell)) for o, s in pairs]

    def outcome(self, entry) -> tuple[str, str]:
        """(the outcome, what the parser gave: the error, or the tasks and formula)."""
        confirm = (lambda written, meant: True) if entry.get("accept") else None
        try:
            reading = parse_command(self.scene(entry["scene"]), entry["say"], confirm)
        except TaskError as error:
            if "refused" not in entry:
                return "wrongly refused", str(error)
            pattern = REFUSALS[entry["refused"]]
            return ("rightly refused" if re.search(pattern, str(error)) else OUTCOMES[-1],
                    str(error))  # fmt: skip
        got = [(t.object, t.support, t.room) for t in reading.tasks]
        said = f"{[f'{o} -> {s}' for o, s, _ in got]} {reading.spec_text or ''}"
        if "refused" in entry:
            return "read, though it should be refused", said
        if got != self.expected(entry) or reading.spec_text != entry.get("spec"):
            return OUTCOMES[1], said
        return "read right", said


def cold(args: list[str], runs: int, env: dict) -> tuple[float, float]:
    """Median wall and CPU seconds of ``taskdecomp ARGS`` in a fresh process."""
    walls, cpus = [], []
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        started = time.perf_counter()
        done = subprocess.run([sys.executable, "-m", "taskdecomp.cli", *args], env=env,
                              capture_output=True, text=True)  # fmt: skip
        walls.append(time.perf_counter() - started)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
        if done.returncode != 0:
            raise SystemExit(f"taskdecomp {' '.join(args)} failed:\n{done.stderr[-2000:]}")
    return statistics.median(walls), statistics.median(cpus)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=20, help="timed passes over the corpus")
    parser.add_argument("--cold", type=int, default=15, help="fresh processes per command")
    parser.add_argument("--corpus", type=Path, help="a corpus file of that format")
    parser.add_argument("--show", action="store_true", help="list the phrasings not right")
    args = parser.parse_args()
    corpus = Corpus(yaml.safe_load(args.corpus.read_text()) if args.corpus else CORPUS)
    entries = corpus.commands
    counts: dict[str, int] = {}
    for entry in entries:
        result, said = corpus.outcome(entry)
        counts[result] = counts.get(result, 0) + 1
        if args.show and result not in ("read right", "rightly refused"):
            print(f"{result}: {entry['scene']}: {entry['say']!r}\n    {said}")
    scenes = sorted({e["scene"] for e in entries})
    refusals = sum("refused" in e for e in entries)
    name = args.corpus or "tests/data/commands.yaml"
    print(f"corpus {name}: {len(entries)} commands ({len(entries) - refusals} meant, {refusals} to "
          f"refuse) over {len(scenes)} scenes ({', '.join(scenes)})")  # fmt: skip
    for result in OUTCOMES:
        print(f"  {result:<44} {counts.get(result, 0):>4}")
    right = counts.get("read right", 0) + counts.get("rightly refused", 0)
    meant = len(entries) - refusals
    print(f"  accuracy {right / len(entries):.1%}; meant and read right "
          f"{counts.get('read right', 0) / meant:.1%}")  # fmt: skip
    times = []
    for _ in range(args.rounds):
        for entry in entries:
            confirm = (lambda written, meant: True) if entry.get("accept") else None
            started = time.perf_counter()
            with contextlib.suppress(TaskError):
                parse_command(corpus.scene(entry["scene"]), entry["say"], confirm)
            times.append((time.perf_counter() - started) * 1000)
    times.sort()
    print(
        f"time per command, scene loaded ({args.rounds} rounds, {len(times)} parses): "
        f"median {statistics.median(times):.2f} ms, p95 {times[int(0.95 * len(times))]:.2f} ms, "
        f"max {times[-1]:.2f} ms"
    )
    if args.cold <= 0:
        return
    with tempfile.TemporaryDirectory() as folder:
        env = {key: value for key, value in os.environ.items()
               if key != "PYTHONDONTWRITEBYTECODE"}  # fmt: skip
        env |= {"PYTHONPYCACHEPREFIX": str(Path(folder) / "pyc"),
                "TASKDECOMP_CACHE": str(Path(folder) / "cache")}  # fmt: skip
        cold(["task", "medium", "put the apple on the table"], 1, env)  # writes the bytecode
        load = os.getloadavg()[0]
        print(f"a fresh process, {args.cold} runs each, median (load average {load:.1f} on "
              f"{os.cpu_count()} cores):")  # fmt: skip
        wall, cpu = cold(["--help"], args.cold, env)
        print(f"  taskdecomp --help{'':<40} {wall:5.2f} s wall, {cpu:5.2f} s CPU")
        for name, text in COLD:
            wall, cpu = cold(["task", str(ROOT / name) if "/" in name else name, text],
                             args.cold, env)  # fmt: skip
            shown = f'task {Path(name).stem} "{text[:30]}..."'
            print(f"  {shown:<57} {wall:5.2f} s wall, {cpu:5.2f} s CPU")


if __name__ == "__main__":
    main()
