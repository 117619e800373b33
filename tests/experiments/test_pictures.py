"""The report's pictures: small multiples at the docs' width, bands within [0, 1], a style
per line, the legend outside the data, no empty plot; the GIF's captions and its end."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from tests.run_folders import write_run

from taskdecomp.experiments.aggregate import collect
from taskdecomp.experiments.figures import DPI, WIDTH, line_style
from taskdecomp.experiments.plots import (
    MARKERS,
    checks_figure,
    curves_figure,
    plot_checks,
    plot_curves,
)
from taskdecomp.experiments.report import build_report
from taskdecomp.train.config import TrainConfig


def _runs(tmp_path, scenes=("easy", "medium"), rewards=("dense", "sparse"), seeds=(1, 2)):
    runs = tmp_path / "runs"
    rng = np.random.default_rng(0)
    for scene in scenes:
        for reward in rewards:
            for seed in seeds:
                write_run(runs, TrainConfig(scene=scene, reward=reward, seed=seed),
                          list(rng.choice([0.0, 1.0], size=12)))  # fmt: skip
    return runs


def _checks(run, rows):
    lines = ["update,frames,success_rate,length_over_optimum,longest_over_optimum,best"]
    lines += [f"{u},{2048 * u},{s},{m},{m},0" for u, (s, m) in enumerate(rows, 1)]
    (run / "eval.csv").write_text("\n".join(lines) + "\n")


def _legend_clear_of_data(figure) -> None:
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    [legend] = figure.legends
    box = legend.get_window_extent(renderer)
    for axis in figure.axes:
        if axis.get_visible():
            assert not box.overlaps(axis.get_window_extent(renderer)), "legend over a panel"
    assert not any(axis.get_legend() for axis in figure.axes)


def test_curves_are_small_multiples_readable_at_the_docs_width(tmp_path):
    runs = tmp_path / "runs"
    for index in range(7):  # seven variants (budgets) on two scenes
        for scene in ("easy", "medium"):
            config = TrainConfig(scene=scene, reward="sparse", frames=4096 * (index + 1))
            write_run(runs, config, [0.0, 0.5, 1.0], seconds_per_update=1 + index)
    figure = curves_figure(collect(runs), "success_rate", "success rate", (0.0, 1.0))
    panels = [axis for axis in figure.axes if axis.get_visible()]
    # more variants than scenes: a panel per variant, in rows of at most three
    assert len(panels) == 7
    assert len({round(axis.get_position().x0, 3) for axis in panels}) == 3
    assert figure.get_figwidth() * DPI == pytest.approx(800) and WIDTH == 8.0
    assert all(len(axis.get_lines()) == 2 for axis in panels)  # a line per scene
    _legend_clear_of_data(figure)


def test_success_bands_stay_within_zero_and_one(tmp_path):
    runs = collect(_runs(tmp_path, seeds=(1, 2, 3)))
    figure = curves_figure(runs, "success_rate", "success", (0.0, 1.0))
    bands = [
        path.vertices
        for axis in figure.axes
        for collection in axis.collections
        for path in collection.get_paths()
    ]
    assert bands
    assert all(v[:, 1].min() >= 0.0 and v[:, 1].max() <= 1.0 for v in bands)
    unclipped = curves_figure(runs, "success_rate", "success")
    spread = [
        p.vertices[:, 1] for a in unclipped.axes for c in a.collections for p in c.get_paths()
    ]
    assert min(v.min() for v in spread) < 0.0  # the rates vary: one std leaves [0, 1]


def test_each_line_of_a_panel_differs_in_colour_and_dash(tmp_path):
    three = _runs(tmp_path, ("easy", "medium", "hard"), ("dense", "sparse", "potential"))
    figure = curves_figure(collect(three),
                           "return_mean", "return")  # fmt: skip
    for axis in figure.axes:
        styles = [(line.get_color(), line.get_linestyle()) for line in axis.get_lines()]
        assert len({c for c, _ in styles}) == len(styles) == 3
        assert len({d for _, d in styles}) == len(styles)
    assert [tuple(line_style(i).values()) for i in range(20)] == list(
        dict.fromkeys(tuple(line_style(i).values()) for i in range(20))
    )


def test_greedy_checks_keep_variants_apart_and_the_legend_outside(tmp_path):
    runs = _runs(tmp_path, scenes=("medium",))
    for record in collect(runs):
        _checks(record.path, [(1.0, 1.3), (0.5, 1.2), (1.0, 1.05 + record.config.seed / 100)])
    figure = checks_figure(collect(runs))
    [mean, longest] = [axis for axis in figure.axes if axis.get_visible()]
    by_variant = {}
    for line in mean.get_lines():
        if line.get_marker() in MARKERS:  # the runs, not the crosses or the dashed 1.1
            by_variant.setdefault((line.get_color(), line.get_linestyle()), set()).add(
                line.get_marker()
            )
    assert len(by_variant) == 2  # dense and sparse: colour and dash each their own
    assert all(markers == {"o", "s"} for markers in by_variant.values())  # a marker per seed
    _legend_clear_of_data(figure)


def test_no_empty_plot_is_drawn_and_the_report_says_so(tmp_path):
    runs = tmp_path / "runs"
    run = write_run(runs, TrainConfig(scene="medium"), [0.0, 0.0])
    _checks(run, [(0.0, ""), (0.5, "")])  # no check succeeded from every start
    assert not plot_checks(collect(runs), tmp_path / "greedy.png")
    assert not (tmp_path / "greedy.png").exists()
    assert not plot_curves([], "success_rate", tmp_path / "success.png", "success")
    report = build_report(runs, tmp_path / "report", "one run")
    assert not (report.parent / "greedy.png").exists()
    assert "no plot of the checks" in report.read_text()
    assert (report.parent / "success.png").is_file()
    _checks(run, [(1.0, 1.2), (1.0, 1.0)])
    assert plot_checks(collect(runs), tmp_path / "greedy.png")
    assert Image.open(tmp_path / "greedy.png").size[0] <= 800


def test_the_headline_counts_greedy_policies_near_the_optimum(tmp_path):
    runs = tmp_path / "runs"
    for seed, (success, ratio) in enumerate([(1.0, 1.05), (1.0, 1.3), (0.5, 1.0)], 1):
        run = write_run(runs, TrainConfig(scene="medium", seed=seed), [1.0] * 4)
        greedy = {"success_rate": success, "length_over_optimum": ratio}
        (run / "summary.json").write_text(json.dumps({
            "run": run.name, "final_success_rate": 1.0,
            "evaluation": {"greedy": greedy, "sampled": greedy},
        }))  # fmt: skip
    text = build_report(runs, tmp_path / "report", "headline").read_text()
    headline = text.split("## The greedy policy against the optimum")[1].split("##")[0]
    label = TrainConfig(scene="medium").reward_label
    assert f"| medium | {label} | **1/3** | 0.83 | 1.12 | 2.0k |" in headline
    assert text.index("greedy policy against the optimum") < text.index("## Frames to solve")


@pytest.mark.slow  # the demo's plan and verify before its runs are listed
def test_the_demo_trains_the_recommended_preset_beside_the_papers_rewards(tmp_path, capsys):
    from taskdecomp.cli import main
    from taskdecomp.train.presets import DEFAULT_PRESET, preset_config

    runs = tmp_path / "demo"
    assert (
        main(["demo", "--dry-run", "--runs-dir", str(runs), "--report", str(tmp_path / "r")]) == 0
    )
    out = capsys.readouterr().out
    starts = [line.split()[-1] for line in out.splitlines() if line.strip().startswith("start")]
    # the preset that `taskdecomp train` takes, stopped at a greedy policy within 1.1x
    recommended = preset_config(DEFAULT_PRESET, scene="medium", seed=1, frames=409_600,
                                stop_when_solved=10, stop_when_optimal=1.1,
                                optimal_measure="mean")  # fmt: skip
    assert len(starts) == 3
    names = [Path(s).name for s in starts]
    assert "sparse" in names[0]  # the longest run first
    assert recommended.run_name in names
    assert len(set(names) - {names[0], recommended.run_name}) == 1  # and the paper's dense
    assert not runs.exists()


def test_a_crowded_panel_is_smoothed_over_its_faint_raw_mean(tmp_path, monkeypatch):
    import taskdecomp.experiments.plots as plots

    runs = collect(_runs(tmp_path, seeds=(1,)))  # two lines a panel, one seed
    alone = curves_figure(runs, "success_rate", "success", (0.0, 1.0))
    panel = alone.axes[0]
    assert len(panel.get_lines()) == 2 and not panel.collections  # one seed: no band
    assert "band" not in alone._suptitle.get_text()
    monkeypatch.setattr(plots, "CROWDED", 1)
    crowded = curves_figure(runs, "success_rate", "success", (0.0, 1.0))
    panel = crowded.axes[0]
    raw = [line for line in panel.get_lines() if line.get_alpha()]
    smooth = [line for line in panel.get_lines() if not line.get_alpha()]
    assert len(raw) == len(smooth) == 2
    for faint, mean in zip(raw, smooth, strict=True):
        # a rolling mean: within the raw's range, less spread than the 0/1 rates
        assert np.std(mean.get_ydata()) < np.std(faint.get_ydata())
    assert "rolling mean" in crowded._suptitle.get_text()


def test_a_constant_return_keeps_an_axis_a_unit_wide(tmp_path):
    runs = tmp_path / "runs"
    write_run(runs, TrainConfig(scene="medium"), [0.25] * 6)
    figure = curves_figure(collect(runs), "return_mean", "return")
    [panel] = [axis for axis in figure.axes if axis.get_visible()]
    low, high = panel.get_ylim()
    assert high - low >= 1.0 and low < 0.25 < high


def test_equal_checks_of_two_runs_are_dodged_and_hollow(tmp_path):
    runs = _runs(tmp_path, scenes=("medium",), seeds=(1,))
    for record in collect(runs):  # the same checks, the last failing from a start
        _checks(record.path, [(1.0, 1.3), (1.0, 1.2), (0.5, 1.0)])
    figure = checks_figure(collect(runs))
    mean = next(axis for axis in figure.axes if axis.get_visible())
    series = [line for line in mean.get_lines() if line.get_marker() in MARKERS]
    assert len(series) == 2
    assert not np.allclose(series[0].get_xdata(), series[1].get_xdata())
    assert [line.get_markerfacecolor() for line in series][1] == "none"
    assert not [line for line in mean.get_lines() if line.get_marker() == "x"]
    assert "x: the last check" not in figure._suptitle.get_text()  # none drawn
