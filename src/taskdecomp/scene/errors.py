"""Scene-file errors: each names the file, the line and the field at fault and the fix.

Holds:
    SceneError -- the base, with ``file``, ``line``, ``field``, ``problem`` and ``fix``.
    SceneSyntaxError, SceneFieldError, SceneMapError, SceneRoomError, SceneObjectError --
        the ways a scene file can be wrong.
    did_you_mean -- the fix for a word that is not one of the choices.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable

from taskdecomp.inputs import InputError

__all__ = [
    "SceneError",
    "SceneFieldError",
    "SceneMapError",
    "SceneObjectError",
    "SceneRoomError",
    "SceneSyntaxError",
    "did_you_mean",
]


class SceneError(InputError):
    """A scene file that cannot be used, with the place at fault and how to fix it: its
    ``file``, ``line``, ``field``, ``problem`` and ``fix`` (see InputError)."""


class SceneSyntaxError(SceneError):
    """The file is not YAML, or not a mapping of fields."""


class SceneFieldError(SceneError):
    """A field is unknown, missing, duplicated or has a value of the wrong type."""


class SceneMapError(SceneError):
    """The ASCII map is ragged, open, has an unknown letter or a wrong agent count."""


class SceneRoomError(SceneError):
    """Rooms are unnamed, named twice, or named by a cell outside every room."""


class SceneObjectError(SceneError):
    """An object has an unknown kind or colour, a wrong state, placement or contents."""


def did_you_mean(word: str, choices: Iterable[str]) -> str:
    """'Did you mean 'x'? Allowed: ...' (or only the list when nothing is close)."""
    choices = list(choices)
    close = difflib.get_close_matches(str(word), choices, n=1, cutoff=0.6)
    listing = ", ".join(choices)
    return f"Did you mean '{close[0]}'? Allowed: {listing}" if close else f"Allowed: {listing}"
