"""Names: a name or alias said word for word wins over longer names ending with it ("the table"
beside a "hall table"), in tasks, constraints and the menu; a refusal, listing them, only where
several things fit and none by its exact name, or several share it."""

from __future__ import annotations

import random

import pytest

from taskdecomp.scene.loader import parse_scene
from taskdecomp.task import CommandError, ask_tasks, parse_command
from taskdecomp.task.words import Vocabulary

HOME = """
name: names
description: A hall, a bedroom and a master bedroom; names that end with other names.
map: |
  #############
  #@..#...#...#
  #T.HD.B.E.U.#
  #.K.#...#...#
  #############
rooms:
  hall: [1, 1]
  bedroom: [5, 1]
  master bedroom: {cell: [9, 1], aliases: [main bedroom]}
objects:
  D: {name: bedroom door, kind: door, state: open, color: yellow}
  E: {name: master door, kind: door, state: open, color: red}
  T: {name: table, kind: support, color: grey}
  H: {name: hall table, kind: support, color: purple, aliases: [console]}
  K: {name: desk, kind: support, color: green}
  B: {name: bed, kind: support, color: blue}
  U: {name: bunk bed, kind: support, color: red, aliases: [bunk]}
  lamp: {kind: movable, on: desk, color: purple}
  desk lamp: {kind: movable, on: desk, color: yellow}
  red book: {kind: movable, on: table, color: red}
  blue book: {kind: movable, on: hall table, color: blue}
agent: {direction: east}
"""


def _home(*changes: tuple[str, str]):
    text = HOME
    for old, new in changes:
        assert old in text
        text = text.replace(old, new)
    return parse_scene(text)


def _read(scene, command):
    reading = parse_command(scene, command)
    return [(t.object, t.support, t.room) for t in reading.tasks], reading


@pytest.fixture(scope="module")
def home():
    return _home()


@pytest.mark.parametrize(
    ("command", "tasks"),
    [
        ("put the lamp on the table", [("lamp", "table", "hall")]),
        ("put the lamp on the hall table", [("lamp", "hall table", "hall")]),
        ("put the lamp on the bed", [("lamp", "bed", "bedroom")]),
        ("put the lamp on the bunk bed", [("lamp", "bunk bed", "master bedroom")]),
        ("put the desk lamp on the bed", [("desk lamp", "bed", "bedroom")]),
        ("take the lamp from the desk and put it on the bed", [("lamp", "bed", "bedroom")]),
        ("put the lamp on the bed in the bedroom", [("lamp", "bed", "bedroom")]),
        ("bring the lamp to the bedroom", [("lamp", "bed", "bedroom")]),
        ("bring the lamp to the master bedroom", [("lamp", "bunk bed", "master bedroom")]),
        ("go to the bedroom and put the lamp on the table", [("lamp", "table", "hall")]),
        # aliases, and colours and words of a name, as before
        ("put the lamp on the console", [("lamp", "hall table", "hall")]),
        ("put the lamp on the bunk", [("lamp", "bunk bed", "master bedroom")]),
        ("bring the lamp to the main bedroom", [("lamp", "bunk bed", "master bedroom")]),
        ("put the purple lamp on the grey table", [("lamp", "table", "hall")]),
        ("put the yellow lamp on the purple table", [("desk lamp", "hall table", "hall")]),
        ("put the red book on the blue bed", [("red book", "bed", "bedroom")]),
        ("put the lamp on the table and the desk lamp on the other table",
         [("lamp", "table", "hall"), ("desk lamp", "hall table", "hall")]),
    ],
)  # fmt: skip
def test_the_exact_name_wins(home, command, tasks):
    assert _read(home, command)[0] == tasks


def test_an_alias_said_exactly_wins_over_a_longer_name():
    scene = _home(
        ("{name: table, kind: support, color: grey}",
         "{name: dining table, kind: support, color: grey, aliases: [table]}"),
        ("on: table,", "on: dining table,"),
        ("  bedroom: [5, 1]", "  guest room: {cell: [5, 1], aliases: [bedroom]}"),
    )  # fmt: skip
    assert _read(scene, "put the lamp on the table")[0] == [("lamp", "dining table", "hall")]
    assert _read(scene, "bring the lamp to the bedroom")[0] == [("lamp", "bed", "guest room")]


def test_constraints_take_the_exact_name(home):
    tasks, reading = _read(home, "put the lamp on the table without entering the bedroom")
    assert tasks == [("lamp", "table", "hall")]
    assert reading.spec_text == "F(on(lamp, table) & at(hall)) & G !at(bedroom)"
    tasks, reading = _read(home, "put the red book on the bed without touching the lamp")
    assert reading.spec_text.endswith("G !holding(lamp)")
    _, reading = _read(
        home, "put the red book on the bed without touching the desk lamp or the lamp"
    )
    assert reading.spec_text.endswith("G !holding(desk lamp) & G !holding(lamp)")


def test_the_place_said_picks_before_the_exact_name(home):
    scene = _home(("desk lamp: {kind: movable, on: desk", "desk lamp: {kind: movable, on: bed"))
    tasks, reading = _read(scene, "take the lamp off the bed and put it on the table")
    assert tasks == [("desk lamp", "table", "hall")]
    assert "'the lamp' read as the desk lamp: the one on the bed" in reading.notes
    tasks, reading = _read(home, "take the book from the table and put it on the bed")
    assert tasks == [("red book", "bed", "bedroom")]


