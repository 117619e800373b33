"""Homes as people draw them: hallways with several doors on a side, two doors between two
rooms, furniture over several cells; and the bad maps of these kinds, each named."""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from taskdecomp.scene import SceneError, SceneMapError, load_scene, parse_scene
from taskdecomp.simulator.env import HomeActions, SceneEnv
from taskdecomp.simulator.objects import Holder

HOMES = Path(__file__).parents[1] / "data" / "homes"


def _exits_by_side(scene):
    taken: dict[tuple[str, str], int] = {}
    for link in scene.exits:
        for zone, side in zip(link.zones, link.sides, strict=True):
            taken[zone, side] = taken.get((zone, side), 0) + 1
    return taken


def _assert_expressible(scene):
    """What TextWorld needs: one exit per side of each place, two places linked once, and
    every cell of a room in exactly one zone of it."""
    assert all(count == 1 for count in _exits_by_side(scene).values())
    pairs = [frozenset(link.zones) for link in scene.exits]
    assert len(pairs) == len(set(pairs))
    for room in scene.rooms:
        parts = [z.cells for z in scene.zones if z.room == room.name]
        assert frozenset().union(*parts) == room.cells
        assert sum(len(p) for p in parts) == len(room.cells)


def test_a_hallway_with_four_doors_on_one_side_is_cut_into_zones_named_by_their_doors():
    scene = load_scene(HOMES / "apartment.yaml")
    hallway = [z.name for z in scene.zones if z.room == "hallway"]
    assert hallway == [
        "hallway by the bedroom door",
        "hallway by the guest room door",
        "hallway by the bathroom door",
        "hallway by the study door",
    ]
    _assert_expressible(scene)
    # each zone of the hallway has its one door north; the living room's door is in the first
    doors = {e.door: e.zones for e in scene.exits if e.door}
    assert doors["living room door"] == ("hallway by the bedroom door", "living room")


def test_a_room_with_one_door_a_side_stays_one_zone_of_its_own_name():
    for name in ("easy", "medium", "hard"):
        scene = load_scene(name)
        assert [z.name for z in scene.zones] == [r.name for r in scene.rooms]
        assert [(e.zones, e.sides, e.door) for e in scene.exits] == [
            (d.rooms, d.sides, d.name) for d in scene.doors
        ]


def test_furniture_drawn_over_several_cells_is_one_piece_on_each_of_its_cells():
    scene = load_scene(HOMES / "apartment.yaml")
    sofa = scene.object("sofa")
    assert sofa.covers == ((2, 7), (3, 7)) and sofa.cell == (2, 7)
    env = SceneEnv(scene, "put the book on the bed")
    env.reset(seed=0)
    assert env.grid.get(2, 7) is env.grid.get(3, 7)
    assert isinstance(env.grid.get(2, 7), Holder)


def test_a_thing_is_taken_from_either_cell_of_a_two_cell_sofa():
    text = """\
map: |
  ######
  #@...#
  #...T#
  #.SS.#
  ######
rooms: {lounge: [1, 1]}
objects:
  S: {name: sofa, kind: support}
  cushion: {kind: movable, on: sofa}
  T: {name: table, kind: support}
"""
    for cell in ((2, 2), (3, 2)):
        env = SceneEnv(parse_scene(text), "put the cushion on the table")
        env.reset(seed=0)
        env.agent_pos, env.agent_dir = cell, 1  # facing south, onto the sofa
        env.step(HomeActions.pickup)
        assert env.carrying is not None and env.carrying.color == "red"
        # the other cell shows the emptied sofa too: one piece
        other = (5 - cell[0], 3)
        assert env.grid.get(*other).items == []


BAD = """\
map: |
{rows}
rooms: {{room: [1, 1]}}
objects:
  S: {{name: sofa, kind: support}}
  b: {{name: ball, kind: movable}}
"""


def _rows(*rows: str) -> str:
    return "\n".join("  " + row for row in rows)


@pytest.mark.parametrize(
    ("rows", "message", "row"),
    [
        (("#######", "#@SSS.#", "#.S.S.#", "#.SSS.#", "#.....#", "#######"), "surrounds", 2),
        (("#######", "#@S..S#", "#.....#", "#######"), "2 pieces that do not touch", 1),
        (("#######", "#@b..b#", "#.....#", "#######"), "a movable covers one cell", 1),
    ],
)
def test_bad_pieces_name_the_line_the_field_and_the_fix(rows, message, row):
    with pytest.raises(SceneMapError) as caught:
        parse_scene(BAD.format(rows=_rows(*rows)))
    text = str(caught.value)
    assert message in text and f"<text>:{2 + row}: map:" in text
    assert caught.value.fix  # what would fix it, after the problem


