"""A thing on the floor of a corridor one cell wide: carried back to the room before."""

from __future__ import annotations

from pathlib import Path

import pytest

from taskdecomp.scene import load_scene

HOMES = Path(__file__).parents[1] / "data" / "homes"


def _plan(home: str, words: str):
    from taskdecomp.ltl import make_spec
    from taskdecomp.planner import make_plan
    from taskdecomp.task import parse_command

    scene = load_scene(HOMES / home)
    reading = parse_command(scene, words)
    spec = make_spec(scene, reading.spec_text) if reading.spec_text else None
    return scene, reading.tasks, make_plan(scene, list(reading.tasks), spec=spec)


@pytest.mark.parametrize(
    ("home", "words", "forth", "back"),
    [
        ("ball_in_hall.yaml", "put the cup on the table", "go east", "go west"),
        ("ball_in_long_corridor.yaml", "put the book on the bed", "go south", "go north"),
    ],
)
def test_with_the_hand_full_the_thing_in_a_corridor_is_carried_back_and_set_down(
    home, words, forth, back
):
    # once refused: "no path in the hall to a cell facing (8, 2) from (5, 2): something
    # stands in the way"; the corridor has no cell to set the ball down aside
    from taskdecomp.verify.checks import check_abstraction

    scene, tasks, plan = _plan(home, words)
    at = plan.commands.index("take ball")
    thing = tasks[0].object
    assert plan.commands[at + 1 : at + 4] == (back, "drop ball", f"take {thing}")
    # the hand emptied before the robot first goes in, not after (no way there and back)
    assert plan.commands[at - 2 : at] == (f"drop {thing}", forth)
    assert plan.commands.count(forth) == plan.commands.count(back) + 2
    assert "taken back to the" in plan.repairs[0] and "set down there first" in plan.repairs[0]
    assert check_abstraction(scene, tasks[0], plan.commands).passed


def test_a_thing_in_the_way_the_plan_takes_later_anyway_is_taken_before_it_is_in_the_way():
    scene, tasks, plan = _plan(
        "ball_in_hall.yaml", "first put the ball on the shelf, then put the cup on the table"
    )
    at = plan.commands.index("take ball")
    assert plan.commands[at + 1] == "open kitchen door" and "taken earlier" in plan.repairs[0]
    assert plan.commands[-1] == "put cup on table"


def test_what_stands_in_the_way_is_named_with_its_cell_and_zone_never_something():
    from taskdecomp.abstraction.realize import RealizationError, realize
    from taskdecomp.simulator.env import SceneEnv

    scene = load_scene(HOMES / "ball_in_hall.yaml")
    env = SceneEnv(scene)
    env.reset(seed=0)
    realize(env, "go east")
    with pytest.raises(RealizationError) as caught:
        realize(env, "open kitchen door")
    assert "the ball at (6, 2) in the hall stands in the way" in str(caught.value)
    assert "something" not in str(caught.value)


def test_a_ball_just_past_an_open_door_into_a_corridor_is_taken_from_the_doorway():
    # once refused: "command 2 'go east': the worlds disagree on ('at', 'P', 'passage')"
    from taskdecomp.verify.checks import check_abstraction

    scene, tasks, plan = _plan("ball_before_door.yaml", "put the cup on the table")
    at = plan.commands.index("take ball")
    assert plan.commands[at - 2 : at + 4] == (
        "drop cup", "go east", "take ball", "go west", "drop ball", "take cup"
    )  # fmt: skip
    assert plan.commands[-1] == "put cup on table" and "from the doorway" in plan.repairs[0]
    assert check_abstraction(scene, tasks[0], plan.commands).passed


@pytest.mark.parametrize(
    "words",
    ["put the cup on the table but leave the ball where it is",
     "put the cup on the table and don't touch the ball"],
)  # fmt: skip
def test_a_repair_that_breaks_the_commands_constraint_is_refused_with_the_constraint(words):
    # once printed as a plan (exit 0) whose first commands were 'take ball', 'drop ball'
    from taskdecomp.planner.execute import CarryOutError

    with pytest.raises(CarryOutError) as caught:
        _plan("ball_in_hall.yaml", words)
    message = str(caught.value)
    assert "without breaking" in message and "G !holding(ball)" in message
    assert "the ball at (6, 2) stood in the way" in message and "'take ball'" in message
    # without the constraint the same repair is the plan
    _, _, plan = _plan("ball_in_hall.yaml", "put the cup on the table")
    assert "take ball" in plan.commands
