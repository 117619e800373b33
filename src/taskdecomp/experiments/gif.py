"""An episode as an animated GIF, each frame captioned: the mission, the step, the sub-task
and the reward; it ends with the episode (the goal, a failure or the time limit), or says
where it was cut.

Holds:
    episode_gif -- step an env with a policy to the episode's end (at most ``max_frames``
        frames), caption every frame, write the GIF; returns what it wrote.
    rollout_gif -- :func:`episode_gif` of a trained run's policy (greedy by default).
    write_gif -- captioned frames as a GIF (the executor's, :mod:`taskdecomp.executor`).
    GifEpisode -- the frames written, the steps, how the episode ended, the captions.
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["GifEpisode", "episode_gif", "rollout_gif", "write_gif"]

#: frames at most in a GIF (about 75 s at 150 ms a frame)
MAX_FRAMES = 500
#: the grid drawn at most this wide, the caption at least this wide (pixels)
GRID_WIDTH, CAPTION_WIDTH = 640, 480
FONT_SIZE = 13


@dataclass
class GifEpisode:
    frames: int
    steps: int
    ended: str  # "goal reached", "failed", "time limit", or "cut at N frames"
    captions: list[str] = field(default_factory=list)


def _font():
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=FONT_SIZE)
    except (TypeError, OSError):  # Pillow without FreeType: the bitmap font
        return ImageFont.load_default()


def _lines(text: str, width: int) -> list[str]:
    return [part for line in text.split("\n") for part in textwrap.wrap(line, width // 7) or [""]]


def _captioned(image: np.ndarray, lines: list[str], rows: int, font):
    """The frame over a white band of ``rows`` text lines (every frame of a GIF one size)."""
    from PIL import Image, ImageDraw

    width = max(image.shape[1], CAPTION_WIDTH)
    height = image.shape[0] + 8 + (FONT_SIZE + 4) * rows
    canvas = Image.new("RGB", (width, height), (255, 255, 255))
    canvas.paste(Image.fromarray(image), ((width - image.shape[1]) // 2, 0))
    draw = ImageDraw.Draw(canvas)
    for number, line in enumerate(lines):
        y = image.shape[0] + 4 + (FONT_SIZE + 4) * number
        draw.text((6, y), line, fill=(20, 20, 20), font=font)
    return canvas


def _subtask(info: dict) -> str:
    if "subtask_index" not in info:
        return "sub-task: -"
    done, count = info["subtask_index"], info["subtasks_total"]
    if done >= count:
        return f"sub-tasks: all {count} done"
    return f"sub-task {done + 1} of {count}: {info['subtask']}"


def _caption(mission: str, step: int, info: dict, reward: float, total: float, end: str) -> str:
    text = f"mission: {mission}\nstep {step}   reward {reward:+.2f}   return {total:.2f}"
    return text + f"\n{_subtask(info)}" + (f"\n{end}" if end else "")


def episode_gif(
    env,
    act: Callable[[Any, bool], int],
    path: Path,
    seed: int,
    max_frames: int = MAX_FRAMES,
    duration: int = 150,
) -> GifEpisode:
    """One episode of ``env`` (made with ``render_mode="rgb_array"``) under ``act(obs,
    first)`` to its end or to ``max_frames`` frames (the start's included), as a GIF at
    ``path`` whose last frame (and comment) says how it ended."""
    scene_env: Any = env.unwrapped
    tile = int(np.clip(GRID_WIDTH // scene_env.width, 8, 32))
    obs, info = env.reset(seed=seed)
    mission = scene_env.mission
    images = [scene_env.get_frame(highlight=True, tile_size=tile)]
    infos, rewards = [info], [0.0]
    ended, first = "", True
    while len(images) < max_frames:
        action = act(obs, first)
        first = False
        obs, reward, terminated, truncated, info = env.step(int(action))
        images.append(scene_env.get_frame(highlight=True, tile_size=tile))
        infos.append(info)
        rewards.append(float(reward))
        if terminated or truncated:
            success = info.get("success", reward > 0)
            ended = "goal reached" if terminated and success else "failed" if terminated else (
                "time limit")  # fmt: skip
            break
    steps = len(images) - 1
    ended = ended or f"cut at {len(images)} frames (the episode goes on)"
    last = ended if ended.startswith("cut") else f"episode over at step {steps}: {ended}"
    totals = np.cumsum(rewards)
    captions = [
        _caption(mission, step, infos[step], rewards[step], float(totals[step]),
                 last if step == steps else "")
        for step in range(len(images))
    ]  # fmt: skip
    write_gif(path, images, captions, f"{mission}; {steps} steps; {ended}", duration)
    return GifEpisode(len(images), steps, ended, captions)


def write_gif(
    path: Path, images: list[np.ndarray], captions: list[str], comment: str, duration: int = 150
) -> None:
    """The frames, each over its caption (every frame one size), as an animated GIF at
    ``path`` that dwells on its last frame; ``comment`` in the file."""
    font = _font()
    width = max(images[0].shape[1], CAPTION_WIDTH)
    wrapped = [_lines(text, width) for text in captions]
    rows = max(len(lines) for lines in wrapped)
    frames = [
        _captioned(image, lines, rows, font) for image, lines in zip(images, wrapped, strict=True)
    ]
    durations = [duration] * (len(frames) - 1) + [max(duration, 2000)]  # dwell on the end
    frames[0].save(path, format="GIF", save_all=True, append_images=frames[1:],
                   duration=durations, loop=0, comment=comment)  # fmt: skip


def rollout_gif(
    run_dir: Path,
    path: Path,
    seed: int = 10_000,
    max_frames: int = MAX_FRAMES,
    greedy: bool = True,
) -> GifEpisode:
    """An episode of the run's trained policy (model.zip), greedy (argmax) or sampled."""
    from taskdecomp.problem import problem_of_run
    from taskdecomp.train.envs import env_factory
    from taskdecomp.train.trainer import load_model

    config, model = load_model(run_dir)
    env = env_factory(config, problem_of_run(run_dir, config), True, render_mode="rgb_array")()
    state: list[Any] = [None]

    def act(obs, first: bool) -> int:
        start = np.array([first], dtype=bool)
        action, state[0] = model.predict(obs, state=state[0], episode_start=start,
                                         deterministic=greedy)  # fmt: skip
        return int(action)

    try:
        return episode_gif(env, act, path, seed, max_frames)
    finally:
        env.close()
