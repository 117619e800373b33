"""Whether a run stays solved: the solve as the studies' stop rule has it, the falls after,
and the report's section for runs trained on past their solve."""

from __future__ import annotations

from run_folders import write_run
from taskdecomp.experiments.aggregate import collect
from taskdecomp.experiments.report import build_report
from taskdecomp.experiments.stability import (
    AfterSolve,
    after_solve,
    stability_markdown,
    undone_markdown,
)
from taskdecomp.train.config import TrainConfig


def _rows(*rates):
    return [{"frames": 100 * (i + 1), "success_rate": r} for i, r in enumerate(rates)]


def test_the_solve_is_the_start_of_the_first_full_hold_and_later_falls_are_counted():
    rows = _rows(1.0, 0.0, 0.9, 1.0, 1.0, None, 0.4, 1.0, 0.8)
    assert after_solve(rows, hold=3) == AfterSolve(300, 5, 2, 0.4, 700)
    assert after_solve(rows, hold=1).first == 100  # a hold of one: the lucky update counts
    assert after_solve(_rows(1.0, 1.0, 0.0), hold=3) == AfterSolve(None, 0, 0, None, None)
    assert after_solve(_rows(0.0, 0.95, 0.92), hold=2) == AfterSolve(200, 1, 0, 0.92, None)


def test_the_report_of_runs_trained_on_says_which_fell(tmp_path):
    runs = tmp_path / "runs"
    write_run(runs, TrainConfig(preset="paper", scene="medium", seed=1), [0.0] + [1.0] * 60)
    write_run(
        runs,
        TrainConfig(preset="paper", scene="medium", seed=2),
        [0.0] + [1.0] * 55 + [0.25] + [1.0] * 4,
    )
    write_run(runs, TrainConfig(preset="paper", scene="medium", seed=3), [0.0] * 61)
    lines = stability_markdown(collect(runs)).splitlines()
    assert lines[2] == "| medium | dense | 1 | 4.1k | 4.1k | 0 of 59 | 1.00 | - | 124.9k |"
    assert lines[3] == "| medium | dense | 2 | 4.1k | 118.8k | 1 of 59 | 0.25 | 116.7k | 124.9k |"
    assert lines[4].startswith("| medium | dense | 3 | - | - | 0 of 0 | - | - |")
    assert lines[-1] == "| dense | 3 | 2 | 1 |"
    text = build_report(runs, tmp_path / "report", "long").read_text()
    assert "## Stable once solved" in text
    assert (tmp_path / "report" / "stability.md").read_text().strip() == "\n".join(lines)


def test_runs_stopped_at_their_hold_have_no_stability_section(tmp_path):
    runs = tmp_path / "runs"
    write_run(
        runs, TrainConfig(preset="paper", scene="medium", stop_when_solved=50), [0.0] + [1.0] * 50
    )
    text = build_report(runs, tmp_path / "report", "stopped").read_text()
    assert "## Stable once solved" not in text


def test_the_report_counts_the_guards_undone_updates_and_their_longest_run(tmp_path):
    import json

    runs = tmp_path / "runs"
    config = TrainConfig(preset="paper", scene="medium", solved_hold=3, solved_guard=1.5)
    for seed, undone, released in ((1, [5, 7, 8, 9, 12], [10]), (2, [], [])):
        run = write_run(runs, TrainConfig(**{**config.to_dict(), "seed": seed}), [1.0] * 20)
        (run / "summary.json").write_text(json.dumps(
            {"final_success_rate": 1.0, "undone_updates": undone, "guard_released": released}
        ))  # fmt: skip
    write_run(
        runs, TrainConfig(preset="paper", scene="medium", seed=3), [1.0] * 20
    )  # no guard: not listed
    lines = undone_markdown(collect(runs)).splitlines()
    assert lines[2:] == [
        "| medium | dense-hold3-guard1.5 | 1 | 5 | 3 | 10 |",
        "| medium | dense-hold3-guard1.5 | 2 | 0 | 0 | - |",
    ]
    build_report(runs, tmp_path / "report", "guard")
    assert (tmp_path / "report" / "undone.md").read_text().strip() == "\n".join(lines)
    assert undone_markdown(collect(runs)[2:]) is None
