"""Training's routes: start a run with a preset, its progress and success curve live, stop and
resume it, a report and an episode of its policy; every one a job of :mod:`jobs`.

Holds:
    router -- ``/api/presets``; ``/api/s/{session}/train``, ``jobs``, ``jobs/events`` (the
        jobs and their curves as server-sent events), ``jobs/{id}/stop|resume|report|
        episode``, ``reports/{id}/{file}``, ``episodes/{id}``.
    progress -- a training's curve from its run folder's log.csv (frames, success, return).

A training trains on a copy of the page's scene written to ``scenes/`` when it starts (the
run's identity is a digest of that file, so its resume finds the same run), in
``runs/<job>/``; ``taskdecomp train`` itself writes the run, checkpoints and log.
"""

from __future__ import annotations

import asyncio
import csv
import json
import uuid
from pathlib import Path
from typing import Any

from fastapi import APIRouter, Body, Request
from fastapi.responses import FileResponse, JSONResponse
from sse_starlette.sse import EventSourceResponse

from taskdecomp.files import write_atomically
from taskdecomp.web.scene_text import ModelError, check_model
from taskdecomp.web.sessions import Session

__all__ = ["progress", "router"]

router = APIRouter()
MAX_FRAMES = 10_000_000
_FILES = {".png": "image/png", ".gif": "image/gif", ".md": "text/markdown", ".json": None}


def _own(request: Request, session: str) -> tuple[Session, Any]:
    return request.app.state.workspace.session(session), request.app.state.jobs


@router.get("/api/presets")
def presets() -> dict:
    from taskdecomp.train.presets import DEFAULT_PRESET, PRESETS

    return {"default": DEFAULT_PRESET, "presets": {k: p.text for k, p in PRESETS.items()}}


def run_folder(job) -> Path | None:
    runs = Path(job.info.get("runs", ""))
    found = [p for p in runs.glob("*") if (p / "config.json").is_file()] if runs.is_dir() else []
    return found[0] if found else None


def _number(text: str | None) -> float | None:
    return float(text) if text else None


def progress(run: Path | None) -> dict:
    """The run's curve (a point per update) and where it stands."""
    if run is None:
        return {"frames": 0, "total": None, "points": []}
    config = json.loads((run / "config.json").read_text())
    points = []
    log = run / "log.csv"
    if log.is_file():
        with log.open(newline="") as handle:
            for row in csv.DictReader(handle):
                if None in row.values():
                    continue  # a row being written
                try:  # an update in which no episode ended has no success rate or return
                    points.append([int(row["frames"]), _number(row["success_rate"]),
                                   _number(row["return_mean"])])  # fmt: skip
                except (KeyError, ValueError, TypeError):
                    continue  # a row being written
    return {
        "run": run.name,
        "frames": points[-1][0] if points else 0,
        "total": config.get("frames"),
        "points": points,
        "checkpoint": (run / "checkpoint.json").is_file(),
        "finished": (run / "summary.json").is_file(),
    }


def describe(session: Session, jobs, job) -> dict:
    item = {k: getattr(job, k) for k in ("id", "kind", "label", "state", "created", "resume")}
    item["info"] = {k: v for k, v in job.info.items() if k != "runs"}
    if job.kind == "train":
        item["progress"] = progress(run_folder(job))
    if job.state == "failed":
        lines = [line for line in jobs.output(session, job).splitlines() if line.strip()]
        item["error"] = lines[-1] if lines else "the job ended without a word"
    return item


@router.post("/api/s/{session}/train")
def train(request: Request, session: str, body: Any = Body(...)):  # noqa: B008
    from taskdecomp.train.presets import PRESETS

    own, jobs = _own(request, session)
    if not isinstance(body, dict):
        return JSONResponse({"detail": "give {model, preset, frames, command}"}, 422)
    preset, frames, command = body.get("preset"), body.get("frames"), body.get("command")
    if preset not in PRESETS:
        return {"ok": False, "message": f"no preset {preset!r}; the presets: {', '.join(PRESETS)}"}
    if not isinstance(frames, int) or not 1 <= frames <= MAX_FRAMES:
        return {"ok": False, "message": f"frames: a whole number from 1 to {MAX_FRAMES:,}"}
    try:
        text, scene, error = check_model(body.get("model"))
    except ModelError as bad:
        return JSONResponse({"detail": str(bad)}, 422)
    if scene is None:
        message = error["message"] if error else "no scene"
        return {"ok": False, "message": f"the scene is not valid yet: {message}"}
    job_id = uuid.uuid4().hex[:12]
    path = own.scene_path(f"train-{job_id}")
    write_atomically(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))
    runs = own.runs / job_id
    argv = ["-m", "taskdecomp.cli", "train", "--preset", preset, "--scene", str(path),
            "--frames", str(frames), "--runs-dir", str(runs), "--no-progress", "--yes"]  # fmt: skip
    for setting in ("save_interval", "eval_episodes"):  # checked by train, as flags
        if isinstance(body.get(setting), int) and body[setting] > 0:
            argv += ["--" + setting.replace("_", "-"), str(body[setting])]
    if isinstance(command, str) and command.strip():
        argv += ["--task", command.strip()]
    label = f"{scene.name}: {command.strip() if command else 'the scene task'} ({preset}, " \
            f"{frames:,} frames)"  # fmt: skip
    job = jobs.submit(own, "train", argv, label, {"runs": str(runs), "scene": scene.name},
                      job_id=job_id)  # fmt: skip
    return {"ok": True, "job": describe(own, jobs, job)}


