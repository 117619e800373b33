"""The knowledge base of the abstraction: TextWorld's, with one-object hands.

Holds:
    knowledge_base -- TextWorld's logic files with ``logic/inventory.twl`` replaced by ours.
    KB_FILES -- the files that differ from TextWorld's (for cache keys and the docs).

The knowledge base is data, as in TextWorld: TextWorld's ``*.twl`` files are copied from its
wheel into a folder beside ours, so a change of either shows in the cache key.
"""

from __future__ import annotations

import functools
import pickle
import shutil
import tempfile
from pathlib import Path

import textworld
from textworld.generator.data import KnowledgeBase

from taskdecomp.abstraction.default_logic import keep, logic_digest, logic_files

__all__ = ["KB_FILES", "knowledge_base", "logic_digest"]

KB_FILES = ("inventory.twl",)


@functools.cache
def knowledge_base() -> KnowledgeBase:
    """TextWorld's knowledge base with one-object hands (cached for the process, and parsed
    once per content of its logic files: the parsed base is kept in the cache folder, read
    back with checks, and parsed again when the entry is missing or damaged)."""
    from taskdecomp.cachefile import cache_root, read_entry

    key = f"kb2-{textworld.__version__}-{logic_digest()}"
    kept = cache_root() / "logic" / f"{key}.pickle"
    found = read_entry(kept, key, _parse_base)
    if found is not None:
        return found
    folder = Path(tempfile.mkdtemp(prefix="taskdecomp-logic-"))
    try:
        for path in logic_files():
            shutil.copy(path, folder / path.name)
        built = KnowledgeBase.load(logic_path=str(folder))
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    return keep(kept, key, built)


def _parse_base(payload: bytes) -> KnowledgeBase:
    found = pickle.loads(payload)  # our own cache's file, its digest checked
    if not isinstance(found, KnowledgeBase) or not set(RULES) <= set(found.rules):
        raise ValueError("not our knowledge base")
    if any(hash(s) != hash((s.name, s.types)) for s in found.inform7_predicates):
        raise ValueError("hashes of another process")  # an entry pickled as it was
    return found


#: rules the one-hand inventory defines, which a kept base must have
RULES = ("take", "drop", "take/c", "insert", "take/s", "put")
