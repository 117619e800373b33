"""One episode of a trained policy, frame by frame, for the page to replay:
``python -m taskdecomp.web.episode RUN_DIR OUT.json [--seed N]`` (a job of the queue).

Holds:
    record -- the run's policy (model.zip) from a seeded reset of its evaluation env, as the
        report's GIF plays it (:func:`taskdecomp.experiments.plots.rollout_gif`): each step's
        frame (a PNG as a data URL), action, reward, the sub-task being worked on and the
        return so far.
"""

from __future__ import annotations

import argparse
import base64
import io
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from taskdecomp.errors import TaskdecompError
from taskdecomp.files import write_atomically

__all__ = ["record"]

ACTIONS = ("left", "right", "forward", "pickup", "drop", "toggle", "done")


def _png(frame) -> str:
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(frame).save(buffer, format="PNG", optimize=True)
    return "data:image/png;base64," + base64.b64encode(buffer.getvalue()).decode()


def record(run_dir: Path, seed: int = 10_000, max_steps: int = 300, tile: int = 32) -> dict:
    from taskdecomp.problem import problem_of_run
    from taskdecomp.train.envs import env_factory
    from taskdecomp.train.trainer import load_model

    config, model = load_model(run_dir)
    problem = problem_of_run(run_dir, config)
    env = env_factory(config, problem, True, render_mode="rgb_array")()
    obs, reset_info = env.reset(seed=seed)
    scene_env: Any = env.unwrapped
    subtasks = [s.text for s in problem.subtasks]

    def frame(action: str | None, reward: float, total: float, info: dict) -> dict:
        index = int(info.get("subtask_index", 0))
        return {
            "image": _png(scene_env.get_frame(highlight=True, tile_size=tile)),
            "action": action,
            "reward": round(float(reward), 4),
            "return": round(float(total), 4),
            "subtask": index,
            "subtask_text": str(info.get("subtask") or "all done"),
            "agent": [int(v) for v in scene_env.agent_pos],
        }

    frames = [frame(None, 0.0, 0.0, reset_info)]
    state, start, total, success = None, np.ones((1,), dtype=bool), 0.0, False
    for _ in range(max_steps):
        action, state = model.predict(obs, state=state, episode_start=start, deterministic=True)
        start = np.zeros((1,), dtype=bool)
        obs, reward, terminated, truncated, info = env.step(int(action))
        total += float(reward)
        name = ACTIONS[int(action)] if int(action) < len(ACTIONS) else str(int(action))
        frames.append(frame(name, float(reward), total, info))
        if terminated or truncated:
            success = bool(info.get("success"))
            break
    env.close()
    return {"run": run_dir.name, "seed": seed, "subtasks": subtasks, "frames": frames,
            "success": success, "steps": len(frames) - 1}  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m taskdecomp.web.episode")
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("out", type=Path)
    parser.add_argument("--seed", type=int, default=10_000)
    args = parser.parse_args(argv)
    try:
        data = record(args.run_dir, args.seed)
    except (TaskdecompError, OSError) as error:
        print(f"taskdecomp: error: {error}", file=sys.stderr)
        return 2
    text = json.dumps(data)
    write_atomically(args.out, lambda tmp: tmp.write_text(text))
    print(f"{args.run_dir.name}: {data['steps']} steps, success {data['success']}, "
          f"wrote {args.out}")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
