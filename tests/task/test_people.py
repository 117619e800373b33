"""Words as people say them, beyond the corpus: near misses by Damerau-Levenshtein, read
before the constraints are split off and never suggesting a word the parser refuses; what an
ordered reading asks of the trace; the scene's things listed where a name is missing."""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

import pytest

from taskdecomp.ltl.automaton import holds_on
from taskdecomp.ltl.formula import Atom, parse_formula
from taskdecomp.scene import load_scene
from taskdecomp.task import CommandError, TaskError, parse_command, temporal
from taskdecomp.task.lexicon import PHRASES, REFUSED
from taskdecomp.task.verbs import PLACE_VERBS, STEP_VERBS, TAKE_VERBS, gerund


@cache
def _scene(name: str):
    return load_scene(name)


def _refused(scene: str, text: str, confirm=None) -> TaskError:
    with pytest.raises(TaskError) as caught:
        parse_command(_scene(scene), text, confirm)
    return caught.value


@pytest.mark.parametrize(
    ("scene", "text", "suggested"),
    [
        ("hard", "put the kye on the table", {"kye": "key"}),
        ("medium", "put the apple on teh table", {"teh": "the"}),
        ("medium", "moev the apple to the table", {"moev": "move"}),
        ("medium", "put the apple on the tabel", {"tabel": "table"}),
        ("medium", "put the aple on the table", {"aple": "apple"}),
    ],
)
def test_swapped_letters_are_one_edit_and_get_a_suggestion(scene, text, suggested):
    refused = _refused(scene, text)
    assert isinstance(refused, CommandError) and refused.suggestions == suggested
    reading = parse_command(_scene(scene), text, lambda written, meant: True)
    assert reading.corrections == suggested and len(reading.tasks) == 1


def test_a_correction_inside_a_constraint_is_applied_before_the_constraint_is_read():
    text = "put the apple on the table withuot closing the door"
    assert getattr(_refused("medium", text), "suggestions", None) == {"withuot": "without"}
    reading = parse_command(_scene("medium"), text, lambda written, meant: True)
    assert (
        reading.spec_text == "F(on(apple, table) & at(living room)) & G(open(door) -> G open(door))"
    )
    locked = parse_command(_scene("hard"), "put the apple on the table and keep the door lokced",
                           lambda written, meant: True)  # fmt: skip
    assert locked.corrections == {"lokced": "locked"} and locked.spec_text.endswith("G !open(door)")


def test_a_typo_that_a_constraint_trips_on_is_refused_as_the_typo():
    studio = load_scene(Path(__file__).parents[1] / "data" / "language" / "studio.yaml")
    text = "put the book on the bed and keep teh fridge closed"
    with pytest.raises(CommandError) as caught:
        parse_command(studio, text)
    assert caught.value.suggestions == {"teh": "the"}, str(caught.value)
    # where the command is not read with the suggestion either, the later step says why
    refused = _refused("medium", "put the apple on the table for an hour")
    assert "times" in str(refused) and not getattr(refused, "suggestions", None)


def test_no_suggestion_is_a_word_the_parser_would_refuse():
    refused_only = {p[0] for p, (cls, _) in PHRASES.items() if cls in REFUSED and len(p) == 1}
    refused_only -= {p[0] for p, (cls, _) in PHRASES.items() if cls not in REFUSED}
    refused_only -= temporal.WORDS  # "avoid", "close", "without": read in constraints
    for word in sorted(w for w in refused_only if len(w) >= 4 and w.isalpha()):
        typo = word[1] + word[0] + word[2:]  # the first two letters swapped
        try:
            parse_command(_scene("medium"), f"put the apple on the table and {typo} it")
        except CommandError as error:
            assert error.suggestions.get(typo) not in refused_only, (typo, error.suggestions)
    assert "lokc" not in getattr(_refused("medium", "lokc the door"), "suggestions", {})


