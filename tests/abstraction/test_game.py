"""The TextWorld game built from a scene: compiled for real, played by TextWorld's envs."""

from __future__ import annotations

import os
import pickle
import subprocess
import sys

import pytest
import textworld

from taskdecomp.abstraction.game import build_game, compile_game
from taskdecomp.planner import TextWorldModel, make_plan
from taskdecomp.scene import load_scene, parse_scene
from taskdecomp.task import default_task

SCENES = ["easy", "medium", "hard"]
INFOS = textworld.EnvInfos(admissible_commands=True, facts=True, won=True)


def compiled(name: str):
    scene = load_scene(name)
    return compile_game(scene, [default_task(scene)])


@pytest.mark.slow
@pytest.mark.parametrize("name", SCENES)
def test_the_plan_wins_the_compiled_inform7_game(name):
    game = compiled(name)
    plan = make_plan(game.scene, game.tasks)
    env = textworld.start(str(game.z8_path), request_infos=INFOS)
    state = env.reset()
    for command in plan.commands:
        assert not state["won"]
        state, _, _ = env.step(command)
    assert state["won"]
    env.close()


@pytest.mark.parametrize("name", SCENES)
def test_logic_env_compiled_game_and_model_agree(name):
    """TextWorld's logic-only env (.json), the Inform7 game (.z8) and the planner's model give
    the same admissible commands, facts and won flag along the plan."""
    game = compiled(name)
    model = TextWorldModel(game)
    plan = make_plan(game.scene, game.tasks, learn=False)
    envs = [textworld.start(str(p), request_infos=INFOS) for p in (game.json_path, game.z8_path)]
    states = [env.reset() for env in envs]
    facts = model.start
    for command in (*plan.commands, None):
        ours = sorted(t.command for t in model.transitions(facts))
        for state in states:
            admissible = [
                c
                for c in state["admissible_commands"]
                if c.split()[0] not in ("look", "inventory", "examine", "lock")
            ]
            assert admissible == ours
            assert named(state["facts"]) == model.named_facts(facts)
            assert state["won"] == model.is_goal(facts)
        if command is None:
            break
        states = [env.step(command)[0] for env in envs]
        facts = model.step(facts, command)
    assert all(state["won"] for state in states)


def named(facts):
    """TextWorld's human-readable facts (names as arguments) as tuples."""
    return frozenset((f.name, *(v.name for v in f.arguments)) for f in facts)


def start_facts(name: str):
    scene = load_scene(name)
    model = TextWorldModel(build_game(scene, [default_task(scene)]))
    return model.named_facts(model.start)


def test_exits_take_their_direction_from_the_geometry():
    facts = start_facts("medium")
    assert ("east_of", "kitchen", "living room") in facts
    assert ("west_of", "living room", "kitchen") in facts
    assert {("closed", "door"), ("in", "apple", "fridge"), ("at", "P", "living room")} <= facts


def test_a_locked_door_is_matched_to_its_key():
    assert {("locked", "door"), ("match", "key", "door")} <= start_facts("hard")


def test_one_hand_the_model_never_takes_a_second_object():
    scene = load_scene("hard")
    model = TextWorldModel(build_game(scene, [default_task(scene)]))
    facts = model.start
    for command in ("take key", "unlock door with key", "open door", "go east", "open fridge"):
        facts = model.step(facts, command)
    commands = [t.command for t in model.transitions(facts)]
    assert "take apple from fridge" not in commands
    assert "drop key" in commands and "insert key into fridge" in commands
    facts = model.step(facts, "drop key")
    assert "take apple from fridge" in [t.command for t in model.transitions(facts)]


def test_one_hand_the_compiled_game_refuses_a_second_object():
    game = compiled("hard")
    env = textworld.start(str(game.z8_path), request_infos=INFOS)
    env.reset()
    for command in ("take key", "unlock door with key", "open door", "go east", "open fridge"):
        env.step(command)
    state, _, _ = env.step("take apple from fridge")
    assert "carrying too many things" in state.feedback
    assert ("in", "apple", "fridge") in named(state["facts"])


