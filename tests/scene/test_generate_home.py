"""The house generator: the grid layout as the published study recorded it, and the home
layout (``--layout home``): a hallway with rooms off both sides, furniture over several cells,
stacks, keys behind locks in a chain, a thing on the floor in a gap; homes that load, plan
and are carried out in the simulator."""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

import pytest

from taskdecomp.cli import main
from taskdecomp.scene import Scene, load_scene, parse_scene
from taskdecomp.scene.generate import GenerateError, generate_house
from taskdecomp.scene.structure import require_structure
from taskdecomp.scene.zones import zones_without_drop

STUDY = Path(__file__).parents[2] / "docs" / "results" / "houses" / "scenes"
#: the study's houses and the commands that made them (docs/results/houses/study.yaml,
#: three.yaml: taskdecomp generate --rooms R --movables 3 --locked 1 --seed 1 [--objectives J])
RECORDED = {"house2": (2, 1), "house4": (4, 1), "house4-two": (4, 2), "house8": (8, 1),
            "house8-two": (8, 2), "house8-three": (8, 3), "house16": (16, 1),
            "house16-two": (16, 2)}  # fmt: skip


@pytest.mark.parametrize("name", sorted(RECORDED))
def test_the_studys_houses_regenerate_byte_for_byte_from_their_commands(name):
    rooms, objectives = RECORDED[name]
    recorded = (STUDY / f"{name}.yaml").read_text()
    assert generate_house(rooms, 3, 1, 1, objectives) == recorded
    assert generate_house(rooms, 3, 1, 1, objectives, layout="grid") == recorded


def home(rooms: int, movables: int = 3, locked: int = 1, seed: int = 1, objectives: int = 1):
    return parse_scene(generate_house(rooms, movables, locked, seed, objectives, layout="home"))


def _stacks(scene: Scene) -> Counter:
    return Counter(o.holder for o in scene.objects if o.is_movable and o.holder)


def _hallway_sides(scene: Scene) -> Counter:
    return Counter(d.sides[d.rooms.index("hallway")] for d in scene.doors if "hallway" in d.rooms)


SIZES = [(rooms, seed) for rooms in (2, 3, 4, 5, 6, 8, 11, 14, 16, 20, 24, 32)
         for seed in (1, 2, 3, 7)]  # fmt: skip


@pytest.mark.parametrize("rooms, seed", SIZES)
def test_a_home_loads_with_a_hallway_furniture_over_cells_stacks_and_a_thing_in_a_gap(rooms, seed):
    locked = min(2, rooms - 2)
    scene = home(rooms, movables=4, locked=locked, seed=seed, objectives=2 if rooms > 2 else 1)
    require_structure(scene)  # no room cut in two, no door blocked
    assert len(scene.rooms) == rooms and scene.room_of(scene.agent_cell) == "hallway"
    assert sum(d.state == "locked" for d in scene.door_objects) == locked
    sides = _hallway_sides(scene)
    if rooms >= 4:  # a corridor with several doors on a side, cut into zones
        assert max(sides.values()) >= 2 and sides["north"] and sides["south"]
        assert len([z for z in scene.zones if z.room == "hallway"]) >= 2
    assert any(len(o.covers) > 1 for o in scene.holders)  # a sofa, a bed, a counter
    assert any(len(o.covers) == 4 for o in scene.holders) or rooms < 4  # a bed 2x2
    assert max(_stacks(scene).values()) >= 2  # things stacked on a holder
    floor = [o for o in scene.objects if o.is_movable and o.holder is None]
    assert len(floor) == 1  # the thing in the gap, between two pieces of furniture
    (x, y), room = floor[0].cell, scene.room_of(floor[0].cell)
    furniture = {c for o in scene.holders for c in o.covers}
    assert {(x - 1, y), (x + 1, y)} <= furniture
    assert scene.room(room).cells and len([d for d in scene.doors if room in d.rooms]) == 1
    # every room but the hallway has somewhere to set a thing down
    assert {z.room for z in scene.zones if z.name in zones_without_drop(scene)} <= {"hallway"}


@pytest.mark.parametrize("rooms", [3, 4, 5])
def test_a_home_whose_every_thing_is_an_objective_has_each_on_a_holder(rooms):
    # the last thing used to go into the gap whether or not the task named it (a KeyError)
    scene = home(rooms, movables=3, objectives=3)
    require_structure(scene)
    assert len(scene.objectives) == 3
    assert all(scene.object(task["object"]).holder for task in scene.objectives)


@pytest.mark.parametrize("rooms", [14, 40, 64])
def test_large_homes_load_with_many_rooms_off_one_hallway(rooms):
    scene = home(rooms, movables=16, locked=6, seed=rooms, objectives=3)
    assert len(scene.rooms) == rooms and max(_hallway_sides(scene).values()) >= rooms // 4
    assert 2 <= max(_stacks(scene).values()) <= 3


def test_the_same_seed_gives_the_same_home_and_another_seed_another():
    text = generate_house(8, 4, 2, 5, 2, layout="home")
    assert text == generate_house(8, 4, 2, 5, 2, layout="home")
    assert text != generate_house(8, 4, 2, 6, 2, layout="home")
    assert text != generate_house(8, 4, 2, 5, 2)  # the grid layout is another house


