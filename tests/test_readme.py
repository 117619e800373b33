"""The README stays a short guide whose numbers are the published runs' own."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

import doc_blocks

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


# ---- every code block of the README and the docs, run ----------------------------------

# the commands that train or sweep, run smaller: these flags appended ...
SMALL = ["--n-envs", "2", "--n-steps", "128", "--batch-size", "128", "--frames", "256",
         "--eval-episodes", "1", "--max-steps", "100", "--no-progress"]  # fmt: skip
SMALL_GRID = ["--frames", "256", "--workers", "1", "--set", "n_envs=2", "--set", "n_steps=128",
              "--set", "batch_size=128", "--set", "eval_episodes=1", "--set", "max_steps=100"]  # fmt: skip
SHRINK = {"train": SMALL, "experiment": SMALL_GRID, "reproduce": ["--dry-run"]}
# ... and a sweep cut to one run (then shrunk as above)
RUN_AS = {
    "experiment --scenes medium hard --rewards dense sparse --seeds 1 2 3":
        ["experiment", "--scenes", "medium", "--rewards", "dense", "--seeds", "1"],
}  # fmt: skip
# the commands not run, and what they need that a test has not
NOT_RUN = {
    "experiment --grid my_grid.yaml --backend ray --address auto": "a Ray cluster at --address",
    # a run killed before (tests/train/test_train.py kills and resumes); here it has finished
    "train --scene hard --seed 1 --resume": "a killed run",
    "train --preset paper --scene medium --seed 1 --resume": "a killed run",
    # a server that runs until Ctrl-C; tests/web/test_serve.py starts it and stops it
    "serve": "a server that runs until it is stopped",
}


def _blocks():
    return [block for page in doc_blocks.PAGES for block in doc_blocks.code_blocks(page)]


def _argv(command: doc_blocks.Command) -> list[str]:
    argv = RUN_AS.get(" ".join(command.argv), command.argv)
    if argv and argv[0] in SHRINK and "--dry-run" not in argv:
        argv = [*argv, *SHRINK[argv[0]]]
    return argv


def test_every_block_is_run_or_says_why():
    """Each python and bash block of the pages runs (a skip says why in the page), and every
    taskdecomp line parses with the command line's own parser: a flag renamed shows here."""
    from taskdecomp.cli import build_parser

    parser = build_parser()
    ran = 0
    for block in _blocks():
        assert block.skip is None or block.skip.strip(), block.where
        if block.skip or block.lang not in ("python", "bash", ""):
            continue
        found, _ = doc_blocks.commands(block)
        if block.lang == "python":
            compile(block.text, block.where, "exec")
            ran += 1
        for command in found:
            if " ".join(command.argv) not in NOT_RUN:
                parser.parse_args(_argv(command))
                ran += 1
    assert ran > 40
    assert (
        _shown(
            ["scene: medium ... (3 states)", "sub-tasks: 4"],
            "scene: medium, x\n(3  states)\nsub-tasks: 4",
        )
        == []
    )
    assert _shown(["sub-tasks: 5"], "sub-tasks: 4") == ["sub-tasks: 5"]
    assert all(
        line in {" ".join(c.argv) for b in _blocks() for c in doc_blocks.commands(b)[0]}
        for line in [*RUN_AS, *NOT_RUN]
    )  # fmt: skip  (no stale entry)


def _run(argv: list[str], monkeypatch, capsys) -> tuple[int, str]:
    import glob
    import io
    import sys

    from taskdecomp.cli import main

    expanded = []
    for arg in argv:
        if "*" in arg:
            matches = sorted(glob.glob(arg))
            assert len(matches) == 1, f"{arg}: {matches}"
            arg = matches[0]
        expanded.append(arg)
    monkeypatch.setattr(sys, "stdin", io.StringIO("\n" * 5))  # the menu's defaults
    try:
        code = main(expanded)
    except SystemExit as stop:  # argparse
        code = stop.code
    captured = capsys.readouterr()
    return int(code or 0), (captured.out + captured.err).replace(f"{ROOT}/", "")


def _shown(expected: list[str], output: str) -> list[str]:
    """The transcript's lines that the output lacks ('...' stands for any text)."""
    flat = " ".join(output.split())
    return [line for line in expected if not all(
        " ".join(part.split()) in flat for part in line.split("...") if part.strip())]  # fmt: skip


@pytest.mark.slow
@pytest.mark.parametrize("page", doc_blocks.PAGES, ids=lambda p: p.name)
def test_the_pages_code_runs(page, tmp_path, monkeypatch, capsys):
    """The page's blocks in order, in a fresh folder: python executed in one namespace, the
    taskdecomp lines run (shrunk as SHRINK and RUN_AS say), a transcript's output checked."""
    import torch

    torch.set_num_threads(1)  # two threads on two busy cores are ten times slower
    monkeypatch.chdir(tmp_path)
    namespace: dict = {"__name__": "__docs__"}
    blocks = doc_blocks.code_blocks(page)
    for block in blocks:  # the files the page's commands read, first
        if block.file:
            (tmp_path / block.file).write_text(block.text)
    for block in blocks:
        if block.skip or block.file:
            continue
        if block.lang == "python":
            exec(compile(block.text, block.where, "exec"), namespace)
        elif block.lang in ("bash", ""):
            for command in doc_blocks.commands(block)[0]:
                if " ".join(command.argv) in NOT_RUN:
                    continue
                code, output = _run(_argv(command), monkeypatch, capsys)
                failing = any("error:" in line for line in command.expected)
                assert code == (2 if failing else 0), f"{block.where}: {command.text}\n{output}"
                assert not _shown(command.expected, output), (
                    f"{block.where}: {command.text}\n{output}"
                )