def test_a_door_in_a_corner_is_refused_with_its_cell():
    text = """\
map: |
  ######
  #@.#.#
  #..#.#
  ###D.#
  #....#
  ######
rooms: {a: [1, 1], b: [4, 1]}
objects:
  D: {name: door, kind: door}
"""
    with pytest.raises(SceneError, match="not between two rooms"):
        parse_scene(text)


def corridor_home(seed: int) -> str:
    """A corridor along the middle with rooms above and below, each with a door on it at a
    random column: several doors on each side of the corridor."""
    rng = random.Random(seed)
    width = rng.randrange(3, 6) * 4 + 1
    cuts = list(range(4, width - 1, 4))
    top = ["#"] * width
    rows = [["#"] * width]
    for _ in range(3):
        rows.append(["#" if x in cuts or x in (0, width - 1) else "." for x in range(width)])
    rows.append(list(top))
    rows.append(["#"] + ["."] * (width - 2) + ["#"])
    rows.append(list(top))
    for _ in range(3):
        rows.append(["#" if x in cuts or x in (0, width - 1) else "." for x in range(width)])
    rows.append(list(top))
    rows[5][1] = "@"
    letters = iter("ABCDEFGHIJKLMNOPQRSTUVWXYZ")
    objects, rooms = [], ["  corridor: [2, 5]"]
    starts = [0, *cuts]
    for side, wall, room_row in (("north", 4, 1), ("south", 6, 7)):
        for i, start in enumerate(starts):
            end = cuts[i] if i < len(cuts) else width - 1
            rooms.append(f"  {side} room {i}: [{start + 1}, {room_row}]")
            letter = next(letters)
            rows[wall][rng.randrange(start + 1, end)] = letter
            state = rng.choice(["open", "closed"])
            objects.append(f"  {letter}: {{name: {side} door {i}, kind: door, state: {state}}}")
    table_room = rng.randrange(len(starts))
    rows[1][starts[table_room] + 1] = "T"
    objects.append("  T: {name: table, kind: support}")
    objects.append("  cup: {kind: movable, on: table}")
    return (
        "map: |\n"
        + "\n".join("  " + "".join(r) for r in rows)
        + "\nrooms:\n"
        + "\n".join(rooms)
        + "\nobjects:\n"
        + "\n".join(objects)
        + "\n"
    ), table_room


@pytest.mark.parametrize("seed", range(12))
def test_corridors_with_many_doors_a_side_load_and_each_place_has_one_exit_a_side(seed):
    text, _ = corridor_home(seed)
    scene = parse_scene(text)
    _assert_expressible(scene)
    corridor = [z for z in scene.zones if z.room == "corridor"]
    rooms_per_side = len([r for r in scene.rooms if r.name.startswith("north")])
    assert len(corridor) >= rooms_per_side >= 2


GAP = """\
map: |
  ##########
  #@.......#
  #SSSbCCCC#
  #........#
  #.T......#
  ##########
rooms: {hall: [1, 1]}
objects:
  S: {name: sofa, kind: support}
  C: {name: counter, kind: support}
  T: {name: table, kind: support}
  b: {name: ball, kind: movable}
  apple: {kind: movable, on: table}
"""


def test_a_ball_in_the_only_gap_is_moved_aside_in_the_plan_and_the_plan_is_carried_out():
    from taskdecomp.planner import make_plan
    from taskdecomp.task import parse_command
    from taskdecomp.verify.checks import check_abstraction

    scene = parse_scene(GAP)
    (task,) = parse_command(scene, "put the apple on the sofa").tasks
    plan = make_plan(scene, [task])
    assert plan.commands[:2] == ("take ball", "drop ball") and plan.repairs
    assert not plan.optimal and len(plan.shortest) == 2
    assert check_abstraction(scene, task, plan.commands).passed


def test_with_the_hand_full_where_the_way_is_needed_the_thing_is_moved_aside_earlier():
    from taskdecomp.planner import make_plan
    from taskdecomp.task import parse_command
    from taskdecomp.verify.checks import check_abstraction

    text = GAP.replace("  #@.......#", "  #@.....K.#").replace(
        "  b: {name: ball", "  K: {name: crate, kind: movable}\n  b: {name: ball"
    )
    scene = parse_scene(text)
    (task,) = parse_command(scene, "put the crate on the table").tasks
    plan = make_plan(scene, [task])
    assert plan.commands == ("take ball", "drop ball", "take crate", "put crate on table")
    assert check_abstraction(scene, task, plan.commands).passed


