"""The web app of ``taskdecomp serve``: the page, its static files and the API routes.

Holds:
    create_app -- a FastAPI app over a folder (the pages' sessions live in it), with the job
        queue started and stopped by the app's lifespan.
    MAX_BODY -- the largest request body read (an upload, a scene sent to be checked).
"""

from __future__ import annotations

from contextlib import asynccontextmanager
from importlib import resources
from pathlib import Path

from fastapi import FastAPI, Request
from fastapi.responses import FileResponse, JSONResponse
from fastapi.staticfiles import StaticFiles

from taskdecomp.web import command_routes, run_routes, scene_routes
from taskdecomp.web.jobs import Jobs
from taskdecomp.web.sessions import Workspace

__all__ = ["MAX_BODY", "create_app"]

MAX_BODY = scene_routes.MAX_UPLOAD + 64_000


def static_folder() -> Path:
    return Path(str(resources.files("taskdecomp.web") / "static"))


def create_app(root: str | Path, run_jobs: bool = True) -> FastAPI:
    """The app over ``root``; ``run_jobs=False`` leaves the queue's thread out (jobs start
    when submitted or when ``app.state.jobs.step()`` is called)."""
    workspace = Workspace(Path(root))
    jobs = Jobs(workspace)

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        if run_jobs:
            jobs.start()
        try:
            yield
        finally:
            jobs.shutdown()

    app = FastAPI(title="taskdecomp", lifespan=lifespan, docs_url=None, redoc_url=None)
    app.state.workspace = workspace
    app.state.jobs = jobs

    @app.middleware("http")
    async def limit_body(request: Request, call_next):
        length = request.headers.get("content-length")
        if length is None and request.method == "POST":  # a body sent in chunks, unbounded
            message = "a request with a body must say its length (Content-Length)"
            return JSONResponse({"error": {"message": message}}, status_code=411)
        if length is not None and (not length.isdigit() or int(length) > MAX_BODY):
            message = f"the request is over {MAX_BODY:,} bytes; a scene file is far smaller"
            return JSONResponse({"error": {"message": message}}, status_code=413)
        return await call_next(request)

    for module in (scene_routes, command_routes, run_routes):
        app.include_router(module.router)
    folder = static_folder()
    app.mount("/static", StaticFiles(directory=folder), name="static")

    @app.get("/", include_in_schema=False)
    def index() -> FileResponse:
        return FileResponse(folder / "index.html", media_type="text/html")

    @app.get("/favicon.ico", include_in_schema=False)
    def favicon() -> FileResponse:
        return FileResponse(folder / "favicon.svg", media_type="image/svg+xml")

    return app
