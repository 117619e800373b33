"""Frames to solve against the task's size: the fits over solved runs, and the report's
section for runs on scenes of several plan lengths."""

from __future__ import annotations

import pytest

from run_folders import write_run
from taskdecomp.experiments.report import build_report
from taskdecomp.experiments.scaling import ScalePoint, growth, scaling_markdown, spans_sizes
from taskdecomp.train.config import TrainConfig


def _point(optimum: float, frames: int | None, variant: str = "dense", seed: int = 1):
    return ScalePoint(scene=f"house{optimum:g}", variant=variant, seed=seed, rooms=int(optimum),
                      commands=int(optimum), optimum=optimum, budget=10**6,
                      frames_to_solve=frames, seconds_to_solve=None if frames is None else 1.0,
                      seconds=2.0, greedy_over_optimum=None)  # fmt: skip


def test_linear_growth_has_exponent_one_and_its_slope():
    fit = growth([_point(n, 1000 * n + 500) for n in (10, 20, 40)] + [_point(80, None)])
    dense = fit["dense"]
    assert (dense["runs"], dense["solved"]) == (4, 3)  # the never-solved run is left out
    assert dense["slope"] == pytest.approx(1000)
    assert dense["intercept"] == pytest.approx(500)
    assert dense["exponent"] == pytest.approx(1.0, abs=0.03)


def test_quadratic_growth_has_exponent_two_and_one_length_has_no_fit():
    fits = growth([_point(n, 10 * n * n) for n in (10, 20, 40)]
                  + [_point(30, 5000, "sparse", s) for s in (1, 2)])  # fmt: skip
    assert fits["dense"]["exponent"] == pytest.approx(2.0)
    assert "slope" not in fits["sparse"] and fits["sparse"]["solved"] == 2
    assert not spans_sizes([_point(30, 1), _point(30, 2)])


def test_the_table_lists_each_scene_and_variant_by_size():
    points = [_point(40, 80_000), _point(10, 20_000), _point(10, None, seed=2)]
    lines = scaling_markdown(points).splitlines()
    assert lines[2].startswith("| house10 | 10 | 10 | 10.0 | dense | 1/2 | 20k |")
    assert lines[3].startswith("| house40 |")
    assert "| dense | 2 | 2/3 | 2,000 | 1.00 |" in lines[-1]


def _run(runs, config: TrainConfig, solved_from: int | None, updates: int = 6) -> None:
    """A run folder as train writes it (no model), successes 1.0 from ``solved_from``."""
    rates = [float(solved_from is not None and u >= solved_from) for u in range(1, updates + 1)]
    write_run(runs, config, rates, seconds_per_update=3)


def test_the_report_of_scenes_of_several_lengths_has_the_scaling_section(tmp_path):
    runs = tmp_path / "runs"
    for scene, solved_from in (("easy", 2), ("medium", 3), ("hard", 5)):
        for seed in (1, 2):
            _run(runs, TrainConfig(preset="paper", scene=scene, seed=seed), solved_from)
        _run(runs, TrainConfig(preset="paper", scene=scene, reward="sparse", seed=1), None)
    text = build_report(runs, tmp_path / "report", "sizes").read_text()
    assert "## Frames to solve as the task grows" in text and "![" in text
    assert (tmp_path / "report" / "scaling.png").stat().st_size > 0
    table = (tmp_path / "report" / "scaling.md").read_text()
    # hard solved at its fifth update, 15 seconds in
    assert "| hard | 2 | 9 |" in table and "| dense | 2/2 | 10k | 15 | 18 |" in table
    assert "| sparse | 3 | 0/3 | - | - |" in table
