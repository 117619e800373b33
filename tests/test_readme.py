"""The README stays a short guide whose numbers are the published runs' own."""

from __future__ import annotations

import json
import re
from pathlib import Path

ROOT = Path(__file__).parents[1]
README = (ROOT / "README.md").read_text()


def test_the_readme_is_short_and_its_links_exist():
    assert len(README.splitlines()) <= 200
    for target in re.findall(r"\]\(([^)#]+)\)", README):
        if not target.startswith("http"):
            assert (ROOT / target).exists(), target


def test_the_headline_numbers_are_the_published_runs():
    table = {(r["scene"], r["reward"]): r for r in json.loads(
        (ROOT / "docs" / "results" / "report" / "table.json").read_text())}  # fmt: skip
    rows = {
        "medium, dense": ("medium", "dense-segment"),
        "medium, sparse": ("medium", "sparse-segment"),
        "hard, dense": ("hard", "dense-segment"),
        "hard, sparse": ("hard", "sparse-segment"),
        "medium, ours: dense + navigation potential": ("medium", "dense-nav-segment"),
        "hard, ours: dense + navigation potential": ("hard", "dense-nav-segment"),
    }
    for label, key in rows.items():
        (line,) = [line for line in README.splitlines() if line.startswith(f"| {label} |")]
        ours = line.rstrip(" |").rsplit("|", 1)[1].strip()
        row = table[key]
        if row["solved"] * 2 <= len(row["seeds"]):
            assert ours == f"never (0/{len(row['seeds'])})" or ours.startswith("never"), line
        else:
            assert (
                ours == f"{row['median'] / 1000:.1f}k ({row['solved']}/{len(row['seeds'])} seeds)"
                or ours == f"{row['median'] / 1000:.1f}k ({row['solved']}/{len(row['seeds'])})"
            ), line
