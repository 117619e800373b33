"""A report's tables, the files it writes beside report.md: built from the runs alone, so
that a published report's tables can be rebuilt and compared without drawing a picture.

Holds:
    TABLE_FILES -- the names of the table files a report may write.
    Tables, report_tables -- every table of the runs: the rows (table.json), the points of
        the scaling plot, and each table file's text by name.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

from taskdecomp.experiments.aggregate import RunRecord, markdown_table, summarize
from taskdecomp.experiments.intervals import aggregate_markdown
from taskdecomp.experiments.kept import kept_markdown
from taskdecomp.experiments.scaling import ScalePoint, scale_points, scaling_markdown, spans_sizes
from taskdecomp.experiments.stability import stability_markdown, undone_markdown

__all__ = ["TABLE_FILES", "Tables", "report_tables"]

TABLE_FILES = frozenset(
    {"table.md", "table.json", "aggregate.md", "scaling.md", "stability.md", "undone.md",
     "kept.md"}
)  # fmt: skip


@dataclass
class Tables:
    table: list[dict]  # one row per variant (table.json)
    points: list[ScalePoint]  # the scaling plot's, where the runs span sizes of task
    files: dict[str, str]  # file name -> its text, as written

    def text(self, name: str) -> str:
        """A table file's text without its final newline, as report.md shows it ("" where
        the runs make no such table)."""
        return self.files.get(name, "").removesuffix("\n")


def report_tables(records: list[RunRecord], problems: list) -> Tables:
    """The tables of ``records`` (the problems their runs trained on, in the same order):
    table.md and table.json always; aggregate.md where a run has a budget; scaling.md where
    the runs span sizes of task; stability.md (and undone.md, for the solved guard's runs)
    where a run trained past its solve; kept.md where a run kept its best greedy check."""
    table = summarize(records)
    files = {
        "table.md": markdown_table(table) + "\n",
        "table.json": json.dumps(table, indent=2, default=str),
    }
    aggregates = aggregate_markdown(table)
    if aggregates:
        files["aggregate.md"] = aggregates + "\n"
    points = scale_points(records, problems)
    if spans_sizes(points):
        files["scaling.md"] = scaling_markdown(points) + "\n"
    if any(not r.config.stop_when_solved for r in records):
        files["stability.md"] = stability_markdown(records) + "\n"
        undone = undone_markdown(records)
        if undone:
            files["undone.md"] = undone + "\n"
    kept = kept_markdown(records)
    if kept:
        files["kept.md"] = kept + "\n"
    return Tables(table, points if spans_sizes(points) else [], files)
