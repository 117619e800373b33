"""The command line: listing and rendering scenes, and refusing bad ones without writing."""

from __future__ import annotations

import subprocess
import sys

from PIL import Image

from taskdecomp.cli import main


def test_scenes_lists_the_bundled_ones(capsys):
    assert main(["scenes"]) == 0
    out = capsys.readouterr().out
    for name in ("easy", "medium", "hard"):
        assert name in out
    assert "fridge (container)" in out


def test_show_writes_a_png_of_the_scene(tmp_path):
    out = tmp_path / "pictures" / "medium.png"
    assert main(["show", "medium", "--out", str(out), "--tile-size", "16"]) == 0
    image = Image.open(out)
    assert image.size == (6 * 16, 6 * 16)


def test_show_accepts_a_users_file(tmp_path, capsys):
    from taskdecomp.scene import load_scene

    path = tmp_path / "mine.yaml"
    path.write_text(load_scene("easy").source.read_text().replace("name: easy", "name: mine"))
    assert main(["scenes", str(path)]) == 0
    assert "mine" in capsys.readouterr().out
    assert main(["show", str(path), "--out", str(tmp_path / "mine.png")]) == 0


def test_a_bad_scene_exits_non_zero_and_writes_nothing(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("map: |\n  ###\n  #@X\n  ###\nrooms: {a: [1, 1]}\n")
    out = tmp_path / "bad.png"
    done = subprocess.run(
        [sys.executable, "-m", "taskdecomp.cli", "show", str(path), "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 2
    assert f"{path}:3" in done.stderr and "letter 'X'" in done.stderr
    assert list(tmp_path.iterdir()) == [path]
