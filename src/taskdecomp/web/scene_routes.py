"""The home's routes: the bundled and saved scenes, the loader's check as the page types, the
map as ``taskdecomp show`` draws it, uploads and saves.

Holds:
    router -- ``/api/meta`` and ``/api/s/{session}/...``: scenes, scene, validate, render,
        upload, save.
    MAX_UPLOAD -- the largest upload read (the loader's own size limit applies below it).

Nothing is written but by ``save``, and only a scene the loader accepts, into the page's
own ``scenes/`` folder; an upload is read into memory, checked and handed back to the page.
"""

from __future__ import annotations

import io
import threading
from typing import Any

from fastapi import APIRouter, Body, Request, UploadFile
from fastapi.responses import JSONResponse, PlainTextResponse, Response

from taskdecomp.files import write_atomically
from taskdecomp.scene import COLORS, DIRECTIONS, KINDS, SceneError, bundled_scenes
from taskdecomp.scene.limits import MAX_BYTES
from taskdecomp.scene.loader import scene_text
from taskdecomp.web.scene_text import (
    ModelError,
    check_model,
    error_dict,
    model_of_text,
    scene_of_text,
)

__all__ = ["MAX_UPLOAD", "router"]

router = APIRouter()
MAX_UPLOAD = MAX_BYTES
_render_lock = threading.Lock()


def _session(request: Request, session: str):
    return request.app.state.workspace.session(session)


def _bad_model(error: ModelError) -> JSONResponse:
    return JSONResponse({"detail": str(error)}, status_code=422)


@router.get("/api/meta")
def meta() -> dict:
    """What the page's panels offer: kinds (with what each allows), colours, directions."""
    kinds = {
        name: {
            "movable": k.movable,
            "holds": k.holds,
            "door": k.door,
            "states": list(k.states),
            "color": k.color,
            "opens": k.opens,
        }  # fmt: skip
        for name, k in KINDS.items()
    }
    return {"kinds": kinds, "colors": list(COLORS), "directions": ["random", *DIRECTIONS]}


def summary(scene) -> dict:
    """What the page draws beside the map: each object's cells and each room's cells."""
    return {
        "width": scene.width,
        "height": scene.height,
        "label": scene.label,
        "rooms": [{"name": r.name, "cells": sorted(r.cells)} for r in scene.rooms],
        "objects": [
            {
                "name": o.name,
                "kind": o.kind,
                "color": o.color,
                "state": o.state,
                "cells": list(o.covers),
                "holder": o.holder,
                "relation": o.relation,
                "letter": o.letter,
            }  # fmt: skip
            for o in scene.objects
        ],
        "agent": list(scene.agent_cell),
    }


@router.get("/api/s/{session}/scenes")
def scenes(request: Request, session: str) -> dict:
    own = _session(request, session)
    saved = sorted(p.stem for p in own.scenes.glob("*.yaml"))
    listed = []
    for name in bundled_scenes():
        scene = scene_of_text(scene_text(name), name)
        listed.append({"name": name, "description": scene.description})
    return {"bundled": listed, "saved": saved}


@router.get("/api/s/{session}/scene")
def scene(request: Request, session: str, name: str, source: str = "bundled"):
    own = _session(request, session)
    if source == "bundled":
        if name not in bundled_scenes():
            return JSONResponse({"detail": f"no bundled scene {name!r}"}, status_code=404)
        text, file = scene_text(name), f"{name}.yaml"
    else:
        path = own.scene_path(name)
        if not path.is_file():
            return JSONResponse({"detail": f"no saved scene {name!r}"}, status_code=404)
        text, file = path.read_text(encoding="utf-8"), path.name
    try:
        return {"ok": True, "model": model_of_text(text, file), "text": text}
    except SceneError as error:  # a saved file edited by hand since
        return {"ok": False, "error": error_dict(error), "text": text}


@router.post("/api/s/{session}/validate")
def validate(request: Request, session: str, model: Any = Body(...)):  # noqa: B008
    """The loader's verdict on the page's scene, as the user types (the page waits for a
    pause in the typing before asking)."""
    _session(request, session)
    try:
        text, checked, error = check_model(model)
    except ModelError as bad:
        return _bad_model(bad)
    return {
        "ok": error is None,
        "text": text,
        "error": error,
        "scene": summary(checked) if checked is not None else None,
    }


