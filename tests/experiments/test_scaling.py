"""Frames to solve against the task's size: the fits over solved runs, and the report's
section for runs on scenes of several plan lengths."""

from __future__ import annotations

from pathlib import Path

import numpy as np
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


def test_the_plot_keeps_twelve_variants_apart_and_its_fits_within_the_budget(monkeypatch):
    import taskdecomp.experiments.figures as figures
    from taskdecomp.experiments.scaling import plot_scaling

    drawn = []
    monkeypatch.setattr(figures, "save", lambda figure, path: drawn.append(figure))
    # twelve variants, the same frames on every scene; the fits leave [0, budget] past 40
    points = [_point(n, 30_000 * n - 200_000, f"v{index:02}") for index in range(12)
              for n in (10, 20, 40)]  # fmt: skip
    plot_scaling(points, Path("unused.png"))
    [figure] = drawn
    optimum, rooms = [axis for axis in figure.axes if axis.get_visible()]
    handles = figure.legends[0].legend_handles
    pairs = {(h.get_color(), h.get_marker(), h.get_linestyle()) for h in handles}
    assert len(pairs) == 12  # no two variants share colour, marker and dash
    xs = [tuple(np.round(c.get_offsets()[:, 0], 6)) for c in optimum.collections]
    assert len(set(xs)) == len(xs)  # equal points of two variants dodged apart
    for line in optimum.get_lines()[1:]:  # the fits (after the budget's line)
        ys = np.asarray(line.get_ydata(), dtype=float)
        assert np.nanmin(ys) >= 0 and np.nanmax(ys) <= 10**6 / 1000
    assert [t.get_text() for t in rooms.get_xticklabels()] == ["10", "20", "40"]


def test_one_room_count_is_one_column_of_points_under_its_tick(monkeypatch):
    import taskdecomp.experiments.figures as figures
    from taskdecomp.experiments.scaling import plot_scaling

    drawn = []
    monkeypatch.setattr(figures, "save", lambda figure, path: drawn.append(figure))
    plot_scaling([_point(30, 5000 * s, v, s) for v in ("a", "b") for s in (1, 2, 3)],
                 Path("unused.png"))  # fmt: skip
    rooms = [axis for axis in drawn[0].axes if axis.get_visible()][1]
    assert [t.get_text() for t in rooms.get_xticklabels()] == ["30"]
    low, high = np.log2(rooms.get_xlim())
    xs = np.log2(np.concatenate([c.get_offsets()[:, 0] for c in rooms.collections]))
    # the seeds' and variants' dodge: a narrow column about the count, not the whole axis
    assert xs.max() - xs.min() < 0.2 * (high - low)
