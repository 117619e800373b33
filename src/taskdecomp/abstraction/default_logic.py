"""TextWorld's default knowledge base, parsed once per content of its logic files.

Holds:
    dumps -- a pickle of TextWorld's logic objects that recomputes, when read back, the hashes
        they keep in a slot (of strings: they differ from process to process, and a kept one
        would miss every fresh equal object in a dict or set).
    keep -- an object written as a cache entry in that pickle (unless it cannot be pickled).
    load_kept -- ``GameLogic.load`` for the files TextWorld parses when
        ``textworld.generator.data`` is imported: the parsed logic read back from the cache
        folder (with checks), else parsed and kept there.

Importing TextWorld parses every ``*.twl`` file of its wheel with its TatSu grammar (about
half of the import's CPU time), for a default knowledge base the abstraction replaces by its
own (:mod:`taskdecomp.abstraction.knowledge`). ``import taskdecomp`` puts a finder on
``sys.meta_path`` that runs that module with ``GameLogic.load`` read through
:func:`load_kept`; nothing here imports TextWorld (it is being imported when this runs). The
key is TextWorld's version and the files' names and bytes: a changed file is parsed again; a
damaged or foreign entry (read through taskdecomp.cachefile's checked loader: its key and
sha256) is parsed again and replaced, and a cache that cannot be written is
skipped.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.util
import io
import os
import pickle
import sys
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, TypeVar

T = TypeVar("T")

__all__ = ["dumps", "load_kept", "logic_digest", "logic_files", "textworld_folder"]

#: TextWorld's classes that keep their hash in the slot ``_hash``, and the slots it is made of
HASHED = {
    "Variable": ("name", "type"),
    "Placeholder": ("name", "type"),
    "Signature": ("name", "types"),
    "Proposition": ("name", "arguments"),
}


class _Pickler(pickle.Pickler):
    def reducer_override(self, obj):
        cls = type(obj)
        fields = HASHED.get(cls.__name__) if cls.__module__ == "textworld.logic" else None
        if fields is None:
            return NotImplemented
        slots = {name: getattr(obj, name) for name in cls.__slots__ if name != "_hash"}
        return _rebuilt, (cls, slots)


def _rebuilt(cls: type, slots: dict) -> Any:
    """An object of ``cls`` with ``slots``, its hash made in this process."""
    obj: Any = object.__new__(cls)
    for name, value in slots.items():
        object.__setattr__(obj, name, value)
    object.__setattr__(obj, "_hash", hash(tuple(slots[f] for f in HASHED[cls.__name__])))
    return obj


def dumps(obj: object) -> bytes:
    """``pickle.dumps(obj)``, the hashes of TextWorld's logic objects made again when it is
    read back (``pickle.loads``)."""
    buffer = io.BytesIO()
    _Pickler(buffer, protocol=pickle.HIGHEST_PROTOCOL).dump(obj)
    return buffer.getvalue()


def keep(path: Path, key: str, obj: T) -> T:
    """``obj``, written as the cache entry ``path`` of ``key`` (:func:`dumps`); one that cannot
    be pickled, or a cache that cannot be written, is not kept."""
    from taskdecomp.cachefile import write_entry

    try:
        data = dumps(obj)
    except pickle.PicklingError:
        return obj
    write_entry(path, key, data)
    return obj


def _folder() -> Path:
    """$TASKDECOMP_CACHE/logic (as ``abstraction.game.cache_dir``, which loads TextWorld)."""
    root = os.environ.get("TASKDECOMP_CACHE") or Path.home() / ".cache" / "taskdecomp"
    return Path(root) / "logic"


def load_kept(logic_class: type, parse: Callable[[list[str]], Any], paths: Iterable[str]) -> Any:
    """The ``logic_class`` (TextWorld's GameLogic) of ``paths``: read from the cache when an
    entry of the same files' content is there and holds one, else ``parse(paths)`` kept."""
    from taskdecomp.cachefile import read_entry

    paths = list(paths)
    digest = hashlib.sha256()
    try:
        for path in paths:
            digest.update(Path(path).name.encode() + b"\0" + Path(path).read_bytes() + b"\0")
    except OSError:
        return parse(paths)  # TextWorld's own load says what is wrong with the file
    version = getattr(sys.modules.get("textworld.version"), "__version__", "unknown")
    key = f"default-{version}-{digest.hexdigest()[:16]}"
    kept = _folder() / f"{key}.pickle"

    def checked(payload: bytes) -> Any:
        found = pickle.loads(payload)  # our own cache's file, its digest checked
        if not (isinstance(found, logic_class) and getattr(found, "rules", None)):
            raise ValueError("not TextWorld's default logic")
        return found

    found = read_entry(kept, key, checked)  # the checked loader of every cache entry
    if found is not None:
        return found
    return keep(kept, key, parse(paths))


def textworld_folder() -> Path:
    """TextWorld's package folder, found without importing it."""
    spec = importlib.util.find_spec("textworld")
    if spec is None or not spec.submodule_search_locations:
        raise ModuleNotFoundError("TextWorld is not installed: pip install textworld")
    return Path(list(spec.submodule_search_locations)[0])


@functools.cache
def logic_digest() -> str:
    """A hash of every logic file the knowledge base is built from (TextWorld's and ours,
    :mod:`taskdecomp.abstraction.knowledge`), and of TextWorld's version; TextWorld is not
    imported."""
    digest = hashlib.sha256()
    for path in sorted(logic_files(), key=lambda p: p.name):
        digest.update(path.name.encode() + path.read_bytes())
    digest.update((textworld_folder() / "version.py").read_bytes())
    return digest.hexdigest()[:16]


def logic_files() -> list[Path]:
    """The knowledge base's ``*.twl`` files: TextWorld's, each of ours in place of its own."""
    ours = {p.name: p for p in (Path(__file__).parent / "logic").glob("*.twl")}
    theirs = [
        p
        for p in (textworld_folder() / "generator" / "data" / "logic").glob("*.twl")
        if p.name not in ours
    ]
    return theirs + list(ours.values())