def test_hard_plan_puts_the_key_down_before_taking_the_apple():
    scene = load_scene("hard")
    plan = make_plan(scene, [default_task(scene)])
    commands = list(plan.commands)
    releases = [
        i
        for i, c in enumerate(commands)
        if c.split()[:2] in (["drop", "key"], ["put", "key"], ["insert", "key"])
    ]
    assert releases and releases[0] < commands.index("take apple from fridge")


def test_compiled_game_is_cached_by_content(tmp_path):
    scene = load_scene("easy")
    first = compile_game(scene, [default_task(scene)], folder=tmp_path)
    stamp = os.stat(first.z8_path).st_mtime_ns
    again = compile_game(scene, [default_task(scene)], folder=tmp_path)
    assert again.z8_path == first.z8_path and os.stat(again.z8_path).st_mtime_ns == stamp
    moved = parse_scene(scene.source.read_text().replace("#@.A#", "#.@A#"), source=scene.source)
    assert compile_game(moved, [default_task(moved)], folder=tmp_path).z8_path != first.z8_path


TWO_DOORS_ONE_SIDE = """\
map: |
  #######
  #@.#..#
  #..a..#
  #..####
  #..b..#
  #.T####
  #######
rooms: {hall: [1, 1], kitchen: [4, 1], pantry: [4, 4]}
objects:
  T: {name: table, kind: support}
  a: {name: door a, kind: door}
  b: {name: door b, kind: door}
  apple: {kind: movable, on: table}
"""


TWO_DOORS_SAME_ROOMS = """\
map: |
  #######
  #@.a..#
  #..#..#
  #..##b#
  #.....#
  #.T...#
  #######
rooms: {hall: [1, 1], kitchen: [4, 1]}
objects:
  T: {name: table, kind: support}
  a: {name: door a, kind: door}
  b: {name: door b, kind: door}
  apple: {kind: movable, on: table}
"""


def test_two_exits_on_one_side_cut_the_room_into_zones_the_game_joins_by_a_passage():
    scene = parse_scene(TWO_DOORS_ONE_SIDE)
    hall = [z for z in scene.zones if z.room == "hall"]
    assert len(hall) == 2 and {z.name for z in hall} == {"hall by the door a", "hall by the door b"}
    game = build_game(scene, []).game
    names = {info.name for info in game.infos.values()}
    assert {"hall by the door a", "hall by the door b", "kitchen", "pantry"} <= names


def test_two_doors_between_the_same_rooms_lead_to_two_zones_of_one_of_them():
    scene = parse_scene(TWO_DOORS_SAME_ROOMS)
    pairs = [frozenset(e.zones) for e in scene.exits if e.door]
    assert len(pairs) == 2 and len(set(pairs)) == 2
    assert build_game(scene, []).game.infos


def test_the_parsed_text_grammar_is_kept_in_the_cache_and_read_back(tmp_path, monkeypatch):
    from textworld.generator import text_grammar
    from textworld.textgen import TextGrammar

    monkeypatch.setenv("TASKDECOMP_CACHE", str(tmp_path))
    monkeypatch.setattr(text_grammar.Grammar, "_cache", {})
    scene = load_scene("medium")
    build_game(scene, [default_task(scene)])
    (kept,) = (tmp_path / "grammar").glob("text-grammar-*.pickle")
    # a new process: nothing parsed yet, and parsing is not needed
    monkeypatch.setattr(text_grammar.Grammar, "_cache", {})

    def no_parsing(*args, **kwargs):
        raise AssertionError("the grammar was parsed again")

    with monkeypatch.context() as inside:
        inside.setattr(TextGrammar, "parse", no_parsing)
        assert build_game(scene, [default_task(scene)]).game.infos
    # a damaged entry is parsed again
    kept.write_bytes(b"not a pickle")
    monkeypatch.setattr(text_grammar.Grammar, "_cache", {})
    assert build_game(scene, [default_task(scene)]).game.infos


