"""A home kept in the cache: the GroundedGame of a quest on it is the TextWorld game's (the
same facts in order, actions, start, goal, pruning and plan), it is made without loading
TextWorld, and a damaged or foreign entry is built again."""

from __future__ import annotations

import pickle
import subprocess
import sys
from pathlib import Path

import pytest

from taskdecomp.abstraction.game import build_game
from taskdecomp.planner.grounded import GroundedGame, optimal_plan
from taskdecomp.planner.homes import KeptGame, home_key, quest_game
from taskdecomp.scene import bundled_scenes, load_scene, parse_scene
from taskdecomp.scene.home import generate_home
from taskdecomp.task import default_tasks, make_task

HOMES = sorted((Path(__file__).parents[1] / "data" / "homes").glob("*.yaml"))


def _scenes():
    for scene in [*map(load_scene, bundled_scenes()), *map(load_scene, HOMES)]:
        if scene.task is not None:
            yield scene
    for seed in range(2):  # stacks, things in the way, keys in containers
        yield parse_scene(generate_home(rooms=5, movables=4, locked=1, seed=seed, objectives=2))


def _seen(grounded: GroundedGame) -> tuple:
    """Everything the search reads of a GroundedGame, by the facts' printed names."""
    return (
        [str(f) for f in grounded.facts],
        [(a.command, a.pre, a.delete, a.add, a.room) for a in grounded.actions],
        sorted(a.command for a in grounded.pruned),
        grounded.start,
        grounded.goal,
        grounded.goal_any,
        [str(f) for f in grounded.start_facts],
    )


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """An empty folder of kept homes (the session's cache keeps TextWorld's logic)."""
    from taskdecomp.planner import homes

    monkeypatch.setattr(homes, "cache_root", lambda: tmp_path)
    return tmp_path


def _same_game_and_plan(scene) -> None:
    tasks = default_tasks(scene)
    built = quest_game(scene, tasks)  # from TextWorld; the home kept
    kept = quest_game(scene, tasks)  # from the kept home
    assert not isinstance(built.text_game, KeptGame), scene.label
    assert isinstance(kept.text_game, KeptGame), scene.label
    assert _seen(kept) == _seen(built), scene.label
    a, b = optimal_plan(built), optimal_plan(kept)
    assert (a.plan, a.states_explored) == (b.plan, b.states_explored), scene.label
    assert b.plan is not None, scene.label


def test_a_kept_home_gives_the_textworld_games_grounding_and_plan(cache):
    _same_game_and_plan(load_scene("medium"))
    _same_game_and_plan(load_scene(Path(__file__).parents[1] / "data" / "homes" / "flat.yaml"))


@pytest.mark.slow
def test_every_kept_home_gives_the_textworld_games_grounding_and_plan(cache):
    checked = 0
    for scene in _scenes():
        _same_game_and_plan(scene)
        checked += 1
    assert checked >= 8


def test_another_command_on_a_kept_home_is_the_textworld_games_too(cache):
    scene = load_scene(HOMES[0])
    quest_game(scene, default_tasks(scene))  # keeps the home
    things = [o for o in scene.objects if o.is_movable]
    holders = [h for h in scene.holders if h.name != things[0].holder]
    for holder in holders[:4]:
        room = scene.room_of(holder.cell) or ""
        tasks = [make_task(scene, object=things[0].name, support=holder.name, room=room)]
        kept = quest_game(scene, tasks)
        assert isinstance(kept.text_game, KeptGame)
        assert _seen(kept) == _seen(GroundedGame(build_game(scene, tasks))), holder.name


def test_a_task_with_no_plan_says_why_as_the_textworld_game_does(cache):
    # the key locked in the room its door opens
    scene = load_scene(Path(__file__).parents[1] / "data" / "key_locked_in_kitchen.yaml")
    task = make_task(scene, "apple", "table", "living room")
    quest_game(scene, [task])
    kept, built = quest_game(scene, [task]), GroundedGame(build_game(scene, [task]))
    assert isinstance(kept.text_game, KeptGame)
    found, expected = optimal_plan(kept), optimal_plan(built)
    assert found.plan is None and "door 'door' is never unlocked" in found.reason
    assert found.reason == expected.reason


def test_the_key_is_the_world_not_the_tasks_nor_the_name(cache):
    scene = load_scene("medium")
    from dataclasses import replace

    assert home_key(scene) == home_key(replace(scene, name="other", task=None, objectives=()))
    moved = replace(scene, agent_cell=next(c for c in sorted(scene.rooms[0].cells)
                                           if c != scene.agent_cell))  # fmt: skip
    assert home_key(moved) != home_key(scene)


@pytest.mark.parametrize("damage", [b"not a pickle", pickle.dumps({"facts": []})])
def test_a_damaged_kept_home_is_built_again(cache, damage):
    from taskdecomp.cachefile import write_entry

    scene = load_scene("medium")
    tasks = default_tasks(scene)
    quest_game(scene, tasks)
    (entry,) = sorted((cache / "homes").glob("*.pickle"))
    write_entry(entry, entry.stem, damage)
    again = quest_game(scene, tasks)
    assert not isinstance(again.text_game, KeptGame)  # refused, built from TextWorld
    assert isinstance(quest_game(scene, tasks).text_game, KeptGame)  # and kept again
    assert optimal_plan(again).plan == optimal_plan(quest_game(scene, tasks)).plan


@pytest.mark.slow
def test_a_new_command_on_a_kept_home_plans_without_loading_textworld(game_cache):
    code = (
        "import sys\n"
        "from taskdecomp.planner import make_plan\n"
        "from taskdecomp.scene import load_scene\n"
        "from taskdecomp.task import default_tasks, make_task\n"
        "scene = load_scene(sys.argv[1])\n"
        "tasks = default_tasks(scene)\n"
        "if sys.argv[2] == 'another':\n"
        "    thing = next(o for o in scene.objects if o.is_movable)\n"
        "    holder = next(h for h in scene.holders if h.name != thing.holder)\n"
        "    tasks = [make_task(scene, thing.name, holder.name, scene.room_of(holder.cell))]\n"
        "plan = make_plan(scene, tasks)\n"
        "print(len(plan.commands), 'textworld' in sys.modules)\n"
    )
    env = {"TASKDECOMP_CACHE": str(game_cache), "PATH": "/usr/bin:/bin"}
    env["PYTHONPATH"] = str(Path(__file__).parents[2] / "src")
    home = str(Path(__file__).parents[1] / "data" / "homes" / "flat.yaml")
    (game_cache / "homes" / f"{home_key(load_scene(home))}.pickle").unlink(missing_ok=True)
    runs = [
        subprocess.run([sys.executable, "-c", code, home, which], capture_output=True,
                       text=True, check=True, env=env).stdout.split()
        for which in ("default", "another")
    ]  # fmt: skip
    assert runs[0][1] == "True"  # the home built from TextWorld and kept
    assert runs[1][1] == "False" and int(runs[1][0]) > 0


def test_the_verbs_no_planner_takes_are_never_grounded():
    from taskdecomp.planner.grounded import SKIPPED_VERBS
    from taskdecomp.planner.model import EXCLUDED_VERBS

    assert set(EXCLUDED_VERBS) <= SKIPPED_VERBS
