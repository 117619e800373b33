"""The cache folder and its entries, every one read through one checked loader.

Holds:
    cache_root -- $TASKDECOMP_CACHE, else ~/.cache/taskdecomp; refused (naming the folder
        and the variable) when it is a file.
    CacheError -- a cache folder that cannot be used.
    describe_os_error -- one line for an OS error: its path, and for the cache's, the
        setting that moves it.
    read_entry / write_entry -- an entry of one file: a header line (the format, the key it
        was made for and the sha256 of the rest), then the payload. ``read_entry`` gives the
        payload parsed and checked by the caller, or None when the entry is missing, of
        another key, cut, changed or fails the caller's check; a damaged entry is removed so
        that the caller makes it again.
    read_files / write_files -- an entry of several files that others read by path (a
        compiled game's .json and .z8): a manifest of their sha256, written last; the files
        are trusted only when every one matches it.
    lark_cache -- the path lark keeps a built LALR parser at (``Lark(cache=...)``): lark
        checks it against its grammar's digest and builds anew when it differs or does not
        read; False where the folder cannot be made.

A cache that cannot be written is skipped (``write_*`` return False): only slower.
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import os
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import TypeVar

from taskdecomp.errors import TaskdecompError
from taskdecomp.files import write_atomically

__all__ = [
    "CACHE_VARIABLE",
    "CacheError",
    "cache_root",
    "describe_os_error",
    "lark_cache",
    "read_entry",
    "read_files",
    "under_cache",
    "write_entry",
    "write_files",
]

CACHE_VARIABLE = "TASKDECOMP_CACHE"
_FORMAT = b"taskdecomp-cache/1"
T = TypeVar("T")


class CacheError(TaskdecompError):
    """The cache folder is not a folder, or cannot be made."""


def cache_root() -> Path:
    """$TASKDECOMP_CACHE, else ~/.cache/taskdecomp."""
    root = Path(os.environ.get(CACHE_VARIABLE) or Path.home() / ".cache" / "taskdecomp")
    if root.exists() and not root.is_dir():
        raise CacheError(
            f"the cache folder {root} is a file; set {CACHE_VARIABLE} to a folder (or remove "
            "the file)"
        )
    if root.is_symlink() and not root.exists():
        raise CacheError(
            f"the cache folder {root} is a link to {os.readlink(root)}, which does not exist; "
            f"make it or set {CACHE_VARIABLE} to another folder"
        )
    return root


def lark_cache(name: str) -> str | bool:
    """The file lark keeps the parser of ``name`` in, in the cache folder (read back in a
    few milliseconds where building it takes a few hundred), or False (built each time)."""
    try:
        root = cache_root()
        root.mkdir(parents=True, exist_ok=True)
    except (OSError, CacheError):
        return False
    return str(root / f"{name}.lark")


def under_cache(path: str | Path) -> bool:
    """Whether ``path`` is the cache folder or lies in it."""
    try:
        root = Path(os.environ.get(CACHE_VARIABLE) or Path.home() / ".cache" / "taskdecomp")
        root, path = root.resolve(), Path(path).resolve()
        return path == root or root in path.parents
    except (OSError, RuntimeError):
        return False


_HINTS = {
    errno.EFBIG: "the file grew past the size limit of this process or file system",
    errno.ENOSPC: "the disk is full",
    errno.EDQUOT: "the disk quota is used up",
    errno.EROFS: "the file system is read-only",
}


def describe_os_error(error: OSError) -> str:
    """One line for an operating-system error: the path it concerns, what happened, and
    for a path in the cache, the setting that moves the cache."""
    reason = error.strerror or str(error)
    hint = _HINTS.get(error.errno or 0)
    if error.filename is None:
        try:
            os.getcwd()
        except FileNotFoundError:
            return (
                f"the working folder was deleted ({reason}); change to a folder that exists "
                "and run the command again"
            )
        return f"{reason}" + (f" ({hint})" if hint else "")
    where = str(error.filename) + (f" -> {error.filename2}" if error.filename2 else "")
    line = f"{where}: {reason}" + (f" ({hint})" if hint else "")
    if under_cache(error.filename):
        line += f"; it is in the cache folder: set {CACHE_VARIABLE} to a folder that can be written"
    elif error.errno in (errno.EACCES, errno.EPERM, errno.EROFS, errno.ENOSPC, errno.EFBIG):
        line += "; choose another path"
    return line


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _discard(path: Path) -> None:
    with contextlib.suppress(OSError):
        path.unlink()


def read_entry(path: Path, key: str, parse: Callable[[bytes], T]) -> T | None:
    """The payload of the entry at ``path`` made for ``key``, through ``parse`` (which
    raises on a payload it does not accept); None if missing or damaged (then removed)."""
    try:
        data = path.read_bytes()
    except OSError:
        return None
    header, _, payload = data.partition(b"\n")
    if header != _FORMAT + b" " + key.encode() + b" " + _digest(payload).encode():
        _discard(path)
        return None
    try:
        return parse(payload)
    except Exception:  # our own file, changed by someone or something: make it again
        _discard(path)
        return None


def write_entry(path: Path, key: str, payload: bytes) -> bool:
    """Write the entry; False (nothing written) if the cache cannot be written."""
    header = _FORMAT + b" " + key.encode() + b" " + _digest(payload).encode() + b"\n"
    try:
        write_atomically(path, lambda tmp: tmp.write_bytes(header + payload))
    except OSError:
        return False
    return True


def _manifest(paths: Iterable[Path], key: str) -> bytes:
    lines = [_FORMAT + b" " + key.encode()]
    lines += [f"{_digest(p.read_bytes())} {p.name}".encode() for p in paths]
    return b"\n".join(lines) + b"\n"


def read_files(manifest: Path, key: str, paths: list[Path]) -> bool:
    """Whether the files ``paths`` are whole, as the manifest written with them says; if
    not, the manifest is removed (the files are to be made again)."""
    try:
        whole = manifest.read_bytes() == _manifest(paths, key)
    except OSError:
        whole = False
    if not whole:
        _discard(manifest)  # the files are made again, over the old ones
    return whole


def write_files(manifest: Path, key: str, paths: list[Path]) -> bool:
    """Write the manifest of the files (last, once they are in place)."""
    try:
        data = _manifest(paths, key)
        write_atomically(manifest, lambda tmp: tmp.write_bytes(data))
    except OSError:
        return False
    return True