def test_never_there_with_the_hand_free_what_it_holds_is_set_down_while_the_way_is_cleared():
    # the flat: the lamp comes from a storeroom behind two locks in a chain and the robot
    # first enters the living room holding it; the ball fills the only gap to the bookshelf
    # (once refused: "no path in the living room to a cell facing (1, 6)")
    from taskdecomp.planner import make_plan
    from taskdecomp.task import make_task
    from taskdecomp.verify.checks import check_abstraction

    scene = load_scene(HOMES / "flat.yaml")
    (task,) = [make_task(scene, **o) for o in scene.objectives]
    plan = make_plan(scene, [task])
    at = plan.commands.index("take ball")
    assert plan.commands[at + 1] == "drop ball" and plan.commands[-1] == "put lamp on bookshelf"
    assert plan.commands[at - 1].startswith("put lamp on") or plan.commands[at - 1] == "drop lamp"
    assert plan.commands[at + 2].startswith("take lamp") and len(plan.repairs) >= 1
    assert check_abstraction(scene, task, plan.commands).passed


def test_a_plan_the_robot_cannot_carry_out_is_refused_with_the_command_and_the_cause():
    from taskdecomp.planner import make_plan
    from taskdecomp.planner.execute import CarryOutError
    from taskdecomp.task import parse_command

    # a ball right behind the door: the robot stops in the doorway, which the text game
    # cannot say, so the plan is refused, not printed
    text = """\
map: |
  ########
  #@..#..#
  #.T.Db.#
  #...#.C#
  ########
rooms: {hall: [1, 1], den: [5, 1]}
objects:
  D: {name: door, kind: door, state: open}
  T: {name: table, kind: support}
  C: {name: chest, kind: container, state: open}
  b: {name: ball, kind: movable}
  apple: {kind: movable, on: table}
"""
    scene = parse_scene(text)
    (task,) = parse_command(scene, "put the apple in the chest").tasks
    with pytest.raises(CarryOutError, match="cannot be carried out in the simulator") as caught:
        make_plan(scene, [task])
    assert "'go east'" in str(caught.value) and "facing" in str(caught.value)


def test_a_corridor_one_cell_wide_is_a_zone_where_nothing_is_set_down():
    from taskdecomp.scene.zones import zones_without_drop

    scene = load_scene(HOMES / "house14.yaml")
    cramped = zones_without_drop(scene)
    hallway = [z.name for z in scene.zones if z.room == "hallway"]
    # the dead ends of the hallway take a thing; every cell between them is on the way
    assert set(hallway[1:-1]) <= cramped and not {hallway[0], hallway[-1]} & cramped
    assert not cramped & {"bedroom", "living room", "kitchen"}


@pytest.mark.slow
@pytest.mark.parametrize(
    ("home", "command"),
    [
        ("house14.yaml", "put the hammer on the bookshelf"),
        ("apartment.yaml", "put the notebook on the table"),
        ("apartment.yaml", "put the book on the bed"),
    ],
)
def test_hand_drawn_homes_plan_keys_in_drawers_behind_doors_and_the_robot_carries_it_out(
    home, command
):
    from taskdecomp.planner import make_plan
    from taskdecomp.task import parse_command
    from taskdecomp.verify.checks import check_abstraction

    scene = load_scene(HOMES / home)
    (task,) = parse_command(scene, command).tasks
    plan = make_plan(scene, [task])
    assert plan.optimal and check_abstraction(scene, task, plan.commands).passed


def test_a_default_task_without_its_room_takes_the_supports_room():
    text = (HOMES / "apartment.yaml").read_text()
    text = text.replace(
        "  - {object: notebook, support: table, room: living room}",
        "  - {object: notebook, support: table}",
    )
    scene = parse_scene(text)
    assert scene.objectives[0] == {"object": "notebook", "support": "table", "room": "living room"}


CRAMPED = """\
map: |
  #######
  #EF#BC#
  #..#..#
  #..A@.#
  #######
rooms: {hall: [1, 3], living room: [4, 3]}
objects:
  A: {name: grey door, kind: door, state: locked, color: grey}
  B: {name: fridge, kind: container, state: open}
  C: {name: shelf, kind: support, color: grey}
  E: {name: wardrobe, kind: container, state: open}
  F: {name: book, kind: movable, color: red}
  remote: {kind: movable, in: fridge, color: red}
  sweater: {kind: movable, in: fridge, color: red}
  grey key: {kind: key, in: fridge, color: grey}
agent: {direction: east}
task: {object: remote, support: shelf}
"""


def test_with_no_free_cell_left_for_a_drop_the_thing_goes_on_a_holder_of_the_room():
    """Found by the property test: two things to move off the remote in a room of four free
    cells, one of which is the way out; the second drop would wall in the fridge or the
    shelf."""
    from taskdecomp.planner import make_plan
    from taskdecomp.verify.checks import check_abstraction

    scene = parse_scene(CRAMPED)
    task = scene.objectives[0]
    from taskdecomp.task import make_task

    task = make_task(scene, task["object"], task["support"], task["room"])
    plan = make_plan(scene, [task])
    assert "put sweater on shelf" in plan.commands and plan.commands[-1] == "put remote on shelf"
    assert any("goes on the shelf" in note for note in plan.repairs)
    assert check_abstraction(scene, task, plan.commands).passed
