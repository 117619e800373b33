"""The verbs people use for placing and taking things, kept as data (docs/commands.md lists them).

Holds:
    PLACE_VERBS -- verbs that move a thing somewhere: with "in" or "on" alone, the place is
        where the thing goes ("shove the apple in the fridge").
    TAKE_VERBS -- verbs that pick a thing up: with "in" or "on" alone, the place says where the
        thing is ("take the apple in the fridge"); with "to", "into" or "onto" it goes there.
    STEP_VERBS -- a step of any plan (go, open, unlock): never an objective.
    gerund -- "put" -> "putting", "move" -> "moving": the form in -ing of each verb, read as
        the verb ("Start by putting the apple on the table", "mind moving the key?").

A verb of several words ("put back", "go get") is one phrase. To add a verb, add it to the list
it belongs to: its -ing form comes with it (an irregular one goes in ``_IRREGULAR``).
"""

from __future__ import annotations

__all__ = ["PLACE_VERBS", "STEP_VERBS", "TAKE_VERBS", "gerund"]

PLACE_VERBS = (
    "put", "place", "set", "lay", "leave", "stick", "drop", "store", "insert", "stash", "stow",
    "hang", "return", "move", "bring", "carry", "transfer", "deliver", "relocate", "shift",
    "keep", "toss", "throw", "pop", "plop", "position", "stuff", "slide", "load", "transport",
    "haul", "shove", "chuck", "rest", "deposit", "dump", "plonk", "plunk", "settle", "lug",
    "ferry", "park", "tuck", "prop", "perch", "lodge", "bung", "fling", "lob", "slip", "shelve",
    "stand",
    "put back", "place back", "set back", "go get", "go fetch", "go grab", "go take",
)  # fmt: skip

TAKE_VERBS = frozenset(
    [
        "take", "grab", "get", "pick", "fetch", "remove", "retrieve", "collect", "lift",
        "pull", "snatch", "obtain", "fish", "yank", "nab", "seize", "scoop", "pluck",
        "extract", "grasp",
    ]
)  # fmt: skip

STEP_VERBS = (
    "go", "walk", "head", "come", "open", "unlock", "enter", "approach", "visit", "find",
    "locate",
)  # fmt: skip

#: the -ing forms no rule gives
_IRREGULAR = {"lie": "lying", "visit": "visiting", "open": "opening", "enter": "entering",
              "deliver": "delivering", "transfer": "transferring", "position": "positioning",
              "ferry": "ferrying"}  # fmt: skip
_VOWELS = set("aeiou")


def gerund(verb: str) -> str:
    """The -ing form of a verb of one word or the first word of a phrase ("put back" ->
    "putting back")."""
    first, *rest = verb.split()
    if first in _IRREGULAR:
        form = _IRREGULAR[first]
    elif first.endswith("e") and not first.endswith(("ee", "ye", "oe")):
        form = first[:-1] + "ing"
    elif (
        len(first) <= 4
        and len(first) >= 3
        and first[-1] not in _VOWELS | set("wxy")
        and first[-2] in _VOWELS
        and first[-3] not in _VOWELS
    ):
        form = first + first[-1] + "ing"  # put -> putting, drop -> dropping
    else:
        form = first + "ing"
    return " ".join([form, *rest])