def test_an_exact_name_of_another_role_is_passed_over_with_a_note():
    scene = _home(
        ("{name: table, kind: support, color: grey}", "{name: table, kind: movable, color: grey}"),
        ("on: table,", "on: desk,"),
    )
    tasks, reading = _read(scene, "put the lamp on the table")
    assert tasks == [("lamp", "hall table", "hall")]
    assert "'the table' read as the hall table: the table is not a place" in reading.notes


@pytest.mark.parametrize(
    ("command", "listed"),
    [
        ("put the book on the bed", "'the book' could be the red book or the blue book"),
        ("take the book and put it on the bed", "could be the red book or the blue book"),
        ("put the red book on the bed without touching the book",
         "'book' in 'without touching the book' could be the red book or the blue book"),
    ],
)  # fmt: skip
def test_no_exact_name_and_several_fit_is_refused(home, command, listed):
    with pytest.raises(CommandError, match=listed):
        parse_command(home, command)


def test_a_colour_two_things_share_is_refused_when_neither_is_named_exactly():
    scene = _home(("on: desk, color: yellow}", "on: desk, color: purple}"))
    with pytest.raises(CommandError, match="'the purple lamp' could be the lamp or the desk lamp"):
        parse_command(scene, "put the purple lamp on the bed")
    assert _read(scene, "put the lamp on the bed")[0] == [("lamp", "bed", "bedroom")]


def test_two_things_of_one_exact_name_are_listed():
    # "hall-table" and "hall table" are two names of the scene file, one name in words
    scene = _home(
        ("name: table, kind", "name: hall-table, kind"), ("on: table,", "on: hall-table,")
    )
    for command, said in [
        ("put the lamp on the hall table", "'the hall table'"),
        ("put the lamp on the table", "'the table'"),
        ("put the lamp on the bed without touching the hall table", "'hall table' in"),
    ]:
        with pytest.raises(CommandError) as caught:
            parse_command(scene, command)
        assert f"{said}" in str(caught.value)
        assert "could be the hall-table or the hall table; say which" in str(caught.value)
    assert Vocabulary(scene).name_of("hall table", ["hall-table", "hall table"])[0] is None


def test_the_menu_takes_the_exact_name(home):
    names = Vocabulary(home).name_of
    assert names("table", ["table", "hall table", "desk", "bed", "bunk bed"]) == ("table", None)
    assert names("bed", ["table", "hall table", "desk", "bed", "bunk bed"]) == ("bed", None)
    assert names("bedroom", ["hall", "bedroom", "master bedroom"]) == ("bedroom", None)
    assert names("lamp", ["lamp", "desk lamp", "red book", "blue book"]) == ("lamp", None)
    assert names("book", ["lamp", "desk lamp", "red book", "blue book"])[0] is None
    answers = iter(["lamp", "table", "", "n"])
    tasks = ask_tasks(home, ask=lambda prompt: next(answers), say=lambda line: None)
    assert [(t.object, t.support, t.room) for t in tasks] == [("lamp", "table", "hall")]


# -- a property: any name of a scene, said as it is, names that thing -------------------------

_HEADS = ("table", "bed", "lamp", "box", "shelf")
_WORDS = ("hall", "bunk", "desk", "big", "small", "old", "kitchen", "side", "night", "red")


def _random_names(rng: random.Random, count: int) -> list[str]:
    names: set[str] = set()
    while len(names) < count:
        words = rng.sample(_WORDS, rng.randint(0, 2))
        names.add(" ".join([*words, rng.choice(_HEADS)]))
    return sorted(names, key=lambda _: rng.random())


def _scene_of(supports: list[str], movables: list[str]):
    """One room: the supports on one row, the movables (on the floor) on another."""
    letters = iter("ABCFGHIJKLMNOQRSTUVWXYZ")
    legend = {n: next(letters) for n in [*supports, *movables]}
    width = 2 * max(len(supports), len(movables)) + 1

    def row(names: list[str]) -> str:
        return "#" + "".join(f".{legend[n]}" for n in names).ljust(width, ".") + "#"

    free = "#" + "." * width + "#"
    wall = "#" * (width + 2)
    rows = [wall, "#@" + "." * (width - 1) + "#", row(supports), free, row(movables), free, wall]
    objects = [f"  {legend[n]}: {{name: {n}, kind: support}}" for n in supports]
    objects += [f"  {legend[n]}: {{name: {n}, kind: movable}}" for n in movables]
    text = "\n".join(["name: random", "map: |", *(f"  {r}" for r in rows),
                      "rooms:", "  hall: [1, 1]", "objects:", *objects,
                      "agent: {direction: east}"])  # fmt: skip
    return parse_scene(text)


def test_a_name_said_as_it_is_names_that_thing():
    rng = random.Random(7)
    for _ in range(40):
        names = _random_names(rng, rng.randint(3, 8))
        split = rng.randint(1, len(names) - 1)
        supports, movables = names[:split], names[split:]
        scene = _scene_of(supports, movables)
        names_of = Vocabulary(scene).name_of
        for support in supports:
            for movable in movables:
                (task,) = parse_command(scene, f"put the {movable} on the {support}").tasks
                assert (task.object, task.support) == (movable, support), (names, task)
            assert names_of(support, supports) == (support, None)
        for movable in movables:
            assert names_of(movable, movables) == (movable, None)
