"""The kind table: every layer asks a kind's flags, so a new kind is one row."""

from __future__ import annotations

from taskdecomp.scene import load_scene, parse_scene
from taskdecomp.scene.kinds import KINDS, Kind

DRAWER_SCENE = """
name: bedroom
map: |
  #####
  #@.C#
  #.T.#
  #####
rooms:
  bedroom: [1, 1]
objects:
  C: {name: drawer, kind: drawer}
  T: {name: desk, kind: support}
  book: {kind: movable, in: drawer}
task: {object: book, support: desk, room: bedroom}
"""


def test_the_bundled_kinds_keep_their_flags():
    assert list(KINDS) == ["movable", "key", "container", "support", "door"]
    assert [k for k, v in KINDS.items() if v.movable] == ["movable", "key"]
    assert {k: v.holds for k, v in KINDS.items() if v.holds} == {"container": "in", "support": "on"}
    scene = load_scene("hard")
    assert [o.name for o in scene.holders] == [
        o.name for o in scene.objects if o.kind in ("container", "support")
    ]
    assert [o.name for o in scene.keys] == ["key"] and [o.name for o in scene.door_objects] == [
        "door"
    ]


def test_a_new_kind_is_one_row_and_works_from_the_file_to_the_optimum(monkeypatch):
    from taskdecomp.planner import make_plan
    from taskdecomp.simulator import make_env
    from taskdecomp.task import default_task
    from taskdecomp.verify import SceneDFA, Solution, solve

    drawer = Kind("drawer", holds="in", opens=True, states=("open", "closed"), default_state="closed",
                  color="green", textworld_type="c", minigrid="taskdecomp.simulator.objects:make_container")  # fmt: skip
    monkeypatch.setitem(KINDS, "drawer", drawer)
    scene = parse_scene(DRAWER_SCENE)
    book = scene.object("book")
    assert scene.object("drawer").state == "closed" and book.relation == "in"
    task = default_task(scene)
    assert task.relation == "on"
    plan = make_plan(scene, [task])
    assert [s.text for s in plan.subtasks] == [
        "open drawer",
        "take book from drawer",
        "put book on desk",
    ]
    env = make_env(scene)
    env.reset(seed=0)
    assert env.unwrapped.objects["drawer"].color == "green"
    dfa = SceneDFA(scene, task)
    assert all(isinstance(solve(dfa, s, plan.subtasks), Solution) for s in dfa.start_states())