@router.post("/api/s/{session}/render")
def render(request: Request, session: str, model: Any = Body(...), tile: int = 32):  # noqa: B008
    """The map as ``taskdecomp show`` draws it (PNG), for a scene the loader accepts."""
    from PIL import Image

    from taskdecomp.simulator import make_env

    _session(request, session)
    try:
        _, checked, error = check_model(model)
    except ModelError as bad:
        return _bad_model(bad)
    if checked is None:
        return JSONResponse({"error": error}, status_code=422)
    tile = max(8, min(tile, 64))
    task = _drawing_task(checked)
    if checked.task is None and task is None:  # the simulator needs a task to start
        return {"ok": False, "why": "the simulator draws a scene with a thing and a holder"}
    with _render_lock:
        env = make_env(checked, task=task, render_mode="rgb_array")
        env.reset(seed=1)
        frame = env.get_full_render(highlight=False, tile_size=tile)
        env.close()
    buffer = io.BytesIO()
    Image.fromarray(frame).save(buffer, format="PNG")
    return Response(buffer.getvalue(), media_type="image/png")


def _drawing_task(scene):
    """A task to start the simulator with, for a scene without its own default: the first
    thing on the first holder (the drawing does not show the task)."""
    from taskdecomp.errors import TaskdecompError
    from taskdecomp.task.model import make_task

    if scene.task is not None:
        return None
    thing = next((o for o in scene.objects if o.is_movable), None)
    holder = next((o for o in scene.holders if thing and o.name != thing.holder), None)
    if thing is None or holder is None:
        return None
    try:
        return make_task(scene, thing.name, holder.name, scene.room_of(holder.cell) or "")
    except TaskdecompError:
        return None


@router.post("/api/s/{session}/upload")
async def upload(request: Request, session: str, file: UploadFile):
    """A scene file from the user's disk: at most MAX_UPLOAD bytes, checked by the loader,
    handed back as the page's model. Nothing is written. A file refused is an answer of
    its own ({ok: false, error}), not an HTTP error: the page shows it at the upload."""
    _session(request, session)
    name = (file.filename or "upload.yaml").rsplit("/", 1)[-1]
    data = await file.read(MAX_UPLOAD + 1)
    if len(data) > MAX_UPLOAD:
        problem = f"{name}: the file is over {MAX_UPLOAD:,} bytes; a scene file is far smaller"
        return {"ok": False, "error": {"message": problem, "field": None, "line": None}}
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        message = f"{name}: not a text file (UTF-8); a scene file is YAML text"
        return {"ok": False, "error": {"message": message, "field": None, "line": None}}
    try:
        return {"ok": True, "model": model_of_text(text, name), "text": text}
    except SceneError as error:
        return {"ok": False, "error": error_dict(error)}


@router.post("/api/s/{session}/save")
def save(request: Request, session: str, body: Any = Body(...)):  # noqa: B008
    """Write the scene (when the loader accepts it) to the page's ``scenes/NAME.yaml``."""
    own = _session(request, session)
    if not isinstance(body, dict) or not isinstance(body.get("name"), str):
        return JSONResponse({"detail": "give {name, model}"}, status_code=422)
    try:
        text, checked, error = check_model(body.get("model"))
    except ModelError as bad:
        return _bad_model(bad)
    if checked is None:
        return {"ok": False, "error": error}
    path = own.scene_path(body["name"])
    write_atomically(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))
    return {
        "ok": True,
        "saved": path.stem,
        "file": f"scenes/{path.name}",
        "bytes": len(text.encode()),
    }


@router.get("/api/s/{session}/saved/{name}")
def saved_text(request: Request, session: str, name: str):
    path = _session(request, session).scene_path(name)
    if not path.is_file():
        return JSONResponse({"detail": f"no saved scene {name!r}"}, status_code=404)
    return PlainTextResponse(path.read_text(encoding="utf-8"), media_type="text/yaml")
