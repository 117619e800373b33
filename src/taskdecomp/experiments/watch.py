"""Watching a trained policy: ``taskdecomp watch RUN``.

Holds:
    has_display -- whether a window can open (an X or Wayland display).
    ascii_frame -- the scene as text: walls, doors, things by their initials, the agent.
    watch -- episodes of the run's policy in a window, as text in the terminal, or as a GIF.

A window needs a display (``DISPLAY`` or ``WAYLAND_DISPLAY``) and pygame (MiniGrid's
``human`` render mode); without one, ``watch`` writes the GIF of the run's report
(:func:`taskdecomp.experiments.plots.rollout_gif`), and ``--ascii`` replays the episode in
the terminal anywhere.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any, TextIO

import numpy as np

__all__ = ["ascii_frame", "has_display", "watch"]

ARROWS = ">v<^"
ACTIONS = ("left", "right", "forward", "pickup", "drop", "toggle")


def has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def _cell(tile) -> str:
    if tile is None:
        return "."
    if tile.type == "wall":
        return "#"
    if tile.type == "door":
        return "/" if tile.is_open else ("L" if tile.is_locked else "D")
    name = getattr(tile, "name", tile.type)
    # holders in capitals, things carried in small letters
    return name[0].upper() if tile.type in ("container", "support") else name[0].lower()


def ascii_frame(scene_env: Any) -> str:
    """The grid as text, one character a cell: ``#`` wall, ``.`` floor, ``D`` a closed door,
    ``L`` a locked one, ``/`` an open one, a holder's initial in capitals, a movable's in
    small letters, the agent as an arrow.

    Example:
        >>> from taskdecomp.simulator import make_env
        >>> env = make_env("medium")
        >>> _ = env.reset(seed=1)
        >>> print(ascii_frame(env))
        ######
        #v.#F#
        #..#.#
        #..D.#
        #.T#.#
        ######
    """
    grid = scene_env.grid
    x0, y0 = (int(v) for v in scene_env.agent_pos)
    rows = []
    for y in range(grid.height):
        row = ""
        for x in range(grid.width):
            row += ARROWS[scene_env.agent_dir] if (x, y) == (x0, y0) else _cell(grid.get(x, y))
        rows.append(row)
    return "\n".join(rows)


def _episode(model, env, seed: int, max_steps: int, show) -> tuple[bool, int]:
    obs, info = env.reset(seed=seed)
    state, start = None, np.ones((1,), dtype=bool)
    show(0, None, 0.0, info)
    for step in range(1, max_steps + 1):
        action, state = model.predict(obs, state=state, episode_start=start, deterministic=True)
        start = np.zeros((1,), dtype=bool)
        obs, reward, terminated, truncated, info = env.step(int(action))
        show(step, int(action), float(reward), info)
        if terminated or truncated:
            return bool(info.get("success")), step
    return bool(info.get("success")), max_steps


def watch(
    run_dir: str | Path,
    mode: str = "auto",
    out: Path | None = None,
    seed: int = 10_000,
    episodes: int = 1,
    delay: float = 0.15,
    max_steps: int = 1000,
    stream: TextIO | None = None,
) -> str:
    """Play ``episodes`` greedy episodes of the run's policy (model.zip) from ``seed`` on:
    ``mode`` 'window', 'ascii', 'gif', or 'auto' (a window under a display, else a GIF).
    Returns what was shown: a line per episode, or the GIF's path."""
    import sys

    from taskdecomp.problem import problem_of_run
    from taskdecomp.train.envs import env_factory
    from taskdecomp.train.trainer import load_model

    run_dir = Path(run_dir)
    if mode == "auto":
        mode = "window" if has_display() else "gif"
    if mode == "gif":
        from taskdecomp.experiments.plots import rollout_gif

        path = out or run_dir / "watch.gif"
        frames = rollout_gif(run_dir, path, seed=seed)
        return f"{path} ({frames} frames; no display for a window, `--ascii` plays it as text)"
    stream = stream or sys.stdout
    config, model = load_model(run_dir)
    render = "human" if mode == "window" else None
    env = env_factory(config, problem_of_run(run_dir, config), True, render_mode=render)()
    scene_env: Any = env.unwrapped
    mission = scene_env.mission

    def show(step: int, action: int | None, reward: float, info: dict) -> None:
        if mode != "ascii":
            return
        done = info.get("subtasks_done", 0)
        total = info.get("subtasks_total", "?")
        moved = "start" if action is None else ACTIONS[action]
        stream.write("\x1b[H\x1b[2J" if stream.isatty() else "\n")
        stream.write(
            f"{mission}\nstep {step}  {moved}  reward {reward:.2f}  sub-task {done}/{total}: "
            f"{info.get('subtask', '-')}\n{ascii_frame(scene_env)}\n"
        )
        stream.flush()
        if delay:
            time.sleep(delay)

    lines = []
    try:
        for number in range(episodes):
            success, steps = _episode(model, env, seed + number, max_steps, show)
            lines.append(f"episode {number + 1}: {'success' if success else 'no success'} in "
                         f"{steps} steps (seed {seed + number})")  # fmt: skip
    finally:
        env.close()
    return "\n".join(lines)
