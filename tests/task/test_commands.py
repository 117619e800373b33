"""The command corpus (tests/data/commands.yaml): every phrasing read as the tasks it means,
or refused with the reason it deserves; never read as another task."""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

import pytest
import yaml

from taskdecomp.scene import load_scene
from taskdecomp.task import CommandError, TaskError, parse_command

ROOT = Path(__file__).parents[2]
CORPUS = yaml.safe_load((ROOT / "tests" / "data" / "commands.yaml").read_text())
#: each kind of refusal, by what its message must say
REFUSALS = {
    "unknown-word": r"unknown word",
    "near-miss": r"did you mean '",
    "no-destination": r"does not say where",
    "no-thing": r"names no thing to move",
    "names-nothing": r"names nothing in the scene; it has",
    "names-one": r"name one thing the scene has",
    "ends-open": r"ends the command: say what follows",
    "to-a-person": r"cannot hand things to a person",
    "already-true": r"is already (in|on) the .* at the start",
    "no-such-thing": r"there is no .* in the scene; it has",
    "negation": r"negation is not one the parser reads|negations and constraints",
    "constraint-alone": r"is a constraint with no objective",
    "constraint-target": r"does not open or close|is not a room|cannot be moved|is not locked",
    "condition": r"conditions and timing",
    "quantity": r"quantities",
    "verb": r"is not a task this version can plan",
    "relation": r"is not a place this version can plan for",
    "choice": r"alternatives \('or', 'either', 'somewhere'\) are not supported",
    "no-objective": r"names no objective",
    "no-antecedent": r"names nothing said before",
    "not-two": r"names two things; said before it",
    "not-movable": r"cannot be moved",
    "not-a-holder": r"is not a support or container",
    "wrong-room": r"is in the .*, not in the",
    "source": r"not (in|on) the|no .* is (in|on) the",
    "contradictory": r"cannot end both",
    "two-destinations": r"two destinations",
    "two-rooms": r"two rooms",
    "grammar": r"cannot read|ends too soon",
    "nothing": r"says nothing to do",
    "ambiguous": r"could be the .* say which",
    "which-support": r"where in the .* does the .* go\? Say",
    "floor": r"the floor is not a destination",
    "step-after": r"comes after the last objective",
    "with": r"leave the tools to the plan",
    "question": r"is a question",
    "not-so": r"does not fit the scene",
    "time": r"times .* are not read",
    "empty-room": r"has no support or container",
    "order-step": r"orders a step",
    "broken-constraint": r"\) cannot hold: .*; drop the constraint|is broken before anything",
    "instead": r"instead': it is not clear what it replaces",
}


@cache
def scene(name):
    source = CORPUS["scenes"][name]
    return load_scene(ROOT / source if source.endswith(".yaml") else source)


def _expected(entry):
    found = scene(entry["scene"])
    tasks = []
    for text in entry["tasks"]:
        obj, support = (part.strip() for part in text.split("->"))
        tasks.append((obj, support, found.room_of(found.object(support).cell)))
    return tasks


def test_the_corpus_is_large_and_every_refusal_kind_is_known():
    assert len(CORPUS["commands"]) >= 500
    assert sum("refused" in e for e in CORPUS["commands"]) >= 100
    kinds = {e["refused"] for e in CORPUS["commands"] if "refused" in e}
    assert kinds <= set(REFUSALS) and len(kinds) >= 20
    assert all(("tasks" in e) != ("refused" in e) for e in CORPUS["commands"])


@pytest.mark.parametrize(
    "entry", CORPUS["commands"], ids=[f"{e['scene']}: {e['say']}" for e in CORPUS["commands"]]
)
def test_command(entry):
    confirm = (lambda written, meant: True) if entry.get("accept") else None
    if "refused" in entry:
        with pytest.raises(TaskError) as caught:
            parse_command(scene(entry["scene"]), entry["say"], confirm)
        assert re.search(REFUSALS[entry["refused"]], str(caught.value)), str(caught.value)
        assert "\n" not in str(caught.value)
        assert not _leaks(str(caught.value)), str(caught.value)
        return
    reading = parse_command(scene(entry["scene"]), entry["say"], confirm)
    assert [(t.object, t.support, t.room) for t in reading.tasks] == _expected(entry)
    # a task with time only where the corpus says so, and then the formula it says
    assert reading.spec_text == entry.get("spec"), reading.spec_text
    if "note" in entry:
        assert any(entry["note"] in note for note in reading.notes), reading.notes
    assert not any(_leaks(note) for note in reading.notes), reading.notes


def _leaks(message: str) -> bool:
    """A message with a None or an empty list in it ("a support in the garage: ")."""
    return bool(re.search(r"\bNone\b|:\s*(;|\.|,|$)|, ,|\(\)|''|\[\]", message))


def test_a_near_miss_is_applied_only_when_confirmed():
    with pytest.raises(CommandError) as caught:
        parse_command(scene("medium"), "put the aple on the tabel")
    assert caught.value.suggestions == {"aple": "apple", "tabel": "table"}
    asked = []

    def confirm(written, meant):
        asked.append((written, meant))
        return meant == "apple"

    with pytest.raises(CommandError) as caught:
        parse_command(scene("medium"), "put the aple on the tabel", confirm)
    assert asked == [("aple", "apple"), ("tabel", "table")]
    assert caught.value.suggestions == {"tabel": "table"}
    reading = parse_command(scene("medium"), "Put the Aple on the tabel.", lambda w, m: True)
    assert reading.corrected == "Put the apple on the table."
    assert reading.to_dict()["understood"] == "put the apple on the table in the living room"


def test_roles_record_the_source_and_destination():
    reading = parse_command(
        scene("flat"), "take the ball off the coffee table and put it in the fridge"
    )
    assert reading.roles == ({"object": "red ball", "source": ["coffee table"],
                              "destination": "fridge", "room": "kitchen"},)  # fmt: skip
