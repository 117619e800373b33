"""A thing put somewhere, then back where it was: an ordered task with a place on the way."""

from __future__ import annotations

from pathlib import Path

import pytest

from taskdecomp.scene import load_scene
from taskdecomp.task import parse_command
from taskdecomp.task.model import TaskError

APARTMENT = Path(__file__).parents[1] / "data" / "homes" / "apartment.yaml"
OUT_AND_BACK = (
    "take the key out of the drawer, put it on the table, then put the key back in the drawer"
)


def test_the_key_on_the_table_then_back_in_the_drawer_is_read_in_that_order():
    # once refused: "the study key cannot end both on the table and in the bedside drawer"
    reading = parse_command(load_scene(APARTMENT), OUT_AND_BACK)
    (task,) = reading.tasks
    assert (task.object, task.support, task.room) == ("study key", "bedside drawer", "bedroom")
    ((on_the_way, group),) = reading.on_the_way
    assert (on_the_way.support, group, reading.groups, reading.ordered) == ("table", 0, (1,), True)
    assert reading.understood == (
        "put the study key on the table in the living room; "
        "then put the study key in the bedside drawer in the bedroom"
    )
    back = "in(study key, bedside drawer) & at(bedroom)"
    assert reading.spec_text == f"F({back}) & F(on(study key, table) & F({back}))"


def test_another_objective_between_the_two_places_is_ordered_with_both():
    reading = parse_command(
        load_scene(APARTMENT),
        "put the key on the table, then the notebook on the table, then the key back in the drawer",
    )
    assert [t.object for t in reading.tasks] == ["notebook", "study key"]
    spec = reading.spec_text or ""
    assert "(!on(notebook, table) U on(study key, table))" in spec
    # the key is in the drawer from the start: it is put back after the notebook
    assert "F(on(notebook, table) & F(on(notebook, table) & in(study key, bedside drawer)" in spec


@pytest.mark.parametrize(
    "words",
    [
        "put the key on the table and back in the drawer",  # no order: two ends at once
        "put the key on the table, then put it on the bed",  # not where it was: two ends
    ],
)
def test_two_ends_for_one_thing_without_a_return_in_order_stay_refused(words):
    with pytest.raises(TaskError, match="cannot end both"):
        parse_command(load_scene(APARTMENT), words)


def test_the_plan_puts_the_key_on_the_table_then_back_in_the_drawer_shortest():
    from taskdecomp.ltl import make_spec
    from taskdecomp.planner import make_plan

    scene = load_scene(APARTMENT)
    reading = parse_command(scene, OUT_AND_BACK)
    plan = make_plan(scene, list(reading.tasks), spec=make_spec(scene, reading.spec_text or ""))
    commands = list(plan.commands)
    put = commands.index("put study key on table")
    assert commands.index("take study key from bedside drawer") < put
    assert commands[-1] == "insert study key into bedside drawer"
    assert commands[put + 1] == "take study key from table"
    assert len(commands) == 12  # the sweater over the key taken out and set down first


def test_a_constraint_the_place_on_the_way_breaks_is_refused_naming_it():
    # the table is in the living room: kept out of it, the key cannot be put there first
    words = (
        "put the key on the table, then put it back in the drawer, and stay out of the living room"
    )
    with pytest.raises(
        TaskError, match=r"cannot hold: the living room holds the table \(the destin"
    ):
        parse_command(load_scene(APARTMENT), words)
