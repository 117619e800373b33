"""Aggregates of a report's runs with their uncertainty, as the field now reports them
(Agarwal et al., 2021, with their rliable library).

Holds:
    solve_speed -- a run's score: ``1 - frames to solve / frames budget`` (0: never solved).
    score_table -- the report table's rows -> {variant: (scenes, runs x scenes scores)}.
    intervals -- per variant: the interquartile mean (IQM) with a 95% stratified-bootstrap
        confidence interval, the median and the mean of the scores.
    improvements -- the probability that a variant's run beats the reference variant's, on the
        scenes both ran, with its confidence interval.
    profiles -- the performance profile of each variant: the fraction of runs whose score
        passes each threshold, with its band; ``plot_profiles`` draws them.
    aggregate_markdown -- the tables of the report's "Aggregates" section.

Three seeds are few: the intervals are wide, and say so. Each bootstrap is seeded on its own
(rliable draws from NumPy's global generator, which is seeded for it and restored after), so
a report built twice from the same runs is the same, and a variant's interval does not depend
on the other variants in the report.
"""

from __future__ import annotations

import warnings
from contextlib import contextmanager
from pathlib import Path

import numpy as np

__all__ = [
    "PAIR_REPS",
    "REPS",
    "aggregate_markdown",
    "improvements",
    "intervals",
    "plot_profiles",
    "profiles",
    "score_table",
    "solve_speed",
]

#: bootstrap resamples: of the IQM and the profiles, and of the probability of improvement
#: (a pairwise statistic, the slow one)
REPS = 1000
PAIR_REPS = 200
SEED = 0
THRESHOLDS = np.linspace(0.0, 1.0, 51)


def solve_speed(frames_to_solve: float | None, budget: float) -> float:
    if frames_to_solve is None or not budget:
        return 0.0
    return max(0.0, 1.0 - frames_to_solve / budget)


def score_table(table: list[dict]) -> dict[str, tuple[list[str], np.ndarray]]:
    """{variant: (scenes, scores of shape runs x scenes)}; a variant whose scenes ran
    different numbers of seeds keeps the first that many of each."""
    by_variant: dict[str, dict[str, list[float]]] = {}
    for row in table:
        budget = row.get("max_frames") or 0
        scores = [solve_speed(f, budget) for f in row["frames_to_solve"]]
        by_variant.setdefault(row["reward"], {})[row["scene"]] = scores
    result = {}
    for variant, scenes in by_variant.items():
        runs = min(len(s) for s in scenes.values())
        if runs == 0:
            continue
        names = list(scenes)
        result[variant] = (names, np.array([scenes[n][:runs] for n in names]).T)
    return result


def _rng() -> np.random.RandomState:
    # rliable hands arch a RandomState, which arch now deprecates (a FutureWarning per call)
    warnings.filterwarnings("ignore", "random_state is deprecated", FutureWarning)
    return np.random.RandomState(SEED)


@contextmanager
def _seeded():
    """rliable draws its resampling indices from NumPy's global generator, whatever
    random_state it is given: seed that, and give the caller's state back after."""
    state = np.random.get_state()
    np.random.seed(SEED)
    try:
        yield
    finally:
        np.random.set_state(state)


def _interval(bootstrap, func, reps: int) -> tuple[float, float]:
    with _seeded():
        band = bootstrap.conf_int(func, reps=reps, size=0.95, method="percentile")
    low, high = np.ravel(band)[:2]
    return float(low), float(high)


def intervals(scores: dict[str, tuple[list[str], np.ndarray]]) -> dict[str, dict]:
    """Each variant bootstrapped on its own, from the same seed: a variant's interval does
    not depend on the others in the report."""
    from rliable import library, metrics

    def iqm(matrix: np.ndarray) -> np.ndarray:
        return np.array([metrics.aggregate_iqm(matrix)])

    found = {}
    for variant, (scenes, matrix) in scores.items():
        bootstrap = library.StratifiedBootstrap(matrix, random_state=_rng())
        found[variant] = {
            "scenes": scenes,
            "runs": int(matrix.shape[0]),
            "iqm": float(iqm(matrix)[0]),
            "ci": _interval(bootstrap, iqm, REPS),
            "median": float(np.median(matrix)),
            "mean": float(np.mean(matrix)),
        }
    return found


