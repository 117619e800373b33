"""The bad-input corpus (tests/data/bad/, tests/data/bad_commands*.yaml and
tests/data/bad_outputs.yaml) run through the command line in this process: how many cases end
in each outcome, and the slowest. The goal: every bad input refused cleanly (one line naming
the fault and the fix, exit 2, nothing written, changed or removed) and every good one
accepted: 0 tracebacks, 0 internal errors, 0 hangs, 0 multi-line refusals, 0 silent accepts,
0 false refusals.

    python bench/bad_inputs.py
"""

from __future__ import annotations

import collections
import os
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))

import bad_input_cases as corpus  # noqa: E402

VERDICTS = (
    "refused cleanly", "accepted rightly", "traceback", "internal error", "hang",
    "multi-line refusal", "silent accept", "false refusal", "refused, other message",
    "refused, left files", "refused, lost files", "accepted, other output",
)  # fmt: skip


def main() -> None:
    os.environ.setdefault("TASKDECOMP_CACHE", tempfile.mkdtemp(prefix="taskdecomp-bench-"))
    counts: collections.Counter[str] = collections.Counter()
    wrong, slowest = [], []
    for case in corpus.cases():
        with tempfile.TemporaryDirectory() as folder:
            tmp = Path(folder)
            corpus.make_fixtures(tmp)
            cwd = os.getcwd()
            os.chdir(tmp)
            try:
                outcome = corpus.run(case, tmp)
            finally:
                os.chdir(cwd)
        verdict = outcome.verdict(case)
        counts[verdict] += 1
        slowest.append((outcome.seconds, case.name))
        if verdict not in ("refused cleanly", "accepted rightly"):
            wrong.append(f"  {verdict}: {case.name}: {outcome.stderr.strip()[:150]}")
    total = sum(counts.values())
    print(f"bad-input corpus: {total} cases (scene files, command lines, output paths), in-process")
    for verdict in VERDICTS:
        print(f"  {verdict:<24} {counts[verdict]:>4}")
    print(*wrong, sep="\n") if wrong else None
    slowest.sort(reverse=True)
    print("slowest: " + ", ".join(f"{name} {seconds:.2f} s" for seconds, name in slowest[:3]))


if __name__ == "__main__":
    main()
