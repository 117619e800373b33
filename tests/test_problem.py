"""The resolved problem: built once per run, written as problem.json, read back."""

from __future__ import annotations

import json
import shutil

import pytest

from taskdecomp.problem import ProblemError, read_problem, resolve
from taskdecomp.train.config import TrainConfig


def test_a_problem_round_trips_through_its_json(tmp_path):
    problem = resolve(TrainConfig(preset="paper", scene="hard", reward="sparse"))
    assert [s.text for s in problem.subtasks][0] == "take key" and not problem.shield
    assert sorted(problem.optimum) == [0, 1, 2, 3] and all(problem.optimum.values())
    path = tmp_path / "problem.json"
    path.write_text(json.dumps(problem.to_dict()))
    again = read_problem(path)
    assert again.subtasks == problem.subtasks and again.optimum == problem.optimum
    assert again.task == problem.task and again.commands == problem.commands


def test_the_shield_decides_which_optimum_is_kept():
    # with the shield the sub-tasks' order binds; without it the goal alone counts (hard: the
    # plan puts the key on the table where dropping it would do, 33-35 against 29-31)
    shielded = resolve(
        TrainConfig(preset="paper", scene="hard", reward="dense", planner="q-learning")
    ).optimum
    free = resolve(
        TrainConfig(
            preset="paper", scene="hard", reward="dense", shield=False, planner="q-learning"
        )
    ).optimum
    assert all(free[d] < shielded[d] for d in shielded)


def test_a_problem_of_a_scene_changed_since_is_refused(tmp_path):
    scene = tmp_path / "house.yaml"
    shutil.copy(resolve(TrainConfig(preset="paper")).scene.source, scene)
    path = tmp_path / "problem.json"
    path.write_text(json.dumps(resolve(TrainConfig(preset="paper", scene=str(scene))).to_dict()))
    scene.write_text(scene.read_text() + "\n# edited\n")
    with pytest.raises(ProblemError, match="changed since this run"):
        read_problem(path)
    path.write_text("{}")
    with pytest.raises(ProblemError, match="field 'format' must be 'taskdecomp-problem/1'"):
        read_problem(path)


def test_the_plan_cache_is_keyed_by_the_planners_source(monkeypatch, tmp_path):
    import taskdecomp.planner.cache as cache
    from taskdecomp.scene import load_scene
    from taskdecomp.task import default_task

    monkeypatch.setenv("TASKDECOMP_CACHE", str(tmp_path))
    scene = load_scene("easy")
    task = default_task(scene)
    calls = []
    real = cache.make_plan
    monkeypatch.setattr(cache, "make_plan", lambda *a, **k: calls.append(1) or real(*a, **k))
    cache.cached_plan(scene, (task,))
    cache.cached_plan(scene, (task,))
    assert len(calls) == 1  # planned once, then read from the cache
    monkeypatch.setattr(cache, "source_digest", lambda *packages: "changed-code")
    cache.cached_plan(scene, (task,))
    assert len(calls) == 2  # changed planner or abstraction code plans again


def test_a_problem_verify_cannot_prove_in_budget_trains_anyway_unless_strict():
    config = TrainConfig(preset="paper", scene="medium", reward="sparse", verify_budget=10)
    problem = resolve(config)
    assert set(problem.optimum.values()) == {None} and len(problem.notes) == 4
    assert (
        "not proven within 10 states" in problem.notes[0] and "--strict-verify" in problem.notes[0]
    )
    with pytest.raises(ProblemError, match="not proven within 10 states"):
        resolve(
            TrainConfig(
                preset="paper",
                scene="medium",
                reward="sparse",
                verify_budget=10,
                strict_verify=True,
            )
        )
