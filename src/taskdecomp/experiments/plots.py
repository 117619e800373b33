"""Plots like the paper's Figures 4 and 6, over seeds, as small multiples at the docs' width.

Holds:
    plot_curves -- mean over seeds of a log column against frames, a band of one standard
        deviation where there are several seeds (clipped to ``bounds``, [0, 1] for a rate):
        a panel per scene and a line per reward variant, or, when there are more variants
        than scenes, a panel per variant and a line per scene; a panel of more than
        CROWDED lines shows rolling means over the faint raw ones; one legend under the
        panels; y limits ``bounds``, or at least a unit wide.
    plot_checks -- the greedy checks of each run (eval.csv): the mean and the longest greedy
        episode over verify's optimum when every start succeeds, against frames; a row per
        scene, a colour and line style per variant, a marker per seed, the runs of a panel
        dodged sideways and hollow after the first.

Both draw nothing and return False when there is nothing to draw (no log rows; no check that
succeeded from every start), so that a report never shows an empty picture.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from taskdecomp.experiments.aggregate import RunRecord, scene_key, variants
from taskdecomp.experiments.figures import (
    COLUMNS,
    MARKERS,
    dodge,
    label_bottom,
    legend_below,
    line_style,
    marker_of,
    panel_grid,
    save,
    style_axis,
)
from taskdecomp.train.config import OPTIMAL_MEASURES

__all__ = ["MARKERS", "plot_checks", "plot_curves"]


def _series(runs: list[RunRecord], column: str):
    """Frames and the mean and std over the seeds that logged each update."""
    longest = max(len(r.rows) for r in runs)
    frames, means, stds = [], [], []
    for index in range(longest):
        values = [
            r.rows[index][column]
            for r in runs
            if index < len(r.rows) and r.rows[index][column] is not None
        ]
        row = next(r.rows[index] for r in runs if index < len(r.rows))
        if values:
            frames.append(row["frames"])
            means.append(float(np.mean(values)))
            stds.append(float(np.std(values)))
    return np.array(frames), np.array(means), np.array(stds)


def _scene_order(scene: str) -> tuple:
    """The paper's scenes first, then by name with numbers as numbers (house2 < house16)."""
    parts = re.split(r"(\d+)", scene)
    return (scene_key(scene)[0], [int(p) if p.isdigit() else p for p in parts])


def _seeds(counts: set[int]) -> str:
    low, high = min(counts), max(counts)
    text = f"{low}" if low == high else f"{low}-{high}"
    return f"{text} seed{'s' if high > 1 else ''}"


#: more lines than this in a panel are smoothed (a rolling mean), the raw means faint behind
CROWDED = 4


def _rolling(values: np.ndarray, window: int) -> np.ndarray:
    """The trailing mean over ``window`` values (fewer at the start)."""
    sums = np.cumsum(np.insert(values, 0, 0.0))
    ends = np.arange(1, len(values) + 1)
    starts = np.maximum(0, ends - window)
    return (sums[ends] - sums[starts]) / (ends - starts)


def _unit_range(axis, values: list[np.ndarray], bounds: tuple[float, float] | None) -> None:
    """Y limits: ``bounds`` padded by 4%; otherwise the data's range, at least one unit wide
    (a constant series keeps a readable axis)."""
    if bounds is not None:
        span = bounds[1] - bounds[0]
        axis.set_ylim(bounds[0] - 0.04 * span, bounds[1] + 0.04 * span)
        return
    finite = np.concatenate([v[np.isfinite(v)] for v in values]) if values else np.array([])
    if not finite.size:
        return
    low, high = float(finite.min()), float(finite.max())
    if high - low < 1.0:
        middle = (low + high) / 2
        low, high = middle - 0.5, middle + 0.5
    pad = 0.05 * (high - low)
    axis.set_ylim(low - pad, high + pad)


