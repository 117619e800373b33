"""The command parser on its corpus (tests/data/commands.yaml): how many phrasings are read
as meant, refused for the right reason, misread or wrongly refused, and the time per
command with the scene loaded.

    python bench/language.py [--rounds 20]
"""

from __future__ import annotations

import argparse
import contextlib
import re
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).parents[1]
sys.path.insert(0, str(ROOT / "tests" / "task"))

from test_commands import CORPUS, REFUSALS, _expected, scene  # noqa: E402

from taskdecomp.task import TaskError, parse_command  # noqa: E402


def outcome(entry) -> str:
    confirm = (lambda written, meant: True) if entry.get("accept") else None
    try:
        reading = parse_command(scene(entry["scene"]), entry["say"], confirm)
    except TaskError as error:
        if "refused" not in entry:
            return "refused, though meant"
        pattern = REFUSALS[entry["refused"]]
        return "refused as expected" if re.search(pattern, str(error)) else "refused, other reason"
    if "refused" in entry:
        return "read, though it should be refused"
    got = [(t.object, t.support, t.room) for t in reading.tasks]
    return "read as meant" if got == _expected(entry) else "MISREAD (another task)"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=20, help="timed passes over the corpus")
    args = parser.parse_args()
    entries = CORPUS["commands"]
    counts: dict[str, int] = {}
    for entry in entries:
        result = outcome(entry)
        counts[result] = counts.get(result, 0) + 1
    scenes = sorted({e["scene"] for e in entries})
    print(f"corpus: {len(entries)} commands over {len(scenes)} scenes ({', '.join(scenes)})")
    for result in ("read as meant", "refused as expected", "MISREAD (another task)",
                   "read, though it should be refused", "refused, though meant",
                   "refused, other reason"):  # fmt: skip
        print(f"  {result:<36} {counts.get(result, 0):>4}")
    right = counts.get("read as meant", 0) + counts.get("refused as expected", 0)
    print(f"  accuracy {right / len(entries):.1%}")
    times = []
    for _ in range(args.rounds):
        for entry in entries:
            confirm = (lambda written, meant: True) if entry.get("accept") else None
            started = time.perf_counter()
            with contextlib.suppress(TaskError):
                parse_command(scene(entry["scene"]), entry["say"], confirm)
            times.append((time.perf_counter() - started) * 1000)
    times.sort()
    print(
        f"time per command, scene loaded ({args.rounds} rounds, {len(times)} parses): "
        f"median {statistics.median(times):.2f} ms, p95 {times[int(0.95 * len(times))]:.2f} ms, "
        f"max {times[-1]:.2f} ms"
    )


if __name__ == "__main__":
    main()
