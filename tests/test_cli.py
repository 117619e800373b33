"""The command line: listing and rendering scenes, and refusing bad ones without writing."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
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


def test_task_flags_and_text(capsys, tmp_path):
    assert main(["task", "medium", "--object", "apple", "--support", "table"]) == 0
    assert "put the apple on the table in the living room" in capsys.readouterr().out
    out = tmp_path / "task.json"
    assert (
        main(["task", "medium", "grab the apple and set it on the table", "--json", str(out)]) == 0
    )
    assert '"support": "table"' in out.read_text()
    assert main(["task", "medium", "--object", "apple", "--support", "sofa"]) == 2
    assert "choose one of: fridge, table" in capsys.readouterr().err


def test_task_menu_reads_answers_from_stdin():
    done = subprocess.run(
        [sys.executable, "-m", "taskdecomp.cli", "task", "medium"],
        input="1\n2\n1\nn\n",
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr
    assert "objective 1: put the apple on the table in the living room" in done.stdout


def test_plan_prints_writes_json_and_plot_and_refuses_to_overwrite(capsys, tmp_path):
    import json

    from taskdecomp.planner import load_plan
    from taskdecomp.scene import load_scene

    out, plot = tmp_path / "plan.json", tmp_path / "q.png"
    assert main(["plan", "medium", "--json", str(out), "--plot", str(plot), "--compare"]) == 0
    printed = capsys.readouterr().out
    assert "plan from optimal search: 6 commands (shortest: 6" in printed
    assert "Q-learning (Table A1, seed 1): a plan of 6 commands (optimal)" in printed
    assert "4. put apple on table  [R2.2]" in printed
    data = json.loads(out.read_text())
    assert data["lengths"] == {"q_learning": 6, "shortest": 6, "subtasks": 4}
    assert len(data["q_learning"]["moves"]) == 750
    subtasks = load_plan(out, load_scene("medium"))
    assert [s.text for s in subtasks][-1] == "put apple on table"
    assert Image.open(plot).size[0] > 300
    before = out.read_text()
    assert main(["plan", "medium", "--json", str(out)]) == 2
    assert "pass --force" in capsys.readouterr().err and out.read_text() == before


def test_plan_in_words_says_what_it_understood_and_stores_it(capsys, tmp_path):
    import json

    out = tmp_path / "plan.json"
    said = "could you take the apple out of the fridg and put it on the tabel"
    assert main(["plan", "medium", said, "--json", str(out)]) == 2
    err = capsys.readouterr().err
    assert "did you mean 'fridge'?" in err and "--yes" in err and not out.exists()
    assert main(["plan", "medium", said, "--yes", "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "understood: put the apple on the table in the living room" in printed
    assert "note: 'fridg' read as 'fridge'" in printed
    command = json.loads(out.read_text())["command"]
    assert command["corrections"] == {"fridg": "fridge", "tabel": "table"}
    assert command["roles"] == [{"object": "apple", "source": ["fridge"],
                                 "destination": "table", "room": "living room"}]  # fmt: skip


def test_a_near_miss_is_asked_on_a_terminal(monkeypatch, capsys):
    answers = iter(["y", "n"])
    monkeypatch.setattr("sys.stdin.isatty", lambda: True)
    monkeypatch.setattr("builtins.input", lambda prompt: next(answers))
    assert main(["task", "medium", "put the aple on the tabel"]) == 2
    assert "unknown word 'tabel' (did you mean 'table'?)" in capsys.readouterr().err


def test_plan_of_an_impossible_task_fails_and_writes_nothing(tmp_path, capsys):
    scene = Path(__file__).parent / "data" / "key_locked_in_kitchen.yaml"
    out = tmp_path / "plan.json"
    assert (
        main(["plan", str(scene), "--object", "apple", "--support", "table", "--json", str(out)])
        == 2
    )
    assert "cannot be done" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.slow
def test_play_the_compiled_game_from_stdin(tmp_path):
    import os

    done = subprocess.run(
        [sys.executable, "-m", "taskdecomp.cli", "play", "easy"],
        input="help\ntake apple\nput apple on table\n",
        capture_output=True,
        text=True,
        env={**os.environ, "TASKDECOMP_CACHE": str(tmp_path)},
    )
    assert done.returncode == 0, done.stderr
    assert "admissible: " in done.stdout and "take apple" in done.stdout
    assert "won in 2 moves" in done.stdout


def test_reproduce_lists_the_protocol_the_shield_study_ours_and_the_long_runs(tmp_path, capsys):
    from taskdecomp.cli.experiment_commands import reproduction_configs

    paper = reproduction_configs((1, 2, 3), "paper")
    ours = reproduction_configs((1, 2, 3), "ours")
    long = reproduction_configs((1, 2, 3), "long")
    assert len(paper) == 18 and all(c.stop_when_solved == 50 and not c.navigation for c in paper)
    assert {c.reward_label for c in ours} == {"dense-nav-segment", "dense-nav-segment-opt1.1",
                                              "dense-nav-segment-optmean1.1",
                                              "dense-nav-segment-slr0.0001-opt1.1"}  # fmt: skip
    assert all(c.navigation and c.stop_when_solved == 50 and c.frames == 614_400 for c in ours)
    assert all(c.eval_interval == 5 for c in ours if c.stop_when_optimal == 1.1)
    assert {c.reward_label for c in long} == {"dense-segment", "dense-nav-segment",
                                              "dense-nav-subtask-ppo"}  # fmt: skip
    assert all(c.stop_when_solved == 0 for c in long)
    names = [c.run_name for c in reproduction_configs((1, 2, 3), "all")]
    # every run is its own (the long study's never-stopped runs differ from the stopped ones
    # in stop_when_solved, and goes to its own folder too)
    assert len(names) == 18 + 24 + 24 + 18 + 9 + 24 and len(set(names)) == len(names)
    temporal = reproduction_configs((1, 2, 3), "temporal")
    assert len(temporal) == 24 and all(c.spec and c.task is None for c in temporal)
    # a published run is found by its config, whatever its folder's name; not trained again
    from taskdecomp.train.config import TrainConfig

    published = tmp_path / "docs" / "logs" / "hard__dense-nav__seed2"
    published.mkdir(parents=True)
    (published / "summary.json").write_text("{}")
    (published / "config.json").write_text(json.dumps(next(
        c for c in ours if c.scene == "hard" and c.seed == 2 and c.reward_label == "dense-nav-segment"
    ).to_dict()))  # fmt: skip
    args = ["reproduce", "--only", "ours", "--seeds", "2", "--dry-run",
            "--runs-dir", str(tmp_path / "runs"), "--publish", str(tmp_path / "docs")]  # fmt: skip
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "1 runs already published" in out and "hard__dense-nav__seed2" not in out
    assert out.count("start") == 7  # the other ours of seed 2: medium, and the three stops
    args[2] = "long"
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "already published" not in out and out.count("start") == 6
    long_nav = TrainConfig(preset="paper", scene="hard", seed=2, navigation=True, frames=614_400,
                           planner="q-learning", algorithm="recurrent-ppo-segment")  # fmt: skip
    assert str(tmp_path / "runs" / "long" / long_nav.run_name) in out


def test_the_summary_says_which_policy_a_run_kept(capsys):
    from taskdecomp.cli.train_commands import print_summary

    greedy = {"success_rate": 1.0, "mean_length": 33.0, "length_over_optimum": 1.0}
    sampled = {"success_rate": 1.0, "mean_length": 40.0, "length_over_optimum": 1.21}
    summary = {"run": "r", "frames_to_solve": 2048, "frames": 4096, "seconds": 1.0,
               "evaluation": {"greedy": greedy, "sampled": sampled}}  # fmt: skip
    print_summary(summary)
    last = capsys.readouterr().out
    assert "greedy evaluation: success 1.00, mean length 33.0, length / optimum 1.00" in last
    assert "model.zip" not in last
    print_summary({**summary, "best": {"update": 120}, "kept": "best check"})
    kept = capsys.readouterr().out
    assert "the run's policy (model.zip) is its best greedy check, update 120" in kept
    assert kept.endswith(last.split("\n", 1)[1])  # the evaluation printed is model.zip's
    print_summary({**summary, "best": {"update": 10}, "kept": "last update"})
    assert "no greedy check succeeded from any start" in capsys.readouterr().out
