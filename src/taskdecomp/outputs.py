"""The paths one command writes, checked together before any work starts.

Holds:
    OutputError -- an output path refused (exit 2, nothing written).
    Outputs -- one command's outputs: files, folders of named files (``plan --pddl``),
        report folders and runs folders, each claimed once. Refused: a folder where a file
        goes, a device node or other special file (never replaced, even with ``--force``),
        an existing file without ``--force``, a folder this command reads from or one above
        it, a dangling symbolic link, a folder that cannot be written, two outputs of one
        command on the same path.
    REPORT_FILES, report_folder_state -- the files a report writes, and what an existing
        folder is to a report: new, empty, a report's (only those files in it) or foreign.

Every file is then written by :func:`taskdecomp.files.write_atomically` (a temporary file
renamed over the path, never a partial file); without ``--force`` it refuses to replace a
file that appeared since the check.
"""

from __future__ import annotations

import os
import stat
from collections.abc import Iterable
from pathlib import Path

from taskdecomp.errors import TaskdecompError

__all__ = ["REPORT_FILES", "OutputError", "Outputs", "report_folder_state"]

#: every file ``report`` writes (report.md marks a folder as a report's)
REPORT_FILES = frozenset(
    {
        "report.md", "table.md", "table.json", "return.png", "success.png", "aggregate.md",
        "profile.png", "scaling.md", "scaling.png", "stability.md", "undone.md",
        "greedy.png", "kept.md", "agent.gif",
    }
)  # fmt: skip


class OutputError(TaskdecompError):
    """An output path that would lose or mix data: refused before any work."""


def report_folder_state(path: Path) -> str:
    """'new' (no such folder), 'empty', 'report' (report.md and only a report's files in
    it) or 'foreign' (anything else, a file included)."""
    if not path.exists() and not path.is_symlink():
        return "new"
    if not path.is_dir():
        return "foreign"
    names = {p.name for p in path.iterdir()}
    if not names:
        return "empty"
    return "report" if "report.md" in names and names <= REPORT_FILES else "foreign"


def _special(path: Path) -> bool:
    """An existing path that is neither a regular file nor a folder (a device, a FIFO)."""
    try:
        mode = path.stat().st_mode
    except OSError:
        return False
    return not (stat.S_ISREG(mode) or stat.S_ISDIR(mode))


def _inside(path: Path, folder: Path) -> bool:
    return path == folder or folder in path.parents


class Outputs:
    """The outputs of one command. ``reads``: the files and folders it reads (a scene file,
    a runs folder), which no output may be or hold."""

    def __init__(self, force: bool = False, reads: Iterable[tuple[str, str | Path]] = ()):
        self.force = force
        self.reads = [(flag, Path(p).resolve()) for flag, p in reads if p]
        self.claimed: list[tuple[Path, str, bool]] = []  # (resolved path, flag, a folder)

    def file(self, text: str | Path | None, flag: str) -> Path | None:
        """A file to write (None for None)."""
        if text is None:
            return None
        path = Path(text)
        self._common(path, flag)
        if path.is_dir():
            raise OutputError(f"{flag} {path} is a folder; give the path of a file")
        if path.exists() and not self.force:
            raise OutputError(
                f"{flag} {path} exists; choose another path or pass --force to replace it"
            )
        self._claim(path, flag, folder=False)
        self._writable(path.parent, path, flag)
        return path

    def files_in(self, text: str, names: Iterable[str], flag: str) -> Path:
        """A folder (existing or not) into which files ``names`` go, each checked as a file;
        nothing else in it is touched."""
        folder = self.folder(text, flag, claim=False)
        for name in names:
            self.file(folder / name, f"{flag} {folder}:")
        return folder

    def folder(self, text: str | Path, flag: str, claim: bool = True) -> Path:
        """A folder that files go into, made if missing; ``claim``: this output's alone (no
        other output in it, none of what the command reads); else a folder that outputs are
        only added to (a runs folder)."""
        path = Path(text)
        if str(text) == "":
            raise OutputError(f"{flag} is empty; give a folder")
        self._common(path, flag, reads=claim)  # a folder only added to holds what it holds
        if path.exists() and not path.is_dir():
            raise OutputError(f"{flag} {path} is a file, not a folder; choose another path")
        if claim:
            self._claim(path, flag, folder=True)
        self._writable(path if path.exists() else path.parent, path, flag)
        return path

    def report_folder(self, text: str | Path, flag: str) -> Path:
        """A report's folder: new, empty or a report's; another folder only with ``--force``
        (then only the report's files in it are replaced, nothing else touched)."""
        path = self.folder(text, flag)
        state = report_folder_state(path)
        if state == "foreign" and not self.force:
            others = sorted(p.name for p in path.iterdir() if p.name not in REPORT_FILES)
            raise OutputError(
                f"{flag} {path} holds files that are not a report's ({', '.join(others[:3])}"
                f"{', ...' if len(others) > 3 else ''}); choose a new or empty folder, or pass "
                "--force to write the report's files into it (nothing else is touched)"
            )
        return path

    def _common(self, path: Path, flag: str, reads: bool = True) -> None:
        if path.is_symlink() and not path.exists():
            raise OutputError(
                f"{flag} {path} is a link to {os.readlink(path)}, which does not exist; "
                "make what it names or give another path"
            )
        if _special(path):
            raise OutputError(
                f"{flag} {path} is a device or another special file, not a regular file; "
                "give the path of a file (it is never replaced, with --force neither)"
            )
        resolved = path.resolve()
        for read_flag, read in self.reads if reads else ():
            if _inside(read, resolved):
                what = "is" if read == resolved else "holds"
                raise OutputError(
                    f"{flag} {path} {what} {read_flag} {read}, which this command reads; "
                    "choose another path"
                )

    def _claim(self, path: Path, flag: str, folder: bool) -> None:
        resolved = path.resolve()
        for other, other_flag, other_folder in self.claimed:
            if (
                other == resolved
                or (other_folder and _inside(resolved, other))
                or (folder and _inside(other, resolved))
            ):
                raise OutputError(
                    f"{flag} {path} and {other_flag} name the same path; give each output its own"
                )
        self.claimed.append((resolved, flag, folder))

    @staticmethod
    def _writable(start: Path, path: Path, flag: str) -> None:
        base = start.absolute()
        while not base.exists():
            if base.is_symlink():
                raise OutputError(
                    f"{flag} {path}: {base} is a link to {os.readlink(base)}, which does not "
                    "exist; make what it names or give another path"
                )
            base = base.parent
        if not base.is_dir():
            raise OutputError(f"{flag} {path}: {base} is a file, not a folder; choose another path")
        if not os.access(base, os.W_OK | os.X_OK):
            raise OutputError(f"{flag} {path}: cannot write in {base}; choose another path")
