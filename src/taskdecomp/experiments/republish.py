"""Every published report rebuilt from its logs: the figures drawn anew, the tables checked.

A published experiment is a folder with ``logs/`` (the compact run folders) and ``report/``
(what ``taskdecomp report`` wrote from them, under the title on report.md's first line).
Rebuilding one is ``taskdecomp report FOLDER/logs --out FOLDER/report --title TITLE``; its
tables must come out as committed, byte for byte: a table that changes means that the logs
or the aggregation changed, which a rebuilt picture would hide.

    python -m taskdecomp.experiments.republish [ROOT]           # every report, rebuilt
    python -m taskdecomp.experiments.republish [ROOT] --check   # the tables alone, compared

(ROOT: docs/results; run from the repository's root, where published runs name their scenes.)

Holds:
    Published, published_reports -- the published experiments under a root, in order.
    rebuilt_tables -- a report's tables rebuilt from its logs, by file name.
    table_differences -- the tables of a report that differ from their rebuild (or that the
        rebuild lacks, or that are missing), each named with its first differing line.
"""

from __future__ import annotations

import argparse
import difflib
import sys
import time
from dataclasses import dataclass
from pathlib import Path

__all__ = ["Published", "published_reports", "rebuilt_tables", "table_differences"]


@dataclass(frozen=True)
class Published:
    folder: Path  # holds logs/ and report/

    @property
    def logs(self) -> Path:
        return self.folder / "logs"

    @property
    def report(self) -> Path:
        return self.folder / "report"

    @property
    def title(self) -> str:
        """The title its report was built with (report.md's first line)."""
        first = (self.report / "report.md").read_text().split("\n", 1)[0]
        return first.removeprefix("# ")


def published_reports(root: str | Path) -> list[Published]:
    """Every folder under ``root`` with a report (report/report.md) and its logs (logs/)."""
    return [
        Published(path.parent.parent)
        for path in sorted(Path(root).rglob("report/report.md"))
        if (path.parent.parent / "logs").is_dir()
    ]


def rebuilt_tables(published: Published) -> dict[str, str]:
    """The table files its report would write now, by name, from its logs alone."""
    from taskdecomp.experiments.aggregate import collect
    from taskdecomp.experiments.tables import report_tables
    from taskdecomp.problem import problem_of_run

    records = collect(published.logs)
    problems = [problem_of_run(r.path, r.config) for r in records]
    return report_tables(records, problems).files


def table_differences(published: Published) -> list[str]:
    """One line per table of its report that differs from its rebuild: changed (with the
    first lines that differ), committed but not rebuilt ("gone"), or rebuilt but not
    committed ("new": a table the report did not make when it was built)."""
    from taskdecomp.experiments.tables import TABLE_FILES

    rebuilt = rebuilt_tables(published)
    committed = {
        name: (published.report / name).read_text()
        for name in TABLE_FILES
        if (published.report / name).is_file()
    }
    notes = []
    for name in sorted(set(rebuilt) | set(committed)):
        where = published.report / name
        if name not in rebuilt:
            notes.append(f"{where}: gone (committed, but its logs make no such table)")
        elif name not in committed:
            notes.append(f"{where}: new (its logs make it, the committed report lacks it)")
        elif rebuilt[name] != committed[name]:
            diff = difflib.unified_diff(committed[name].splitlines(),
                                        rebuilt[name].splitlines(), lineterm="", n=0)  # fmt: skip
            changed = [line for line in diff if line[:1] in "+-" and line[:3] not in ("+++", "---")]
            notes.append(f"{where}: differs from its rebuild: " + " / ".join(changed[:2]))
    return notes


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m taskdecomp.experiments.republish",
                                     description=__doc__.split("\n\n")[0])  # fmt: skip
    parser.add_argument("root", nargs="?", default="docs/results")
    parser.add_argument(
        "--check", action="store_true", help="rebuild the tables alone, compare them"
    )
    args = parser.parse_args(argv)
    reports = published_reports(args.root)
    if not reports:
        print(f"{args.root}: no published report (FOLDER/logs beside FOLDER/report/report.md)",
              file=sys.stderr)  # fmt: skip
        return 2
    if args.check:
        notes = [note for published in reports for note in table_differences(published)]
        for note in notes:
            print(note)
        print(f"{len(reports)} reports: " + (f"{len(notes)} tables differ" if notes else
                                             "every table rebuilds as committed"))  # fmt: skip
        return 1 if notes else 0
    from taskdecomp.experiments.report import build_report

    # a table that would change is a question about the logs or the aggregation, answered
    # before anything is rewritten: no report is rebuilt while one is open
    notes = [note for published in reports for note in table_differences(published)]
    changed = [note for note in notes if ": new (" not in note]
    if changed:
        for note in changed:
            print(note, file=sys.stderr)
        print(f"{len(changed)} committed tables would change: nothing rebuilt (--check lists "
              "them; find why the logs or the aggregation changed)", file=sys.stderr)  # fmt: skip
        return 1
    for note in notes:
        print(note)
    for published in reports:
        start = time.monotonic()
        build_report(published.logs, published.report, published.title)
        print(f"{published.report}: rebuilt in {time.monotonic() - start:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
