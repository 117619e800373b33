"""Each page's own folder under the server's folder, and the only paths the server touches.

Holds:
    Workspace -- the server's folder: ``sessions/<id>/`` per page (its scenes, runs, jobs,
        reports, episodes), made on first use.
    Session -- one page's folder and the paths in it: a name from the page becomes a path
        only through ``scene_path`` and ``inside``, checked to stay inside.
    SESSION_ID -- what a page's id looks like (32 hex digits the page draws at random).

A page keeps its id in the browser tab's session storage: a reload keeps it (and the page
finds its runs again), a second tab or browser draws its own, and no page can name another's
folder without its id. Nothing outside ``sessions/`` is ever read or written from a request.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from fastapi import HTTPException

from taskdecomp.files import safe_slug

__all__ = ["SESSION_ID", "Session", "Workspace"]

SESSION_ID = re.compile(r"^[0-9a-f]{32}$")


@dataclass(frozen=True)
class Session:
    folder: Path

    @property
    def id(self) -> str:
        return self.folder.name

    def sub(self, name: str) -> Path:
        path = self.folder / name
        path.mkdir(parents=True, exist_ok=True)
        return path

    @property
    def scenes(self) -> Path:
        return self.sub("scenes")

    @property
    def runs(self) -> Path:
        return self.sub("runs")

    @property
    def jobs(self) -> Path:
        return self.sub("jobs")

    def scene_path(self, name: str) -> Path:
        """The saved scene ``name`` (a slug of it, ``.yaml``) in this session's folder."""
        return self.inside(self.scenes, f"{safe_slug(name.removesuffix('.yaml'))}.yaml")

    def inside(self, base: Path, name: str) -> Path:
        path = (base / name).resolve()
        if not path.is_relative_to(base.resolve()) or path == base.resolve():
            raise HTTPException(404, f"{name!r} is not in this page's folder")
        return path


class Workspace:
    """The server's folder; ``session(id)`` the folder of one page."""

    def __init__(self, root: Path) -> None:
        self.root = Path(root).resolve()
        (self.root / "sessions").mkdir(parents=True, exist_ok=True)

    def session(self, session_id: str) -> Session:
        if not SESSION_ID.match(session_id):
            raise HTTPException(404, "no such page session (an id is 32 hex digits)")
        folder = self.root / "sessions" / session_id
        folder.mkdir(exist_ok=True)
        return Session(folder)

    def sessions(self) -> list[Session]:
        return [
            Session(p)
            for p in sorted((self.root / "sessions").iterdir())
            if p.is_dir() and SESSION_ID.match(p.name)
        ]
