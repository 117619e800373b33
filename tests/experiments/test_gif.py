"""The report's GIF: it ends with its episode (or says where it was cut), every frame
captioned with the mission, the step, the sub-task and the reward."""

from __future__ import annotations

from PIL import Image

from taskdecomp.abstraction.realize import realize
from taskdecomp.experiments.gif import episode_gif
from taskdecomp.planner import SubTask
from taskdecomp.planner.cache import optimal_plan_cached
from taskdecomp.reward import make_reward_env
from taskdecomp.scene import load_scene
from taskdecomp.simulator import make_env
from taskdecomp.task import default_task

SEED = 3


def test_the_gif_ends_with_the_episode_and_captions_every_frame(tmp_path):
    scene = load_scene("easy")
    plan, _ = optimal_plan_cached(scene, [default_task(scene)])
    walker = make_env(scene)
    walker.reset(seed=SEED)
    actions = [int(a) for command in plan.commands for a in realize(walker, command)]
    env = make_reward_env(scene, reward="dense", subtasks=plan.subtasks, render_mode="rgb_array")
    moves = iter(actions)
    episode = episode_gif(env, lambda obs, first: next(moves), tmp_path / "a.gif", SEED)
    gif = Image.open(tmp_path / "a.gif")
    assert episode.steps == len(actions) and gif.n_frames == episode.frames == len(actions) + 1
    assert episode.ended == "goal reached"
    assert gif.info["comment"].decode().endswith(f"; {len(actions)} steps; goal reached")
    for step, caption in enumerate(episode.captions):
        assert caption.startswith("mission: put the apple on the table")
        assert f"step {step} " in caption and "reward " in caption and "sub-task" in caption
    assert "sub-task 1 of 2: take apple" in episode.captions[0]
    assert episode.captions[-1].endswith(f"episode over at step {len(actions)}: goal reached")
    assert "sub-tasks: all 2 done" in episode.captions[-1]
    sizes = set()
    for index in range(gif.n_frames):  # one size for every frame, the caption band included
        gif.seek(index)
        sizes.add(gif.size)
    assert len(sizes) == 1 and gif.size[0] >= 480


def test_a_gif_cut_short_says_so_and_a_time_limit_is_named(tmp_path):
    subtasks = (SubTask("take", "apple"), SubTask("put", "apple", "table"))
    env = make_reward_env("easy", subtasks=subtasks, render_mode="rgb_array", max_steps=6)
    turn = lambda obs, first: 0  # noqa: E731 (left, forever)
    cut = episode_gif(env, turn, tmp_path / "cut.gif", SEED, max_frames=4)
    assert (cut.frames, cut.ended) == (4, "cut at 4 frames (the episode goes on)")
    assert cut.captions[-1].endswith("cut at 4 frames (the episode goes on)")
    whole = episode_gif(env, turn, tmp_path / "whole.gif", SEED, max_frames=50)
    assert (whole.frames, whole.steps, whole.ended) == (7, 6, "time limit")
    assert Image.open(tmp_path / "whole.gif").n_frames == 7
