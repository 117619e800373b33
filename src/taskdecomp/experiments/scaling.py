"""Frames to solve against the size of the task, over the scenes of a study.

Holds:
    ScalePoint, scale_points -- one run: its scene's rooms, its plan (commands, and verify's
        optimum with the sub-tasks, the mean over start directions), frames and wall-clock
        seconds to solve (None: never), the greedy episodes over the optimum.
    growth -- per variant, fitted over its solved runs: frames per optimum action (a least
        squares line) and the growth exponent (the slope of log frames against log optimum;
        at most 1 is at most linear growth).
    plot_scaling -- frames to solve against the optimum and against the rooms, a colour and
        a marker per variant, runs that never solved drawn at the budget.
    scaling_markdown -- the per-scene medians and the fits as Markdown tables.
    spans_sizes -- whether the runs cover tasks of more than one length.

Why: a study of houses of growing size asks how the cost of learning grows with the task;
one frames-to-solve table per scene cannot say it. Runs that never solved carry no frames
to solve, so the fits are over the solved runs alone and say how many did not solve (their
frames to solve is at least the budget: the fit is then a lower bound on the growth).
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from taskdecomp.experiments.aggregate import RunRecord, scene_key

__all__ = [
    "ScalePoint",
    "growth",
    "plot_scaling",
    "scale_points",
    "scaling_markdown",
    "spans_sizes",
]


@dataclass(frozen=True)
class ScalePoint:
    scene: str
    variant: str
    seed: int
    rooms: int
    commands: int
    optimum: float  # verify's shortest solution with the sub-tasks, mean over the starts
    budget: int
    frames_to_solve: int | None
    seconds_to_solve: float | None
    seconds: float | None  # the run's wall-clock time, to its end
    greedy_over_optimum: float | None


def scale_points(records: list[RunRecord], problems: list) -> list[ScalePoint]:
    """A point per run that has verify's optimum; ``problems`` are the runs' Problems."""
    points = []
    for record, problem in zip(records, problems, strict=True):
        lengths = [v for v in problem.optimum.values() if v]
        if not lengths or not record.rows:
            continue
        solved = record.frames_to_solve
        seconds_to_solve = next(
            (row["seconds"] for row in record.rows if row["frames"] == solved), None
        )
        summary = record.summary or {}
        greedy = summary.get("evaluation", {}).get("greedy", {})
        points.append(
            ScalePoint(
                scene=record.config.scene_label,
                variant=record.config.reward_label,
                seed=record.config.seed,
                rooms=len(problem.scene.rooms),
                commands=len(problem.commands),
                optimum=statistics.mean(lengths),
                budget=record.config.frames,
                frames_to_solve=solved,
                seconds_to_solve=seconds_to_solve if solved is not None else None,
                seconds=record.rows[-1]["seconds"],
                greedy_over_optimum=greedy.get("length_over_optimum"),
            )
        )
    return points


def _by_variant(points: list[ScalePoint]) -> dict[str, list[ScalePoint]]:
    variants: dict[str, list[ScalePoint]] = {}
    for point in points:
        variants.setdefault(point.variant, []).append(point)
    return dict(sorted(variants.items()))


def growth(points: list[ScalePoint]) -> dict[str, dict]:
    """Per variant: runs, solved, and over the solved runs (when they span at least two
    optimum lengths) ``slope`` (frames per action of the optimum), ``intercept`` and
    ``exponent`` (frames ~ optimum ** exponent)."""
    fits = {}
    for variant, runs in _by_variant(points).items():
        solved = [p for p in runs if p.frames_to_solve is not None]
        fit: dict = {
            "runs": len(runs),
            "solved": len(solved),
            "scenes": len({p.scene for p in runs}),
        }
        x = np.array([p.optimum for p in solved], dtype=float)
        y = np.array([p.frames_to_solve for p in solved], dtype=float)
        if len(set(x.tolist())) >= 2:
            slope, intercept = np.polyfit(x, y, 1)
            exponent, _ = np.polyfit(np.log(x), np.log(y), 1)
            fit.update(slope=float(slope), intercept=float(intercept), exponent=float(exponent))
        fits[variant] = fit
    return fits


def plot_scaling(points: list[ScalePoint], path: Path) -> None:
    """Frames to solve against verify's optimum and against the rooms, two panels at the
    docs' width, one legend below. A variant has its colour and its marker (no two variants
    share both), hollow, and a small sideways dodge of its own, so that equal points of two
    variants stay apart; runs that never solved are drawn at the budget with a cross over
    the variant's marker; the fits within [0, the budget]. The rooms axis is log 2, the
    dodge proportional there, its ticks the room counts."""
    from matplotlib.lines import Line2D

    from taskdecomp.experiments.figures import (
        dodge,
        legend_below,
        line_style,
        marker_of,
        panel_grid,
        save,
        style_axis,
    )

    figure, axes = panel_grid(2, row_height=3.0)
    fits = growth(points)
    budget = max(p.budget for p in points)
    by_variant = _by_variant(points)
    optima = [p.optimum for p in points]
    rooms = sorted({p.rooms for p in points})
    seeds = sorted({p.seed for p in points})
    spans = {"optimum": max(optima) - min(optima) or 1.0, "rooms": 1.0}  # rooms: in log 2
    handles, labels = [], []
    never_drawn = False
    for index, (variant, runs) in enumerate(by_variant.items()):
        style = line_style(index)
        color, marker = style["color"], marker_of(index)
        for axis, measure in zip(axes, ("optimum", "rooms"), strict=True):
            # the variant's dodge, and within it its seeds' (a third of a variant's step)
            step = 0.012 if measure == "optimum" else 0.015
            shift = {p: dodge(index, len(by_variant), spans[measure], step)
                     + dodge(seeds.index(p.seed), len(seeds), spans[measure], step / 3)
                     for p in runs}  # fmt: skip

            def where(p: ScalePoint, measure: str = measure, shift: dict = shift) -> float:
                if measure == "optimum":
                    return p.optimum + shift[p]
                return p.rooms * 2 ** shift[p]  # proportional on the log axis

            solved = [p for p in runs if p.frames_to_solve is not None]
            never = [p for p in runs if p.frames_to_solve is None]
            axis.scatter([where(p) for p in solved],
                         [(p.frames_to_solve or 0) / 1000 for p in solved], s=18,
                         marker=marker, facecolors="none", edgecolors=color,
                         linewidths=0.9)  # fmt: skip
            if never:
                never_drawn = True
                xs = [where(p) for p in never]
                axis.scatter(xs, [budget / 1000] * len(never), s=22, marker=marker,
                             facecolors="none", edgecolors=color, linewidths=0.9)  # fmt: skip
                axis.scatter(xs, [budget / 1000] * len(never), s=14, marker="x", color=color,
                             linewidths=0.7)  # fmt: skip
        handles.append(Line2D([], [], marker=marker, markerfacecolor="none",
                              markeredgecolor=color, linewidth=0.8, **style))  # fmt: skip
        labels.append(variant)
        fit = fits[variant]
        if "slope" in fit:
            along = np.linspace(min(p.optimum for p in runs), max(p.optimum for p in runs), 200)
            ys = fit["intercept"] + fit["slope"] * along
            ys = np.where((ys >= 0) & (ys <= budget), ys, np.nan)  # within [0, the budget]
            axes[0].plot(along, ys / 1000, linewidth=0.8, **style)
    for axis, label in zip(axes, ("verify's optimum (actions, mean over starts)", "rooms"),
                           strict=True):  # fmt: skip
        axis.axhline(budget / 1000, color="grey", linewidth=0.6, linestyle=":")
        axis.set_xlabel(label, fontsize=8)
        style_axis(axis, "", 2)
    axes[0].set_ylabel("frames to solve (k)", fontsize=8)
    axes[1].set_xscale("log", base=2)
    axes[1].set_xticks(rooms, [str(r) for r in rooms])
    axes[1].minorticks_off()
    axes[1].set_xlim(rooms[0] / 2**0.5, rooms[-1] * 2**0.5)
    notes = ["x: never solved (at the dotted budget)"] if never_drawn else ["dotted: the budget"]
    notes += ["lines: fit over solved"] if any("slope" in f for f in fits.values()) else []
    notes += ["dodged sideways per variant and seed"]
    figure.suptitle("frames to solve\n" + "; ".join(notes), fontsize=9)
    legend_below(figure, handles, labels, "variant")
    save(figure, path)


def _median(values: list[float], unit: str = "") -> str:
    return f"{statistics.median(values):,.0f}{unit}" if values else "-"


def scaling_markdown(points: list[ScalePoint]) -> str:
    """Per scene and variant (rooms, optimum, solved, median frames and seconds to solve,
    the median greedy length over the optimum), then per variant its fit."""
    lines = [
        "| scene | rooms | commands | optimum | variant | solved | frames to solve (median "
        "of solved) | seconds to solve | run seconds | greedy / optimum |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    groups: dict[tuple[str, str], list[ScalePoint]] = {}
    for point in points:
        groups.setdefault((point.scene, point.variant), []).append(point)

    def order(key: tuple[str, str]) -> tuple:
        first = groups[key][0]
        return (first.rooms, first.optimum, scene_key(key[0]), key[1])

    for scene, variant in sorted(groups, key=order):
        runs = groups[(scene, variant)]
        solved = [p for p in runs if p.frames_to_solve is not None]
        greedy = [p.greedy_over_optimum for p in runs if p.greedy_over_optimum is not None]
        lines.append(
            f"| {scene} | {runs[0].rooms} | {runs[0].commands} | {runs[0].optimum:.1f} | "
            f"{variant} | {len(solved)}/{len(runs)} | "
            f"{_median([(p.frames_to_solve or 0) / 1000 for p in solved], 'k')} | "
            f"{_median([p.seconds_to_solve for p in solved if p.seconds_to_solve is not None])} | "
            f"{_median([p.seconds for p in runs if p.seconds is not None])} | "
            + (f"{statistics.median(greedy):.2f} |" if greedy else "- |")
        )
    lines += [
        "",
        "| variant | scenes | solved | frames per optimum action (fit) | growth exponent |",
        "|---|---|---|---|---|",
    ]
    for variant, fit in growth(points).items():
        slope = f"{fit['slope']:,.0f}" if "slope" in fit else "-"
        exponent = f"{fit['exponent']:.2f}" if "exponent" in fit else "-"
        lines.append(
            f"| {variant} | {fit['scenes']} | {fit['solved']}/{fit['runs']} | {slope} | "
            f"{exponent} |"
        )
    return "\n".join(lines)


def spans_sizes(points: list[ScalePoint]) -> bool:
    """Whether the runs cover at least two optimum lengths (a study of sizes)."""
    return len({p.optimum for p in points}) >= 2
