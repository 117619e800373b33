"""The bad-input corpus (tests/data/bad/, tests/data/bad_commands.yaml) run through the
command line: how many cases end in each outcome, and the slowest. The goal is every case
refused with a clear one-line error: 0 tracebacks, 0 hangs, 0 accepted.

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
        kind = outcome.kind
        says = case.says.replace("{tmp}", str(tmp))
        if kind == "refused" and (outcome.status != case.exit or says not in outcome.stderr):
            kind = "refused, other message"
        if kind == "refused" and outcome.files_left:
            kind = "refused, left files"
        if outcome.files_lost:
            kind = "lost or changed files"
        counts[kind] += 1
        slowest.append((outcome.seconds, case.name))
        if kind != "refused":
            wrong.append(f"  {kind}: {case.name}: {outcome.stderr.strip()[:150]}")
    total = sum(counts.values())
    print(f"bad-input corpus: {total} cases (scene files and command lines), run in-process")
    for kind in ("refused", "refused, other message", "refused, left files", "accepted",
                 "traceback", "hang", "lost or changed files"):  # fmt: skip
        print(f"  {kind:<24} {counts[kind]:>4}")
    print(*wrong, sep="\n") if wrong else None
    slowest.sort(reverse=True)
    print("slowest: " + ", ".join(f"{name} {seconds:.2f} s" for seconds, name in slowest[:3]))


if __name__ == "__main__":
    main()
