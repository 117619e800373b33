"""Tasks from free text, the menu (scripted answers) and flags; bad choices refused."""

from __future__ import annotations

from pathlib import Path

import pytest

from taskdecomp.scene import load_scene
from taskdecomp.task import Task, TaskError, ask_tasks, make_task, parse_text

APPLE_ON_TABLE = Task("apple", "table", "living room", "on")


@pytest.fixture
def medium():
    return load_scene("medium")


@pytest.mark.parametrize(
    "text",
    [
        "put the apple on the table",
        "place the red apple onto the table in the living room",
        "grab the apple and set it on the table",
        "Pick up the apple and put it on top of the table.",
        "take the apple and place it on the table",
    ],
)
def test_free_text_synonyms(medium, text):
    assert parse_text(medium, text) == [APPLE_ON_TABLE]


def test_free_text_into_a_container_and_a_task_already_true(medium):
    assert parse_text(load_scene("hard"), "put the key into the fridge") == [
        Task("key", "fridge", "kitchen", "in")
    ]
    with pytest.raises(TaskError, match="the apple is already in the fridge at the start"):
        parse_text(medium, "put the apple into the fridge")
    with pytest.raises(TaskError, match="already in the fridge"):
        make_task(medium, "apple", "fridge", "kitchen")


def test_free_text_several_objectives():
    scene = load_scene(Path(__file__).parents[1] / "data" / "medium_with_pear.yaml")
    assert parse_text(scene, "put the apple on the table and the pear in the fridge") == [
        Task("apple", "table", "living room", "on"),
        Task("pear", "fridge", "kitchen", "in"),
    ]


def test_unknown_words_list_what_the_scene_has(medium):
    with pytest.raises(TaskError) as caught:
        parse_text(medium, "put the banana on the sofa")
    message = str(caught.value)
    assert "'banana', 'sofa'" in message
    assert "objects: apple" in message and "fridge, table" in message and "kitchen" in message


def test_a_task_without_a_destination_is_refused(medium):
    with pytest.raises(TaskError, match="does not say where the apple goes"):
        parse_text(medium, "grab the apple")


def test_wrong_choices_list_the_valid_ones(medium):
    with pytest.raises(TaskError, match="choose one of: fridge, table"):
        make_task(medium, "apple", "door", "living room")
    with pytest.raises(TaskError, match="choose room 'living room'"):
        make_task(medium, "apple", "table", "kitchen")
    with pytest.raises(TaskError, match="choose one of: living room, kitchen"):
        make_task(medium, "apple", "table", "garage")


def scripted(answers):
    answers = iter(answers)
    shown = []

    def ask(prompt):
        shown.append(prompt)
        try:
            return next(answers)
        except StopIteration as error:
            raise EOFError from error

    return ask, shown


def test_menu_defaults_are_the_scenes_task(medium):
    ask, _ = scripted(["", "", "", "n"])
    assert ask_tasks(medium, ask=ask, say=lambda _: None) == [APPLE_ON_TABLE]


def test_menu_numbers_bad_answers_and_another_objective(medium):
    lines = []
    # object 1; support: '9' is out of range, 'fridg' a near miss, then 1 = fridge; room:
    # 2 = kitchen, where the apple already is: the support again, the table by name, a wrong
    # room (kitchen), the table again and the living room; another objective: n
    answers = ["1", "9", "fridg", "1", "2", "table", "2", "2", "1", "n"]
    ask, _ = scripted(answers)
    tasks = ask_tasks(medium, ask=ask, say=lines.append)
    assert tasks == [APPLE_ON_TABLE]
    assert any("please answer a number from 1 to 2 or a name" in line for line in lines)
    assert any("did you mean 'fridge'?" in line for line in lines)
    assert any("the apple is already in the fridge at the start" in line for line in lines)
    assert any("the table is in the living room, not in the kitchen" in line for line in lines)
    assert any("1) apple  [default]" in line for line in lines)


def test_menu_takes_a_scene_alias():
    flat = load_scene(Path(__file__).parents[1] / "data" / "language" / "flat.yaml")
    ask, _ = scripted(["milk carton", "dining", "", "n"])
    assert ask_tasks(flat, ask=ask, say=lambda _: None) == [
        Task("milk", "dining table", "kitchen", "on")
    ]


def test_menu_without_answers_stops_with_an_error(medium):
    ask, _ = scripted([])
    with pytest.raises(TaskError, match="no answer"):
        ask_tasks(medium, ask=ask, say=lambda _: None)
