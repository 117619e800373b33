"""What a user waits for: ``plan`` keeps its plan in the plan cache and reads it back with
checks; the command line and ``import taskdecomp`` load TextWorld and Gymnasium only where
they are needed."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from taskdecomp.cli import main


def _python(code: str, cache) -> str:
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env={**os.environ, "TASKDECOMP_CACHE": str(cache)})  # fmt: skip
    assert done.returncode == 0, done.stderr
    return done.stdout


LOADED = (
    "import sys; print(sorted(m for m in ('textworld', 'gymnasium', 'torch') if m in sys.modules))"
)


def test_help_and_import_load_neither_textworld_nor_gymnasium(tmp_path):
    code = "from taskdecomp.cli import build_parser; build_parser().format_help(); " + LOADED
    assert _python(code, tmp_path).split("\n")[-2] == "[]"


def test_the_ids_are_registered_once_gymnasium_loads(tmp_path):
    for first in ("import taskdecomp", "import taskdecomp.reward", "import gymnasium, taskdecomp"):
        code = (f"{first}; import gymnasium as gym; "
                "print('taskdecomp/Medium-Dense-v0' in gym.registry, "
                "'taskdecomp/SceneReward-v0' in gym.registry)")  # fmt: skip
        assert _python(code, tmp_path).strip() == "True True", first


def test_a_second_plan_is_read_from_the_cache_and_loads_no_textworld(tmp_path):
    code = "from taskdecomp.cli import main; main(['plan', 'hard']); " + LOADED
    first, second = _python(code, tmp_path), _python(code, tmp_path)
    assert first.split("\n")[-2] != "[]"  # planned: the game built
    assert second.split("\n")[-2] == "[]"  # read back: nothing heavy loaded
    assert "read from the plan cache" in second and "read from the plan cache" not in first
    strip = [line for line in first.splitlines()[:-1] if not line.startswith("time:")]
    assert [line for line in second.splitlines()[:-1] if not line.startswith("time:")] == strip


def _entry(cache):
    (path,) = (cache / "plans").iterdir()
    return path


def _payload(path):
    """An entry's JSON (after its header line: format, key, digest)."""
    return json.loads(path.read_bytes().split(b"\n", 1)[1])


@pytest.mark.parametrize(
    "damage",
    [
        "not json {",
        "[1, 2]",
        json.dumps({"format": "taskdecomp-plan/1"}),
        "subtasks-naming-a-missing-thing",
        "plan-not-a-list",
        "no-optimal",
        "another-scenes-plan",
        "header-only",
        "cut-in-half",
        "body-changed",
        b"\xff\xfe",
    ],
)
def test_a_damaged_entry_is_planned_again_and_replaced(damage, tmp_path, monkeypatch, capsys):
    from taskdecomp.cachefile import write_entry

    monkeypatch.setenv("TASKDECOMP_CACHE", str(tmp_path))
    assert main(["plan", "medium", "--json", str(tmp_path / "a.json")]) == 0
    path = _entry(tmp_path)
    good, raw = _payload(path), path.read_bytes()

    def forged(data: dict) -> None:  # a whole entry of this key (header and digest right)
        write_entry(path, path.stem, json.dumps(data).encode())

    if damage == "subtasks-naming-a-missing-thing":
        forged({**good, "subtasks": [{"verb": "take", "object": "piano"}]})
    elif damage == "plan-not-a-list":
        forged({**good, "plan": "go east"})
    elif damage == "no-optimal":  # a KeyError in the trainer's resolve before
        forged({key: value for key, value in good.items() if key != "optimal"})
    elif damage == "another-scenes-plan":
        forged({**good, "scene": "easy"})
    elif damage == "header-only":
        path.write_bytes(raw.split(b"\n", 1)[0] + b"\n")
    elif damage == "cut-in-half":
        path.write_bytes(raw[: len(raw) // 2])
    elif damage == "body-changed":
        path.write_bytes(raw.replace(b"open fridge", b"open drawer", 1))
    elif isinstance(damage, bytes):
        path.write_bytes(damage)
    else:
        path.write_text(damage)
    capsys.readouterr()
    assert main(["plan", "medium", "--json", str(tmp_path / "b.json")]) == 0
    out = capsys.readouterr().out
    assert "read from the plan cache" not in out and "plan from optimal search: 6 commands" in out
    assert _payload(path) == json.loads((tmp_path / "b.json").read_text())
    assert main(["plan", "medium"]) == 0
    assert "read from the plan cache" in capsys.readouterr().out


def test_another_scenes_valid_entry_under_this_key_is_planned_again(tmp_path, monkeypatch):
    from taskdecomp.planner.cache import cached_plan
    from taskdecomp.scene import load_scene
    from taskdecomp.task import default_task

    monkeypatch.setenv("TASKDECOMP_CACHE", str(tmp_path))
    medium, easy = load_scene("medium"), load_scene("easy")
    cached_plan(medium, (default_task(medium),))
    cached_plan(easy, (default_task(easy),))
    plans = sorted((tmp_path / "plans").iterdir())
    (medium_entry,) = [p for p in plans if p.name.startswith("medium-")]
    (easy_entry,) = [p for p in plans if p.name.startswith("easy-")]
    medium_entry.write_bytes(easy_entry.read_bytes())  # easy's whole entry, under medium's key
    data = cached_plan(medium, (default_task(medium),))
    assert data["scene"] == "medium" and data["plan"][0] == "open door"
    assert _payload(medium_entry)["scene"] == "medium"


def test_the_cached_plan_is_the_plan_and_a_smaller_budget_plans_again(tmp_path, monkeypatch):
    from taskdecomp.planner import SearchBudgetError, make_plan
    from taskdecomp.planner.cache import optimal_plan_cached
    from taskdecomp.scene import load_scene
    from taskdecomp.task import default_task

    monkeypatch.setenv("TASKDECOMP_CACHE", str(tmp_path))
    scene = load_scene("hard")
    tasks = (default_task(scene),)
    made, cached = optimal_plan_cached(scene, tasks)
    read, again = optimal_plan_cached(scene, tasks)
    assert (cached, again) == (False, True)
    assert read.to_dict() == made.to_dict()
    assert read.commands == make_plan(scene, tasks).commands
    other, hit = optimal_plan_cached(scene, tasks, seed=7)  # its JSON records the seed
    assert not hit and other.to_dict()["q_learning"]["seed"] == 7
    with pytest.raises(SearchBudgetError):
        optimal_plan_cached(scene, tasks, budget=2)
