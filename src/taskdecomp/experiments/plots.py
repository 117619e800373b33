"""Plots like the paper's Figures 4 and 6, over seeds, and a GIF of a trained agent.

Holds:
    plot_curves -- mean over seeds of a log column against frames, a band of one standard
        deviation, one panel per scene, one line per reward variant.
    plot_checks -- the greedy checks of each run (eval.csv): the mean and the longest greedy
        episode over verify's optimum when every start succeeds, against frames.
    rollout_gif -- an episode of a trained policy (sampled actions), as an animated GIF.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from taskdecomp.experiments.aggregate import RunRecord, scene_key
from taskdecomp.train.config import OPTIMAL_MEASURES

__all__ = ["plot_checks", "plot_curves", "rollout_gif"]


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


def plot_curves(records: list[RunRecord], column: str, path: Path, ylabel: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scenes = sorted({r.config.scene_label for r in records}, key=scene_key)
    figure, axes = plt.subplots(1, len(scenes), figsize=(5 * len(scenes), 3.6), squeeze=False)
    for axis, scene in zip(axes[0], scenes, strict=True):
        variants: dict[str, list[RunRecord]] = {}
        for record in records:
            if record.config.scene_label == scene and record.rows:
                variants.setdefault(record.config.reward_label, []).append(record)
        for label, runs in sorted(variants.items()):
            frames, mean, std = _series(runs, column)
            if not len(frames):
                continue
            seeds = f"{len(runs)} seed{'s' if len(runs) > 1 else ''}"
            line = axis.plot(frames / 1000, mean, label=f"{label} ({seeds})", linewidth=1.2)
            axis.fill_between(
                frames / 1000, mean - std, mean + std, alpha=0.2, color=line[0].get_color()
            )
        axis.set_title(scene)
        axis.set_xlabel("frames (thousands)")
        axis.set_ylabel(ylabel)
        if axis.get_lines():
            axis.legend(fontsize=7)
        axis.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(path, format=path.suffix.lstrip(".") or "png", dpi=110)
    plt.close(figure)


def plot_checks(records: list[RunRecord], path: Path, factor: float | None = 1.1) -> None:
    """One column per scene; the mean (top) and longest (bottom) greedy episode over the
    optimum at each check, a line per run: colour by seed, line style by variant, a cross on
    the last check; a gap where some start failed, a dashed line at ``factor``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    checked = [r for r in records if r.checks]
    scenes = sorted({r.config.scene_label for r in checked}, key=scene_key)
    labels = sorted({r.config.reward_label for r in checked})
    seeds = sorted({r.config.seed for r in checked})
    styles = ("-", "--", ":", "-.")
    measures = ("mean", "longest")
    figure, axes = plt.subplots(
        len(measures), len(scenes), figsize=(5 * len(scenes), 6.4), squeeze=False
    )
    for column, scene in enumerate(scenes):
        for row, name in enumerate(measures):
            axis, key = axes[row][column], OPTIMAL_MEASURES[name]
            for record in sorted(checked, key=lambda r: (r.config.reward_label, r.config.seed)):
                if record.config.scene_label != scene:
                    continue
                frames = np.array([c["frames"] for c in record.checks]) / 1000
                ratio = np.array(
                    [c[key] if c["success_rate"] == 1.0 else np.nan for c in record.checks],
                    dtype=float,
                )
                colour = f"C{seeds.index(record.config.seed) % 10}"
                style = styles[labels.index(record.config.reward_label) % len(styles)]
                label = f"{record.config.reward_label} seed {record.config.seed}"
                axis.plot(frames, ratio, style, color=colour, marker=".", label=label)
                axis.plot(frames[-1:], ratio[-1:], "x", color=colour, markersize=8)
            if factor:
                axis.axhline(factor, linestyle="--", color="grey", linewidth=0.8)
            axis.set_title(f"{scene}: {name} over the starts")
            axis.set_xlabel("frames (thousands)")
            axis.set_ylabel(f"{name} greedy episode / optimum")
            axis.grid(alpha=0.3)
        axes[0][column].legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, format=path.suffix.lstrip(".") or "png", dpi=110)
    plt.close(figure)


def rollout_gif(run_dir: Path, path: Path, seed: int = 10_000, max_frames: int = 200) -> int:
    """Save one episode of the run's trained policy; returns the number of frames."""
    from PIL import Image

    from taskdecomp.problem import problem_of_run
    from taskdecomp.train.envs import env_factory
    from taskdecomp.train.trainer import load_model

    config, model = load_model(run_dir)
    env = env_factory(config, problem_of_run(run_dir, config), True, render_mode="rgb_array")()
    obs, _ = env.reset(seed=seed)
    scene_env: Any = env.unwrapped
    images = [scene_env.get_frame(highlight=True, tile_size=24)]
    state, start = None, np.ones((1,), dtype=bool)
    for _ in range(max_frames):
        action, state = model.predict(obs, state=state, episode_start=start)
        start = np.zeros((1,), dtype=bool)
        obs, _, terminated, truncated, _ = env.step(int(action))
        images.append(scene_env.get_frame(highlight=True, tile_size=24))
        if terminated or truncated:
            break
    frames = [Image.fromarray(image) for image in images]
    frames[0].save(
        path, format="GIF", save_all=True, append_images=frames[1:], duration=150, loop=0
    )
    return len(frames)
