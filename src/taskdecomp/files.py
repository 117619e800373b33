"""Writing result files so that a failure never leaves a partial one.

Holds:
    write_atomically -- ``write(tmp)`` into a temporary file beside ``path``, then rename.
    write_json -- the same for a JSON document.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

__all__ = ["write_atomically", "write_json"]


def write_atomically(path: Path, write: Callable[[Path], object]) -> None:
    """Call ``write(tmp_path)`` and move the result to ``path`` only if it succeeded."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(handle)
    try:
        write(Path(tmp))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_json(path: Path, data, indent: int = 2) -> None:
    write_atomically(path, lambda tmp: tmp.write_text(json.dumps(data, indent=indent) + "\n"))