def improvements(scores: dict[str, tuple[list[str], np.ndarray]], reference: str) -> dict:
    """P(a run of the variant scores above one of ``reference``), per variant, on the scenes
    both ran (the same number of runs of each)."""
    from rliable import library, metrics

    base_scenes, base = scores[reference]
    found = {}
    for variant, (scenes, matrix) in scores.items():
        common = [s for s in scenes if s in base_scenes]
        if variant == reference or not common:
            continue
        runs = min(matrix.shape[0], base.shape[0])
        mine = matrix[:runs, [scenes.index(s) for s in common]]
        theirs = base[:runs, [base_scenes.index(s) for s in common]]
        bootstrap = library.StratifiedIndependentBootstrap(mine, theirs, random_state=_rng())
        found[variant] = {
            "p": float(metrics.probability_of_improvement(mine, theirs)),
            "ci": _interval(bootstrap, metrics.probability_of_improvement, PAIR_REPS),
        }
    return found


def profiles(scores: dict[str, tuple[list[str], np.ndarray]]) -> tuple[dict, dict]:
    """(point, band) per variant: the score distribution at each threshold (the fraction of
    runs above it, averaged over scenes) and its stratified-bootstrap interval."""
    from rliable import library

    def distribution(matrix: np.ndarray) -> np.ndarray:
        return np.array([np.mean(matrix > tau) for tau in THRESHOLDS])

    point, band = {}, {}
    for variant, (_, matrix) in scores.items():
        point[variant] = distribution(matrix)
        bootstrap = library.StratifiedBootstrap(matrix, random_state=_rng())
        with _seeded():
            band[variant] = np.asarray(
                bootstrap.conf_int(distribution, reps=REPS, size=0.95, method="percentile")
            )
    return point, band


def plot_profiles(scores: dict[str, tuple[list[str], np.ndarray]], path: Path) -> None:
    """A panel per variant (rows of three): its profile and 95% band (within [0, 1]) in
    colour, every other variant's profile thin and grey behind it. A variant's colour and
    line style are those of its place among the names sorted, as in the report's other
    pictures."""
    from taskdecomp.experiments.figures import (
        label_bottom,
        line_style,
        panel_grid,
        save,
        style_axis,
    )

    point, band = profiles(scores)
    figure, axes = panel_grid(len(scores), row_height=2.0, sharey=True)
    names = sorted(scores)
    for axis, variant in zip(axes, scores, strict=True):
        for other in scores:
            if other != variant:
                axis.plot(THRESHOLDS, point[other], color="0.75", linewidth=0.7)
        style = line_style(names.index(variant))
        axis.plot(THRESHOLDS, point[variant], linewidth=1.4, **style)
        low, high = np.clip(band[variant][0], 0, 1), np.clip(band[variant][1], 0, 1)
        axis.fill_between(THRESHOLDS, low, high, alpha=0.2, color=style["color"], linewidth=0)
        axis.set_ylim(-0.04, 1.04)
        style_axis(axis, variant, min(3, len(scores)))
    label_bottom(axes, min(3, len(scores)), "threshold tau (1 - frames to solve / budget)")
    figure.supylabel("fraction of runs with score > tau", fontsize=8)
    grey = "; grey: the other variants" if len(scores) > 1 else ""
    title = "performance profiles" if len(scores) > 1 else "performance profile"
    figure.suptitle(f"{title} (band: 95% bootstrap interval{grey})", fontsize=9)
    save(figure, path)


def aggregate_markdown(table: list[dict]) -> str:
    """The "Aggregates" section's tables (empty when no run has a budget)."""
    scores = score_table(table)
    if not scores:
        return ""
    found = intervals(scores)
    lines = [
        "| variant | scenes | runs per scene | IQM [95% CI] | median | mean |",
        "|---|---|---|---|---|---|",
    ]
    for variant, e in found.items():
        low, high = e["ci"]
        lines.append(
            f"| {variant} | {', '.join(e['scenes'])} | {e['runs']} | {e['iqm']:.2f} "
            f"[{low:.2f}, {high:.2f}] | {e['median']:.2f} | {e['mean']:.2f} |"
        )
    reference = next(iter(scores))
    better = improvements(scores, reference)
    if better:
        lines += ["", f"Probability of improvement over `{reference}` (on the scenes both ran):",
                  "", "| variant | P(variant > reference) [95% CI] |", "|---|---|"]  # fmt: skip
        for variant, e in better.items():
            low, high = e["ci"]
            lines.append(f"| {variant} | {e['p']:.2f} [{low:.2f}, {high:.2f}] |")
    return "\n".join(lines)