def curves_figure(
    records: list[RunRecord], column: str, ylabel: str, bounds: tuple[float, float] | None = None
):
    """The figure of :func:`plot_curves`, or None when no run logged ``column``. A panel of
    more than CROWDED lines shows each line's rolling mean over 5% of its updates, the raw
    mean faint behind it, and no band."""
    groups: dict[tuple[str, str], list[RunRecord]] = {}
    for scene, variant, runs in variants(records):  # named as the table names them
        logged = [r for r in runs if any(row.get(column) is not None for row in r.rows)]
        if logged:
            groups[(scene, variant)] = logged
    if not groups:
        return None
    scenes = sorted({s for s, _ in groups}, key=_scene_order)
    names = sorted({v for _, v in groups})
    by_variant = len(names) > len(scenes)  # the longer list makes the panels
    panels, lines = (names, scenes) if by_variant else (scenes, names)

    def key_of(line: str, panel: str) -> tuple[str, str]:
        return (line, panel) if by_variant else (panel, line)

    crowded = max(sum(key_of(line, p) in groups for line in lines) for p in panels) > CROWDED
    several = any(len(runs) > 1 for runs in groups.values())  # a mean and a band over seeds
    figure, axes = panel_grid(len(panels), sharey=bounds is not None)
    columns = min(COLUMNS, len(panels))
    handles: dict[str, object] = {}
    seeds: dict[str, set[int]] = {}
    for axis, panel in zip(axes, panels, strict=True):
        drawn_values = []
        for index, line in enumerate(lines):
            if key_of(line, panel) not in groups:
                continue
            runs = groups[key_of(line, panel)]
            frames, mean, std = _series(runs, column)
            style = line_style(index)
            if crowded:
                axis.plot(frames / 1000, mean, linewidth=0.5, alpha=0.25, color=style["color"])
                shown = _rolling(mean, max(2, len(mean) // 20))
            else:
                shown = mean
            drawn = axis.plot(frames / 1000, shown, linewidth=1.1 if not crowded else 1.3,
                              **style)[0]  # fmt: skip
            drawn_values.append(mean)
            if len(runs) > 1 and not crowded:
                low, high = mean - std, mean + std
                if bounds is not None:
                    low, high = np.clip(low, *bounds), np.clip(high, *bounds)
                axis.fill_between(frames / 1000, low, high, alpha=0.15, color=style["color"],
                                  linewidth=0)  # fmt: skip
                drawn_values += [low, high]
            handles.setdefault(line, drawn)
            seeds.setdefault(line, set()).add(len(runs))
        style_axis(axis, panel, columns)
        _unit_range(axis, drawn_values, bounds)
    label_bottom(axes, columns, "frames (thousands)")
    figure.supylabel(ylabel, fontsize=8)
    title = f"{ylabel}: the mean over seeds" if several else ylabel
    if crowded:
        title += ", a rolling mean over 5% of the updates (faint: unsmoothed)"
    elif several:
        title += " (band: one standard deviation" + (
            f", within [{bounds[0]:g}, {bounds[1]:g}])" if bounds else ")"
        )
    if len(lines) == 1:
        title += f"\n{'scene' if by_variant else 'variant'} {lines[0]}, {_seeds(seeds[lines[0]])}"
        figure.suptitle(title, fontsize=9)
    else:
        figure.suptitle(title, fontsize=9)
        labels = [f"{line} ({_seeds(seeds[line])})" for line in lines if line in handles]
        legend_below(figure, [handles[line] for line in lines if line in handles], labels,
                     "scene" if by_variant else "variant")  # fmt: skip
    return figure


def plot_curves(
    records: list[RunRecord],
    column: str,
    path: Path,
    ylabel: str,
    bounds: tuple[float, float] | None = None,
) -> bool:
    """Write the curves to ``path``; False (nothing written) when no run logged them."""
    figure = curves_figure(records, column, ylabel, bounds)
    if figure is None:
        return False
    save(figure, path)
    return True


def _ratios(record: RunRecord, key: str) -> np.ndarray:
    return np.array(
        [c[key] if c["success_rate"] == 1.0 else np.nan for c in record.checks], dtype=float
    )


def checks_figure(records: list[RunRecord], factor: float | None = 1.1):
    """The figure of :func:`plot_checks`, or None when no check succeeded from every start.
    The runs of a panel are dodged sideways a little, and all but the first drawn with
    hollow markers, so that equal series of two runs stay apart."""
    measures = ("mean", "longest")
    name = {id(r): variant for _, variant, runs in variants(records) for r in runs}
    checked = [
        r
        for r in records
        if r.checks and any(np.isfinite(_ratios(r, OPTIMAL_MEASURES[m])).any() for m in measures)
    ]
    if not checked:
        return None
    scenes = sorted({r.config.scene_label for r in checked}, key=_scene_order)
    labels = sorted({name[id(r)] for r in checked})
    everyone = sorted(set(name.values()))  # a variant's style is the one it has in the curves
    seeds = sorted({r.config.seed for r in checked})
    one = len(labels) == 1  # then the seeds take the colours and styles
    figure, axes = panel_grid(len(scenes) * len(measures), 2.3, columns=len(measures))
    handles: dict[str, object] = {}
    crosses, dodged = False, False
    for row, scene in enumerate(scenes):
        runs = sorted((r for r in checked if r.config.scene_label == scene),
                      key=lambda r: (name[id(r)], r.config.seed))  # fmt: skip
        # the frames of the checks drawn (that succeeded from every start): the panel's range
        every = [c["frames"] / 1000 for r in runs for c in r.checks if c["success_rate"] == 1.0]
        span = max(every) - min(every)
        dodged = dodged or len(runs) > 1
        for column, measure in enumerate(measures):
            axis = axes[row * len(measures) + column]
            for place, record in enumerate(runs):
                frames = np.array([c["frames"] for c in record.checks]) / 1000
                frames = frames + dodge(place, len(runs), span)
                ratio = _ratios(record, OPTIMAL_MEASURES[measure])
                seed = seeds.index(record.config.seed)
                style = line_style(seed if one else everyone.index(name[id(record)]))
                face = style["color"] if place == 0 else "none"
                drawn = axis.plot(frames, ratio, marker=marker_of(seed), markersize=3.5,
                                  markerfacecolor=face, linewidth=1.1, **style)[0]  # fmt: skip
                if np.isfinite(ratio[-1]):
                    axis.plot(frames[-1:], ratio[-1:], "x", color=style["color"], markersize=7)
                    crosses = True
                key = f"seed {record.config.seed}" if one else name[id(record)]
                handles.setdefault(key, drawn)
            if factor:
                axis.axhline(factor, linestyle="--", color="grey", linewidth=0.8)
            style_axis(axis, f"{scene}: {measure} greedy episode / optimum", 2)
    ranges = {tuple(np.round(axis.get_xlim(), 1)) for axis in axes}
    if len(ranges) > 1:  # the rows' frames differ: each panel its label
        for axis in axes:
            axis.set_xlabel("frames (thousands)", fontsize=8)
    else:
        label_bottom(axes, len(measures), "frames (thousands)")
    notes = ["x: the last check, where every start succeeded"] if crosses else []
    notes += [f"dashed: {factor:g}"] if factor else []
    notes += ["runs dodged sideways, hollow after the first"] if dodged else []
    title = "greedy checks: episode over verify's optimum where every start succeeded"
    title += f"\n({'; '.join(notes)})" if notes else ""
    if one:
        title += f"\nvariant {labels[0]}"
    figure.suptitle(title, fontsize=9)
    if not one and len(seeds) > 1:
        from matplotlib.lines import Line2D

        for index, seed in enumerate(seeds):
            handles[f"seed {seed}"] = Line2D([], [], color="grey", linestyle="none",
                                             marker=marker_of(index))  # fmt: skip
    legend_below(figure, list(handles.values()), list(handles), None if one else "variant, seed")
    return figure


def plot_checks(records: list[RunRecord], path: Path, factor: float | None = 1.1) -> bool:
    """Write the greedy checks to ``path``; False (nothing written) when no check of any run
    succeeded from every start: such a plot would be empty."""
    figure = checks_figure(records, factor)
    if figure is None:
        return False
    save(figure, path)
    return True
