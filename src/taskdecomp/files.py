"""Writing result files so that a failure never leaves a partial one.

Holds:
    write_atomically -- ``write(tmp)`` into a temporary file beside ``path``, then rename.
    RunLock -- the lock of a run folder: one process at a time trains in it.
    named -- an operating-system error that names the file it was about.
    write_json -- the same for a JSON document.
    source_digest -- a hash of the source files of some of taskdecomp's packages, for cache
        keys that must change when the code that made an entry does.
    safe_slug -- a name from a data file made safe as part of a file name.
    size_limit -- a byte limit with its environment variable.
    read_document -- a JSON file of one of our formats, or the caller's error naming it.
"""

from __future__ import annotations

import contextlib
import errno
import functools
import hashlib
import json
import os
import re
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

__all__ = [
    "RunLock",
    "named",
    "read_document",
    "safe_slug",
    "size_limit",
    "source_digest",
    "write_atomically",
    "write_json",
]


def write_atomically(path: Path, write: Callable[[Path], object], overwrite: bool = True) -> None:
    """Call ``write(tmp_path)`` and move the result to ``path`` only if it succeeded.

    A link is followed (its target is written); a device or other special file is never
    replaced; without ``overwrite`` an existing file is not replaced either (FileExistsError).
    An operating-system error names ``path``.
    """
    path = Path(path)
    if path.is_symlink():
        path = Path(os.path.realpath(path))
    if path.exists() and not path.is_file():
        raise IsADirectoryError(errno.EISDIR, "not a regular file, never replaced", str(path))
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
        os.close(handle)
    except OSError as error:
        raise named(error, path) from error
    try:
        write(Path(tmp))
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes it private; results are for reading
        if overwrite:
            os.replace(tmp, path)
        else:
            os.link(tmp, path)  # fails if the path appeared meanwhile: nothing replaced
            os.unlink(tmp)
    except OSError as error:
        Path(tmp).unlink(missing_ok=True)
        raise named(error, path) from error
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def named(error: OSError, path: Path | str) -> OSError:
    """``error`` naming ``path`` if it names no file (a write's EFBIG, ENOSPC)."""
    if error.filename is not None:
        return error
    return type(error)(error.errno, error.strerror or str(error), str(path))


def write_json(path: Path, data, indent: int = 2, overwrite: bool = True) -> None:
    text = json.dumps(data, indent=indent) + "\n"
    write_atomically(path, lambda tmp: tmp.write_text(text), overwrite)


@functools.cache
def source_digest(*packages: str) -> str:
    """sha256 (20 hex digits) of every file under the named subpackages of taskdecomp
    (``"planner"``, ``"abstraction"``), by relative path and content."""
    root = Path(__file__).parent
    digest = hashlib.sha256()
    for package in sorted(packages):
        for path in sorted((root / package).rglob("*")):
            if path.is_file() and path.suffix in (".py", ".twl"):
                digest.update(str(path.relative_to(root)).encode())
                digest.update(path.read_bytes())
    return digest.hexdigest()[:20]


def safe_slug(name: str, limit: int = 40) -> str:
    """Letters, digits, '-' and '_' of ``name`` (others become '_'), at most ``limit``
    characters: never a path separator, never '..'.

    >>> safe_slug("../../escape/b")
    'escape_b'
    """
    slug = re.sub(r"[^A-Za-z0-9_-]+", "_", name).strip("_")
    return slug[:limit] or "scene"


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def size_limit(variable: str, default: int) -> int:
    """``$variable`` as a positive whole number, else ``default``."""
    value = os.environ.get(variable, "")
    return int(value) if value.isdigit() and int(value) > 0 else default


def read_document(path: Path, fmt: str, error: type[Exception], what: str, fix: str = "") -> dict:
    """The JSON mapping in ``path`` whose field 'format' is ``fmt``; else ``error`` saying
    the file is not a readable ``what`` JSON, or has another format (and ``fix``)."""
    from taskdecomp.inputs import InputError, read_json

    try:
        data = read_json(Path(path), what)
    except InputError as reason:
        raise error(str(reason)) from None
    if not isinstance(data, dict) or data.get("format") != fmt:
        raise error(f"{path}: field 'format' must be '{fmt}'" + (f"; {fix}" if fix else ""))
    return data


class RunLock:
    """An exclusive lock on a run folder (``.lock`` in it, holding the holder's pid),
    released when the process ends however it ends (a kill included): flock's."""

    NAME = ".lock"

    def __init__(self, folder: Path):
        self.folder = Path(folder)
        self.path = self.folder / self.NAME
        self.handle: int | None = None

    def acquire(self, wait: float = 2.0) -> bool:
        """Take the lock (making the folder if needed), waiting up to ``wait`` seconds (the
        worker processes of a killed holder end meanwhile); False if another holds it."""
        import fcntl

        self.folder.mkdir(parents=True, exist_ok=True)
        handle = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        deadline = time.monotonic() + wait
        while True:
            try:
                fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.monotonic() > deadline:
                    os.close(handle)
                    return False
                time.sleep(0.1)
        os.ftruncate(handle, 0)
        os.write(handle, f"{os.getpid()}\n".encode())
        self.handle = handle
        _HELD.add(handle)
        return True

    def holder(self) -> str:
        """The pid written by the holder ('?' if unreadable)."""
        try:
            return self.path.read_text().strip() or "?"
        except OSError:
            return "?"

    def release(self) -> None:
        if self.handle is not None:
            _HELD.discard(self.handle)
            os.close(self.handle)  # closing the last descriptor releases the lock
            self.handle = None


#: the descriptors of the locks this process holds: a forked child (a rollout worker)
#: closes its copies, so that the lock ends with its holder
_HELD: set[int] = set()


def _close_held_in_child() -> None:
    for handle in list(_HELD):
        with contextlib.suppress(OSError):
            os.close(handle)
    _HELD.clear()


os.register_at_fork(after_in_child=_close_held_in_child)
