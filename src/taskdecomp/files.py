"""Writing result files so that a failure never leaves a partial one.

Holds:
    write_atomically -- ``write(tmp)`` into a temporary file beside ``path``, then rename.
    write_json -- the same for a JSON document.
    source_digest -- a hash of the source files of some of taskdecomp's packages, for cache
        keys that must change when the code that made an entry does.
    safe_slug -- a name from a data file made safe as part of a file name.
    size_limit -- a byte limit with its environment variable.
    read_document -- a JSON file of one of our formats, or the caller's error naming it.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import re
import tempfile
from collections.abc import Callable
from pathlib import Path

__all__ = [
    "read_document",
    "safe_slug",
    "size_limit",
    "source_digest",
    "write_atomically",
    "write_json",
]


def write_atomically(path: Path, write: Callable[[Path], object]) -> None:
    """Call ``write(tmp_path)`` and move the result to ``path`` only if it succeeded."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(handle)
    try:
        write(Path(tmp))
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes it private; results are for reading
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_json(path: Path, data, indent: int = 2) -> None:
    write_atomically(path, lambda tmp: tmp.write_text(json.dumps(data, indent=indent) + "\n"))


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
