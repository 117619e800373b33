"""Published reports rebuilt from their logs: the tables come out as committed, byte for
byte, and a table that would change stops the rebuild before anything is rewritten."""

from __future__ import annotations

import csv
import shutil
from pathlib import Path

from taskdecomp.experiments.republish import (
    Published,
    main,
    published_reports,
    table_differences,
)

RESULTS = Path(__file__).resolve().parents[2] / "docs" / "results"
# a small published study (3 runs) whose report has every kind of table but the scaling one
SMALL = RESULTS / "houses" / "heldout-forget"


def _copy(tmp_path) -> Published:
    folder = tmp_path / "study"
    shutil.copytree(SMALL / "logs", folder / "logs")
    shutil.copytree(SMALL / "report", folder / "report")
    return Published(folder)


def test_every_published_report_is_found_with_its_title():
    reports = {p.folder.relative_to(RESULTS).as_posix(): p for p in published_reports(RESULTS)}
    assert {".", "houses", "houses/heldout-forget", "trainer"} <= set(reports)
    assert all(p.logs.is_dir() for p in reports.values())
    title = reports["houses/heldout-forget"].title
    assert title and not title.startswith("#")


def test_a_published_reports_tables_rebuild_from_its_logs_byte_for_byte():
    published = Published(SMALL)
    names = {p.name for p in published.report.iterdir() if p.suffix in (".md", ".json")}
    assert {"table.md", "table.json", "kept.md", "undone.md", "stability.md"} <= names
    assert table_differences(published) == []


def test_a_changed_log_is_named_with_its_table_and_nothing_is_rebuilt(tmp_path, capsys):
    published = _copy(tmp_path)
    run = sorted(published.logs.iterdir())[0]
    with (run / "log.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    for row in rows:  # a run that never succeeds: it no longer solves
        row["success_rate"] = row["success_rate"] and "0.0"
    with (run / "log.csv").open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    notes = table_differences(published)
    assert any(note.startswith(f"{published.report / 'table.md'}: differs") for note in notes)
    before = {p.name: p.read_bytes() for p in published.report.iterdir()}
    assert main([str(tmp_path)]) == 1
    assert "committed tables would change: nothing rebuilt" in capsys.readouterr().err
    assert {p.name: p.read_bytes() for p in published.report.iterdir()} == before
    assert main([str(tmp_path), "--check"]) == 1


def test_a_table_the_committed_report_lacks_or_no_longer_makes_is_named(tmp_path):
    published = _copy(tmp_path)
    (published.report / "kept.md").unlink()
    (published.report / "scaling.md").write_text("| a table of another time |\n")
    notes = table_differences(published)
    assert notes == [
        f"{published.report / 'kept.md'}: new (its logs make it, the committed report lacks it)",
        f"{published.report / 'scaling.md'}: gone (committed, but its logs make no such table)",
    ]


def test_a_root_without_published_reports_is_refused(tmp_path, capsys):
    assert main([str(tmp_path)]) == 2
    assert "no published report" in capsys.readouterr().err