@router.get("/api/s/{session}/jobs")
def list_jobs(request: Request, session: str) -> dict:
    own, jobs = _own(request, session)
    return {"jobs": [describe(own, jobs, job) for job in jobs.all(own)]}


@router.get("/api/s/{session}/jobs/events")
async def job_events(request: Request, session: str):
    """The page's jobs, sent again whenever one changes (a new point on a curve too)."""
    own, jobs = _own(request, session)

    async def events():
        last = None
        while True:
            listed = await asyncio.to_thread(lambda: [describe(own, jobs, j)
                                                      for j in jobs.all(own)])  # fmt: skip
            text = json.dumps({"jobs": listed})
            if text != last:
                last = text
                yield {"event": "jobs", "data": text}
            await asyncio.sleep(0.5)

    return EventSourceResponse(events(), ping=10)


def _job(request: Request, session: str, job_id: str):
    own, jobs = _own(request, session)
    job = jobs.read(own, job_id) if job_id.isalnum() else None
    return own, jobs, job


@router.post("/api/s/{session}/jobs/{job_id}/{action}")
def act(request: Request, session: str, job_id: str, action: str):
    own, jobs, job = _job(request, session, job_id)
    if job is None:
        return JSONResponse({"detail": f"no job {job_id!r}"}, status_code=404)
    if action == "stop":
        job = jobs.cancel(own, job_id)
    elif action == "resume":
        job = jobs.resume(own, job_id)
    elif action in ("report", "episode") and job.kind == "train":
        run = run_folder(job)
        if run is None or not (run / "model.zip").is_file():
            return {"ok": False, "message": "the run has no policy yet; let it finish first"}
        new_id = uuid.uuid4().hex[:12]
        if action == "report":
            out = own.sub("reports") / new_id
            argv = ["-m", "taskdecomp.cli", "report", str(run.parent), "--out", str(out)]
            info = {"of": job_id, "folder": new_id}
        else:
            out = own.sub("episodes") / f"{new_id}.json"
            argv = ["-m", "taskdecomp.web.episode", str(run), str(out)]
            info = {"of": job_id}
        job = jobs.submit(own, action, argv, f"{action} of {job.label}", info, job_id=new_id)
    else:
        return JSONResponse({"detail": f"no action {action!r} for a {job.kind}"}, 404)
    assert job is not None
    return {"ok": True, "job": describe(own, jobs, job)}


@router.get("/api/s/{session}/reports/{job_id}/{name}")
def report_file(request: Request, session: str, job_id: str, name: str):
    own = request.app.state.workspace.session(session)
    if not job_id.isalnum():
        return JSONResponse({"detail": "no such report"}, status_code=404)
    folder = own.sub("reports") / job_id
    path = own.inside(folder, name)
    if path.suffix not in _FILES or not path.is_file():
        return JSONResponse({"detail": f"no file {name!r} in the report"}, status_code=404)
    return FileResponse(path, media_type=_FILES[path.suffix])


@router.get("/api/s/{session}/reports/{job_id}")
def report_files(request: Request, session: str, job_id: str):
    own = request.app.state.workspace.session(session)
    folder = own.sub("reports") / job_id if job_id.isalnum() else None
    if folder is None or not folder.is_dir():
        return JSONResponse({"detail": "no such report"}, status_code=404)
    files = sorted(p.name for p in folder.iterdir() if p.suffix in _FILES)
    markdown = (folder / "report.md").read_text() if (folder / "report.md").is_file() else ""
    return {"files": files, "markdown": markdown}


@router.get("/api/s/{session}/episodes/{job_id}")
def episode(request: Request, session: str, job_id: str):
    own = request.app.state.workspace.session(session)
    path = own.inside(own.sub("episodes"), f"{job_id}.json") if job_id.isalnum() else None
    if path is None or not path.is_file():
        return JSONResponse({"detail": "no such episode (yet)"}, status_code=404)
    return FileResponse(path, media_type="application/json")