def test_a_name_missing_from_the_scene_lists_what_the_scene_has():
    for text in ("put the banana on the table", "put the apple on the table avoiding the cellar",
                 "put the apple on the table without opening the cupboard"):  # fmt: skip
        assert "objects: apple; supports and containers: fridge, table" in str(
            _refused("medium", text)
        )
    empty = _refused("tests/data/homes/two_doors_one_side.yaml",
                     "put the apple on the table in the kitchen")  # fmt: skip
    assert "the kitchen has no support or container" in str(empty)


def _trace(*states: set[str]) -> list[frozenset[Atom]]:
    return [frozenset(parse_formula(a) for a in state) for state in states]  # type: ignore[misc]


def test_an_ordered_reading_reaches_b_only_after_a_and_keeps_a_to_the_end():
    reading = parse_command(_scene("hard"), "first put the key on the table, then the apple")
    formula = parse_formula(reading.spec_text)
    key, apple, room = "on(key, table)", "on(apple, table)", "at(living room)"
    assert holds_on(formula, _trace(set(), {key}, {key, apple, room}))
    # the apple first, the key after: out of order
    assert not holds_on(formula, _trace(set(), {apple}, {apple, key, room}))
    # the key placed, taken off again, then the apple: the key undone
    assert not holds_on(formula, _trace(set(), {key}, set(), {apple, room}))
    # said with "and" alone: one final state, any order
    both = parse_command(_scene("hard"), "put the key and the apple on the table")
    assert holds_on(parse_formula(both.spec_text), _trace(set(), {apple}, {apple, key, room}))


def test_before_and_after_put_the_objectives_in_the_order_they_are_done():
    said = [
        "put the apple on the table after you put the key in the fridge",
        "before you put the apple on the table, put the key in the fridge",
        "put the apple on the table, but before that put the key in the fridge",
        "Start by putting the key in the fridge, after that put the apple on the table",
    ]
    specs = {parse_command(_scene("hard"), text).spec_text for text in said}
    assert specs == {
        "F(in(key, fridge) & on(apple, table) & at(living room)) "
        "& (!on(apple, table) U in(key, fridge))"
    }


def test_every_verb_of_the_lexicon_is_documented_and_read_in_its_ing_form():
    docs = (Path(__file__).parents[2] / "docs" / "commands.md").read_text()
    for verb in [*PLACE_VERBS, *TAKE_VERBS, *STEP_VERBS]:
        assert re.search(rf"\b{verb}\b", docs), verb
    for verb in [v for v in PLACE_VERBS if " " not in v]:
        reading = parse_command(_scene("hard"), f"start by {gerund(verb)} the key in the fridge")
        assert [t.support for t in reading.tasks] == ["fridge"], verb


def test_and_inside_an_order_makes_a_group_done_in_any_order_before_the_next():
    apartment = _scene("tests/data/homes/apartment.yaml")
    a, b, c = "on(remote, bed)", "on(book, desk)", "on(mug, sofa)"
    end = {a, b, c, "at(living room)"}
    groups = parse_command(
        apartment, "put the remote on the bed and the book on the desk, then the mug on the sofa"
    )
    assert groups.understood == (
        "put the remote on the bed in the bedroom and put the book on the desk in the study; "
        "then put the mug on the sofa in the living room"
    )
    formula = parse_formula(groups.spec_text)
    # the book before the remote: no order was said between them
    assert holds_on(formula, _trace(set(), {b}, {a, b}, end))
    # the mug before the book: the mug comes after both
    assert not holds_on(formula, _trace(set(), {a}, {a, c}, end))
    later = parse_command(
        apartment, "put the remote on the bed, and then put the book on the desk and the mug on "
        "the sofa"
    )  # fmt: skip
    assert "in the order said: the remote, then the book and the mug" in later.notes
    formula = parse_formula(later.spec_text)
    assert holds_on(formula, _trace(set(), {a}, {a, c}, end))
    assert not holds_on(formula, _trace(set(), {c}, {a, c}, end))
    assert not holds_on(formula, _trace(set(), {b}, {a, b}, end))
