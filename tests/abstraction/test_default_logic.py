"""TextWorld's default knowledge base is parsed once per content of its logic files: a second
import reads it from the cache folder, the same logic; a damaged entry is parsed again."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

#: prints how many logic files TextWorld's parser read, then the default logic's document
#: and rules (the parse is TextWorld's ``GameLogic._parse``, watched by a profile hook)
IMPORT = """
import sys
parsed = []
def watch(frame, event, arg):
    code = frame.f_code
    if event == 'call' and code.co_name == '_parse' and code.co_filename.endswith(
            'textworld/logic/__init__.py'):
        parsed.append(code)
sys.setprofile(watch)
import taskdecomp
from textworld.generator.data import KB
from textworld.logic import GameLogic
sys.setprofile(None)
import glob, textworld.generator.data as data
paths = glob.glob(data.LOGIC_DATA_PATH + '/*.twl')  # as TextWorld lists them
print(len(parsed))
print(sorted(KB.logic.rules), KB.logic._document == GameLogic.load(paths)._document)
print(type(GameLogic.__dict__['load']).__name__, GameLogic.load.__func__.__module__)
"""


def _import(cache) -> list[str]:
    done = subprocess.run([sys.executable, "-c", IMPORT], capture_output=True, text=True,
                          env={**os.environ, "TASKDECOMP_CACHE": str(cache)})  # fmt: skip
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()


def test_the_default_logic_is_parsed_once_and_read_back_the_same(tmp_path):
    first, second = _import(tmp_path), _import(tmp_path)
    assert int(first[0]) > 0  # parsed: TextWorld's files
    assert int(second[0]) == 0  # read from the cache folder
    assert first[1:] == second[1:]
    assert second[1].endswith("True")  # the same document as TextWorld's own parse
    assert second[2] == "classmethod textworld.logic"  # GameLogic.load restored
    (entry,) = (tmp_path / "logic").glob("default-*.pickle")
    assert entry.stat().st_size > 0


@pytest.mark.parametrize("damage", [b"not a pickle", b"\x80\x04K\x01."])  # the last: 1
@pytest.mark.parametrize("headed", [False, True])  # True: a sound header, a payload of no logic
def test_a_damaged_entry_is_parsed_again_and_replaced(tmp_path, damage, headed):
    from taskdecomp.cachefile import write_entry

    _import(tmp_path)
    (entry,) = (tmp_path / "logic").glob("default-*.pickle")
    entry.write_bytes(damage)
    if headed:
        write_entry(entry, entry.stem, damage)
    written = entry.read_bytes()
    again = _import(tmp_path)
    assert int(again[0]) > 0 and again[1].endswith("True")
    assert entry.read_bytes() != written  # replaced: the next import reads it back
    assert int(_import(tmp_path)[0]) == 0