def test_the_parsed_knowledge_base_is_kept_in_the_cache_and_a_damaged_one_parsed_again(
    tmp_path, monkeypatch
):
    from textworld.generator.data import KnowledgeBase

    from taskdecomp.abstraction import knowledge

    monkeypatch.setenv("TASKDECOMP_CACHE", str(tmp_path))
    knowledge.knowledge_base.cache_clear()
    first = knowledge.knowledge_base()
    (kept,) = (tmp_path / "logic").glob("kb2-*.pickle")
    knowledge.knowledge_base.cache_clear()

    def no_parsing(*args, **kwargs):
        raise AssertionError("the knowledge base was parsed again")

    with monkeypatch.context() as inside:
        inside.setattr(KnowledgeBase, "load", no_parsing)
        again = knowledge.knowledge_base()
    assert set(again.rules) == set(first.rules)
    for damage in (b"not a pickle", pickle.dumps({"rules": "wrong"})):
        kept.write_bytes(damage)
        knowledge.knowledge_base.cache_clear()
        assert set(knowledge.knowledge_base().rules) == set(first.rules)
    knowledge.knowledge_base.cache_clear()


@pytest.mark.slow
def test_the_inform7_compiler_writes_nothing_in_the_users_home(tmp_path, monkeypatch):
    home = tmp_path / "home"
    home.mkdir()
    monkeypatch.setenv("HOME", str(home))
    scene = load_scene("easy")
    game = compile_game(scene, [default_task(scene)], folder=tmp_path / "games")
    assert game.z8_path.is_file() and list(home.iterdir()) == []
    # the game's two files and the manifest the checked cache writes last
    manifest = game.json_path.with_suffix(".sha256").name
    assert sorted(p.name for p in (tmp_path / "games").iterdir()) == sorted(
        [game.json_path.name, game.z8_path.name, manifest]
    )


def test_the_kept_knowledge_base_works_in_a_process_of_another_hash_seed(tmp_path):
    """TextWorld's Signature and Proposition keep their hash, a string's, seeded per process:
    the base kept by one process must find its predicates in the next (else the Inform7
    source of every game has empty conditions, and `plan` then `play` failed to compile)."""
    script = (
        "import sys\n"
        "from taskdecomp.abstraction.knowledge import knowledge_base\n"
        "from textworld.logic import Signature\n"
        "kb = knowledge_base()\n"
        "found = [Signature(s.name, s.types) in kb.inform7_predicates for s in kb.inform7_predicates]\n"
        "print(len(found), all(found))\n"
    )
    env = {**os.environ, "TASKDECOMP_CACHE": str(tmp_path)}
    outputs = []
    for seed in ("1", "2"):  # the first writes the kept base, the second reads it
        done = subprocess.run([sys.executable, "-c", script], env={**env, "PYTHONHASHSEED": seed},
                              capture_output=True, text=True)  # fmt: skip
        assert done.returncode == 0, done.stderr
        outputs.append(done.stdout.split())
    assert list((tmp_path / "logic").glob("kb2-*.pickle"))
    assert outputs[0] == outputs[1] and outputs[1][1] == "True" and int(outputs[1][0]) > 10


def _scenes_with_tasks():
    from pathlib import Path

    from taskdecomp.scene import bundled_scenes
    from taskdecomp.scene.home import generate_home

    homes = sorted((Path(__file__).parents[1] / "data" / "homes").glob("*.yaml"))
    for scene in [*map(load_scene, bundled_scenes()), *map(load_scene, homes)]:
        if scene.task is not None:
            yield scene
    for seed in range(3):  # stacks, things in the way, keys in containers
        yield parse_scene(generate_home(rooms=6, movables=5, locked=1, seed=seed, objectives=2))


def test_the_game_holds_textworlds_constraints_it_is_built_without_checking():
    # build_game skips TextWorld's check of its constraints (a tenth of a plan's time): the
    # facts it writes from a loaded scene hold them by construction
    from taskdecomp.task import default_tasks

    checked = 0
    for scene in _scenes_with_tasks():
        assert build_game(scene, default_tasks(scene)).maker.validate(), scene.label
        checked += 1
    assert checked >= 10
