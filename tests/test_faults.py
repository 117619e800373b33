"""Faults and hostile inputs outside the command-line corpus: the Python and Gymnasium
entry points, failures injected mid-write, names from data files, permissions."""

from __future__ import annotations

import os
import stat

import gymnasium as gym
import pytest

import taskdecomp  # noqa: F401  (registers the ids)
from taskdecomp.cli import main
from taskdecomp.errors import TaskdecompError
from taskdecomp.scene import SceneError, parse_scene

MEDIUM = taskdecomp.scene.load_scene("medium").source.read_text()


@pytest.mark.parametrize(
    "kwargs, says",
    [
        ({"shield": "no"}, "shield must be true, false or None"),
        ({"navigation": "no"}, "navigation must be true or false, got 'no'"),
        ({"observe_subtask": 1}, "observe_subtask must be true or false"),
        ({"idle_penalty": "x"}, "idle_penalty must be at least 0"),
        ({"idle_penalty": float("nan")}, "idle_penalty must be at least 0"),
        ({"max_steps": 0}, "max_steps must be a whole number of 1 or more, got 0"),
        ({"max_steps": True}, "max_steps must be a whole number of 1 or more"),
        ({"gamma": 0}, "gamma must be in (0, 1]"),
        ({"reward": "shaped"}, "unknown reward 'shaped'"),
        ({"render_mode": "ascii"}, "render_mode must be None, 'human' or 'rgb_array'"),
    ],
)
def test_bad_gymnasium_kwargs_are_refused_by_name(kwargs, says):
    with pytest.raises(TaskdecompError) as caught:
        gym.make("taskdecomp/Medium-Dense-v0", **kwargs)
    assert says in str(caught.value)


def test_gym_make_refuses_a_scene_whose_furniture_blocks_the_door(tmp_path):
    path = tmp_path / "blocked.yaml"
    path.write_text(MEDIUM.replace("#..D.#\n  #.T#.#", "#.TD.#\n  #..#.#"))
    with pytest.raises(TaskdecompError, match="in front of it holds the table"):
        gym.make("taskdecomp/SceneReward-v0", scene=str(path))


def test_a_bug_reaching_main_is_one_line_and_exit_1_with_the_traceback_on_debug(
    monkeypatch, capsys
):
    import taskdecomp.cli.scene_commands as scene_commands

    def broken(scene):
        raise ZeroDivisionError("division by zero")

    monkeypatch.setattr(scene_commands, "_describe", broken)
    assert main(["scenes"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "internal error (a bug" in err and "ZeroDivisionError" in err
    assert main(["--debug", "scenes"]) == 1
    assert "Traceback (most recent call last)" in capsys.readouterr().err


def test_a_write_that_fails_midway_leaves_no_file(tmp_path, monkeypatch, capsys):
    from PIL import Image

    def torn(self, fp, *args, **kwargs):
        with open(fp, "wb") as handle:
            handle.write(b"\x89PNG half")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(Image.Image, "save", torn)
    assert main(["show", "easy", "--out", str(tmp_path / "easy.png")]) == 2
    assert "No space left on device" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_written_files_get_the_users_permissions_not_private_ones(tmp_path, capsys):
    old = os.umask(0o022)
    try:
        assert main(["show", "easy", "--out", str(tmp_path / "easy.png")]) == 0
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "easy.png").stat().st_mode) == 0o644


def test_names_from_a_scene_file_never_become_paths(tmp_path, monkeypatch):
    from taskdecomp.planner.cache import cached_plan
    from taskdecomp.task import default_task
    from taskdecomp.train.config import TrainConfig

    cache = tmp_path / "cache"
    monkeypatch.setenv("TASKDECOMP_CACHE", str(cache))
    for name in ("../../escape/b", "x" * 300):
        scene = parse_scene(MEDIUM.replace("name: medium", f"name: '{name}'"))
        cached_plan(scene, (default_task(scene),))
    written = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert written and all(cache in p.parents for p in written)
    assert all(len(p.name) < 100 for p in written)
    long = tmp_path / ("y" * 200 + ".yaml")
    long.write_text(MEDIUM)
    assert len(TrainConfig(preset="paper", scene=str(long)).run_name) < 100


def test_a_huge_scene_file_is_refused_before_it_is_read(tmp_path):
    path = tmp_path / "huge.yaml"
    path.write_text(MEDIUM + "#" * 10_000_000)
    with pytest.raises(SceneError, match="more than the 1,000,000 a scene file may have"):
        taskdecomp.scene.load_scene(path)


def test_a_huge_map_is_refused_with_the_limit_and_how_to_raise_it():
    rows = ["#" * 300] + ["#" + "." * 298 + "#"] * 298 + ["#" * 300]
    rows[1] = "#@" + "." * 297 + "#"
    text = "map: |\n" + "".join(f"  {row}\n" for row in rows) + "rooms: {hall: [1, 1]}\n"
    with pytest.raises(
        SceneError, match="90,000 cells, more than the 40,000 allowed.*TASKDECOMP_MAX_MAP_CELLS"
    ):
        parse_scene(text)


def test_force_deletes_nothing_when_the_new_settings_are_refused(tmp_path, capsys):
    run = tmp_path / "runs" / "old"
    run.mkdir(parents=True)
    (run / "summary.json").write_text("{}")
    args = ["train", "--learning-rate", "-1", "--force", "--runs-dir", str(tmp_path / "runs")]
    assert main(args) == 2
    assert (run / "summary.json").read_text() == "{}"
