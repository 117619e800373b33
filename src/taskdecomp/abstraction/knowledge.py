"""The knowledge base of the abstraction: TextWorld's, with one-object hands.

Holds:
    knowledge_base -- TextWorld's logic files with ``logic/inventory.twl`` replaced by ours.
    KB_FILES -- the files that differ from TextWorld's (for cache keys and the docs).

The knowledge base is data, as in TextWorld: TextWorld's ``*.twl`` files are copied from its
wheel into a folder beside ours, so a change of either shows in the cache key.
"""

from __future__ import annotations

import functools
import hashlib
import shutil
import tempfile
from importlib import resources
from pathlib import Path

from textworld.generator.data import KnowledgeBase

__all__ = ["KB_FILES", "knowledge_base", "logic_digest"]

KB_FILES = ("inventory.twl",)


def _textworld_logic() -> Path:
    import textworld.generator.data as data

    return Path(data.__file__).parent / "logic"


def _our_logic() -> Path:
    return Path(str(resources.files("taskdecomp.abstraction") / "logic"))


@functools.cache
def logic_digest() -> str:
    """A hash of every logic file the knowledge base is built from."""
    digest = hashlib.sha256()
    for path in sorted(_logic_files(), key=lambda p: p.name):
        digest.update(path.name.encode() + path.read_bytes())
    return digest.hexdigest()[:16]


def _logic_files() -> list[Path]:
    ours = {p.name: p for p in _our_logic().glob("*.twl")}
    theirs = [p for p in _textworld_logic().glob("*.twl") if p.name not in ours]
    return theirs + list(ours.values())


@functools.cache
def knowledge_base() -> KnowledgeBase:
    """TextWorld's knowledge base with one-object hands (cached for the process)."""
    folder = Path(tempfile.mkdtemp(prefix="taskdecomp-logic-"))
    try:
        for path in _logic_files():
            shutil.copy(path, folder / path.name)
        return KnowledgeBase.load(logic_path=str(folder))
    finally:
        shutil.rmtree(folder, ignore_errors=True)
