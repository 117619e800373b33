"""The page's scene and the scene file's text, both ways, and the loader's verdict on it.

Holds:
    model_of_text -- a scene file's text -> the page's model (a JSON object: name,
        description, map rows, rooms, objects, agent and the other fields as they are).
    text_of_model -- the page's model -> a scene file's text, in the bundled scenes' format
        (the map as a block, each room and object on one line).
    check_model -- the model's text and the loader's Scene, or its SceneError as a dict
        (file, line, field, problem, fix) for the page to show at the field it names.
    scene_of_text -- the text parsed by the loader, the last few kept by their text.

The page never writes YAML itself: every edit goes through ``text_of_model`` and the same
loader as ``taskdecomp scenes``, so what the page shows as valid loads from the command line.
"""

from __future__ import annotations

import hashlib
import re
from collections import OrderedDict
from pathlib import Path
from typing import Any

import yaml

from taskdecomp.scene import Scene, SceneError, parse_scene
from taskdecomp.scene.limits import SceneLoader, check_size

__all__ = [
    "ModelError",
    "check_model",
    "error_dict",
    "model_of_text",
    "page_message",
    "scene_of_text",
    "text_of_model",
]

#: the scene file's fields in the order the bundled scenes write them
ORDER = ("name", "description", "map", "rooms", "objects", "agent", "task", "spec")
_KEPT = 32
_scenes: OrderedDict[str, Scene] = OrderedDict()


class ModelError(ValueError):
    """The page sent something that is not a scene model (a bug of the page, or a forged
    request): answered 422 with this message."""


def _flow(value: Any) -> str:
    """One YAML value on one line (a mapping or list in flow style)."""
    text = yaml.safe_dump(value, default_flow_style=True, sort_keys=False, width=10**9,
                          allow_unicode=True)  # fmt: skip
    return text.removesuffix("\n...\n").strip()


def _key(name: Any) -> str:
    return _flow(str(name))


def model_of_text(text: str, file: str = "<text>") -> dict[str, Any]:
    """The page's model of a scene file's text (checked by the loader first).

    Raises:
        SceneError: the text is not a scene the loader accepts.
    """
    scene_of_text(text, file)
    data = yaml.load(text, Loader=SceneLoader)
    rows = str(data.get("map", "")).rstrip("\n").split("\n")
    model: dict[str, Any] = {
        "name": str(data.get("name", "")),
        "description": str(data.get("description", "")),
        "rows": rows,
        "rooms": {str(k): list(v) for k, v in (data.get("rooms") or {}).items()},
        "objects": {str(k): dict(v) for k, v in (data.get("objects") or {}).items()},
        "agent": dict(data.get("agent") or {"direction": "random"}),
    }
    for field in ("task", "spec"):
        if data.get(field) is not None:
            model[field] = data[field]
    return model


def _check_shape(model: Any) -> None:
    if not isinstance(model, dict):
        raise ModelError("the scene is a JSON object")
    rows = model.get("rows")
    if not isinstance(rows, list) or not all(isinstance(r, str) for r in rows):
        raise ModelError("rows: a list of the map's rows as text")
    for field in ("rooms", "objects", "agent"):
        if not isinstance(model.get(field, {}), dict):
            raise ModelError(f"{field}: a JSON object")
    extra = set(model) - {"name", "description", "rows", "rooms", "objects", "agent", "task",
                          "spec"}  # fmt: skip
    if extra:
        raise ModelError(f"unknown fields {', '.join(sorted(extra))}")


def text_of_model(model: Any) -> str:
    """The scene file of the page's model, in the bundled scenes' format.

    >>> print(text_of_model({"name": "a", "rows": ["###", "#@#", "###"],
    ...     "rooms": {"hall": [1, 1]}, "objects": {}, "agent": {"direction": "east"}}), end="")
    # a.yaml: drawn in taskdecomp serve
    name: a
    description: ''
    map: |
      ###
      #@#
      ###
    rooms:
      hall: [1, 1]
    agent: {direction: east}
    """
    _check_shape(model)
    name = str(model.get("name") or "scene")
    lines = [f"# {name}.yaml: drawn in taskdecomp serve"]
    lines.append(f"name: {_flow(name)}")
    lines.append(f"description: {_flow(str(model.get('description') or ''))}")
    lines.append("map: |")
    lines += [f"  {row}" for row in model["rows"]]
    for field in ("rooms", "objects"):
        entries = model.get(field) or {}
        if entries:
            lines.append(f"{field}:")
            for key, value in entries.items():
                if isinstance(value, dict):  # the page's empty fields are left out
                    value = {k: v for k, v in value.items() if v not in (None, "")}
                lines.append(f"  {_key(key)}: {_flow(value)}")
    for field in ("agent", "task", "spec"):
        if model.get(field) not in (None, "", {}):
            lines.append(f"{field}: {_flow(model[field])}")
    return "\n".join(lines) + "\n"


def scene_of_text(text: str, file: str = "<text>") -> Scene:
    """The loader's Scene of the text (its SceneError raised), kept for the next request."""
    check_size(len(text.encode("utf-8", "replace")), file)
    digest = hashlib.sha256(f"{file}\0{text}".encode()).hexdigest()
    scene = _scenes.get(digest)
    if scene is None:
        # the loader names the file in its messages
        scene = parse_scene(text, source=None if file == "<text>" else Path(file))
        _scenes[digest] = scene
        while len(_scenes) > _KEPT:
            _scenes.popitem(last=False)
    else:
        _scenes.move_to_end(digest)
    return scene


def page_message(message: str) -> str:
    """A message as the page says it: "line 18:" for the page's own text (no "<text>:18:"),
    and a click on a suggestion instead of the command line's --yes."""
    message = re.sub(r"<text>:(\d+):", r"line \1:", message).replace("<text>: ", "")
    return message.replace(
        "Pass --yes to accept the suggestions.", "Click a suggestion to accept it."
    )


def error_dict(error: SceneError) -> dict[str, Any]:
    return {
        "file": error.file,
        "line": error.line,
        "field": error.field,
        "problem": error.problem,
        "fix": error.fix,
        "message": page_message(str(error)),
    }


def check_model(model: Any, file: str = "<text>") -> tuple[str, Scene | None, dict | None]:
    """The model's text, and its Scene or the loader's error (as a dict)."""
    text = text_of_model(model)
    try:
        return text, scene_of_text(text, file), None
    except SceneError as error:
        return text, None, error_dict(error)
