"""The report's section on the policy a run keeps (keep_best) beside its last update's."""

from __future__ import annotations

import json

from run_folders import write_run
from taskdecomp.experiments.aggregate import collect
from taskdecomp.experiments.kept import kept_markdown
from taskdecomp.experiments.report import build_report
from taskdecomp.train.config import TrainConfig


def _greedy(success: float, ratio: float | None) -> dict:
    greedy = {"success_rate": success, "length_over_optimum": ratio}
    return {"greedy": greedy, "sampled": {"length_over_optimum": 1.2}}


def _finish(run, kept: dict, last: dict | None, update: int = 10) -> None:
    # the check kept: its mean as the evaluation's, its longest 0.05 more
    ratio = kept["greedy"]["length_over_optimum"]
    check = {"update": update, "success_rate": kept["greedy"]["success_rate"],
             "length_over_optimum": ratio, "longest_over_optimum": ratio and ratio + 0.05}  # fmt: skip
    summary = {"final_success_rate": 1.0, "evaluation": kept, "best": check}
    if last is not None:
        summary["evaluation_last"] = last
    (run / "summary.json").write_text(json.dumps(summary))


def test_the_kept_policy_is_shown_beside_the_last_and_counted_near_optimal(tmp_path):
    runs = tmp_path / "runs"
    config = TrainConfig(preset="paper", scene="medium", eval_interval=10, keep_best=True)
    _finish(write_run(runs, config, [1.0] * 3), _greedy(1.0, 1.04), _greedy(0.5, 1.3), 20)
    second = TrainConfig(preset="paper", scene="medium", eval_interval=10, keep_best=True, seed=2)
    _finish(write_run(runs, second, [1.0] * 3), _greedy(1.0, 1.12), _greedy(1.0, 1.1), 30)
    summary = json.loads((runs / second.run_name / "summary.json").read_text())
    summary["best"]["length_over_optimum"] = 1.098  # four starts once each: within 1.1x
    (runs / second.run_name / "summary.json").write_text(json.dumps(summary))
    third = TrainConfig(preset="paper", scene="medium", eval_interval=10, keep_best=True, seed=3)
    _finish(write_run(runs, third, [1.0] * 3), _greedy(0.0, None), _greedy(0.0, None))
    summary = json.loads((runs / third.run_name / "summary.json").read_text())
    (runs / third.run_name / "summary.json").write_text(
        json.dumps({**summary, "kept": "last update"})
    )
    _finish(
        write_run(runs, TrainConfig(preset="paper", scene="medium", seed=4), [1.0] * 3),
        _greedy(1, 1.0),
        None,
    )
    lines = kept_markdown(collect(runs)).splitlines()
    assert lines[2] == (
        "| medium | dense-best | 1 | 20 | 1.040 | 1.090 | 1.00 | 1.040 | 0.50 | 1.300 |"
    )
    assert lines[3] == (
        "| medium | dense-best | 2 | 30 | 1.098 | 1.170 | 1.00 | 1.120 | 1.00 | 1.100 |"
    )
    assert lines[4] == (
        "| medium | dense-best | 3 | none succeeded: the last update's | - | - | 0.00 | - | 0.00 | - |"
    )
    assert len(lines) == 9  # the run that kept its last policy is not in the tables
    assert lines[-1] == "| dense-best | 3 | 1 | 2 | 1 |"
    text = build_report(runs, tmp_path / "report", "kept").read_text()
    assert "## The policy kept: the best greedy check" in text
    assert (tmp_path / "report" / "kept.md").read_text().strip() == "\n".join(lines)


def test_runs_that_keep_their_last_policy_have_no_such_section(tmp_path):
    runs = tmp_path / "runs"
    _finish(
        write_run(runs, TrainConfig(preset="paper", scene="medium"), [1.0] * 3),
        _greedy(1.0, 1.0),
        None,
    )
    assert kept_markdown(collect(runs)) is None
    text = build_report(runs, tmp_path / "report", "last").read_text()
    assert "The policy kept" not in text and not (tmp_path / "report" / "kept.md").exists()