def _opened_by(scene: Scene, keys: set[str]) -> set[str]:
    """The rooms the agent reaches from the hallway with these keys."""
    colors = {scene.object(k).color for k in keys}
    state = {o.name: (o.state, o.color) for o in scene.door_objects}
    reached, frontier = {"hallway"}, ["hallway"]
    while frontier:
        here = frontier.pop()
        for door in scene.doors:
            lock, color = state[door.name]
            if here in door.rooms and (lock != "locked" or color in colors):
                other = door.rooms[1 - door.rooms.index(here)]
                if other not in reached:
                    reached.add(other)
                    frontier.append(other)
    return reached


@pytest.mark.parametrize("seed", range(1, 9))
def test_keys_lie_in_containers_each_behind_the_lock_before_it(seed):
    scene = home(14, movables=3, locked=3, seed=seed)
    keys = sorted(scene.keys, key=lambda k: ("red", "green", "blue").index(k.color))
    assert len(keys) == 3
    held: set[str] = set()
    for number, key in enumerate(keys):
        assert scene.object(key.holder or "").kind == "container"
        room = scene.room_of(key.cell)
        assert room in _opened_by(scene, held)  # the keys before it lead there
        if number:  # a chain: the key lies behind the lock before it
            assert room not in _opened_by(scene, held - {keys[number - 1].name})
        held.add(key.name)
    assert len(_opened_by(scene, held)) == 14
    # the first objective's place lies behind the last lock: its plan needs the whole chain
    assert scene.objectives[0]["room"] not in _opened_by(scene, held - {keys[-1].name})


def test_the_goal_thing_is_sometimes_under_a_distractor():
    under = 0
    for seed in range(1, 21):
        scene = home(8, movables=5, locked=1, seed=seed)
        goal = scene.objectives[0]["object"]
        stack = [o.name for o in scene.objects if o.holder == scene.object(goal).holder]
        under += stack.index(goal) < len(stack) - 1
    assert 0 < under < 20


@pytest.mark.parametrize(
    "args, says",
    [
        ((2, 3, 1, 1, 1), "locked must be 0 to 0 for a home of 2 room(s)"),
        ((4, 3, 3, 1, 1), "locked must be 0 to 2 for a home of 4 room(s)"),
        ((2, 16, 0, 1, 1), "no place left for"),
    ],
)
def test_a_home_the_arguments_do_not_allow_says_why(args, says):
    with pytest.raises(GenerateError, match=re.escape(says)):
        generate_house(*args, layout="home")
    with pytest.raises(GenerateError, match="layout must be one of grid, home"):
        generate_house(2, layout="house")


def test_generate_writes_a_home_that_loads(tmp_path, capsys):
    path = tmp_path / "home.yaml"
    assert main(["generate", "--layout", "home", "--rooms", "6", "--movables", "4",
                 "--locked", "2", "--seed", "3", "--out", str(path)]) == 0  # fmt: skip
    assert path.read_text() == generate_house(6, 4, 2, 3, 1, layout="home")
    assert len(load_scene(path).rooms) == 6 and "wrote" in capsys.readouterr().out
    with pytest.raises(SystemExit) as refused:
        main(["generate", "--layout", "flat", "--out", str(tmp_path / "x.yaml")])
    assert refused.value.code == 2 and "invalid choice: 'flat'" in capsys.readouterr().err
    assert main(["generate", "--layout", "home", "--rooms", "2", "--locked", "1",
                 "--out", str(tmp_path / "y.yaml")]) == 2  # fmt: skip
    assert "locked must be 0 to 0" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["generate", "--help"])
    assert "--layout {grid,home}" in capsys.readouterr().out


def _plans(scene: Scene):
    from taskdecomp.planner import make_plan
    from taskdecomp.task import make_task

    return make_plan(scene, [make_task(scene, **o) for o in scene.objectives])


def test_a_small_home_plans_the_thing_in_the_gap_moved_aside():
    plan = _plans(home(3, movables=2, locked=0, seed=2))
    floor = next(o.name for o in plan.scene.objects if o.is_movable and o.holder is None)
    assert f"take {floor}" in plan.commands and any(floor in note for note in plan.repairs)


PLANNED = [(2, 3, 0, seed, 1) for seed in (1, 2)]
PLANNED += [(rooms, 3, min(2, rooms - 2), seed, 1) for rooms in (3, 4, 5, 6, 8)
            for seed in (1, 2, 3, 4)]  # fmt: skip
PLANNED += [(rooms, 5, 2, seed, 2) for rooms in (4, 6, 8) for seed in (1, 2, 3)]


@pytest.mark.slow
@pytest.mark.parametrize("rooms, movables, locked, seed, objectives", PLANNED)
def test_small_homes_plan_and_the_plan_is_carried_out(rooms, movables, locked, seed, objectives):
    # make_plan carries the plan out in the simulator from every start direction and
    # raises CarryOutError if the robot cannot
    plan = _plans(home(rooms, movables, locked, seed, objectives))
    assert plan.commands and plan.repairs  # the thing in the gap taken and set down aside


@pytest.mark.slow
def test_a_small_home_passes_verify():
    from taskdecomp.task import make_task
    from taskdecomp.verify import verify

    scene = home(3, movables=2, locked=0, seed=2)
    plan = _plans(scene)
    report = verify(scene, make_task(scene, **scene.objectives[0]), plan.subtasks, plan.commands)
    assert report.passed, [c.line() for c in report.checks if not c.passed]


def test_a_home_of_one_room_is_a_studio():
    scene = home(1, movables=2, locked=0)
    assert [r.name for r in scene.rooms] == ["living room"] and not scene.doors
    assert len(scene.holders) == 2 and scene.objectives
