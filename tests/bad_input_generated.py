"""Inputs of the bad-input corpus too large or too odd to keep as files or to write in YAML,
made once per process: the command lines name them by placeholders.

    {gen}               a folder of generated files (deep.yaml, deep_plan.json, ...)
    {repeat:N:TEXT}     TEXT written N times (TEXT holds no '}')
    {byte:HH}           the byte 0xHH as Python reads it from a command line that is not
                        UTF-8 (a lone surrogate, as os.fsdecode makes it)
    {nul}               a NUL character
"""

from __future__ import annotations

import functools
import json
import re
import tempfile
from pathlib import Path

MEDIUM = Path(__file__).parents[1] / "src/taskdecomp/scene/scenes/medium.yaml"


@functools.cache
def generated() -> Path:
    """The folder of generated inputs (made on first use)."""
    folder = Path(tempfile.mkdtemp(prefix="taskdecomp-bad-inputs-"))
    medium = MEDIUM.read_text()
    deep = "[" * 5000 + "]" * 5000
    (folder / "deep.yaml").write_text(medium.replace("description: Two", f"extra: {deep}\n#"))
    (folder / "deep_description.yaml").write_text(
        medium.replace("description: Two rooms", f"description: {deep}\n# Two rooms")
    )
    block = "".join(f"{'  ' * i}a{i}:\n" for i in range(200)) + "  " * 200 + "x: 1\n"
    (folder / "deep_block.yaml").write_text(
        medium + "extra:\n" + "  " + block.replace("\n", "\n  ")
    )
    (folder / "deep_grid.yaml").write_text(f"scenes: [medium]\nsettings: {deep}\n")
    (folder / "deep_plan.json").write_text(
        '{"format": "taskdecomp-plan/1", "subtasks": ' + "[" * 100_000 + "]" * 100_000 + "}"
    )
    (folder / "deep_object_plan.json").write_text(
        '{"format": "taskdecomp-plan/1", "subtasks": [' + '{"a":' * 50 + "1" + "}" * 50 + "]}"
    )
    (folder / "null_plan.json").write_text(
        json.dumps({"format": "taskdecomp-plan/1", "subtasks": None})
    )
    long_word = "a" * 10_000
    (folder / "long_name.yaml").write_text(medium.replace("name: table", f"name: {long_word}"))
    (folder / "long_key.yaml").write_text(medium.replace("  apple: {", f"  {long_word}: {{"))
    with (folder / "huge_plan.json").open("w") as handle:  # past read_json's 10,000,000 bytes
        handle.write('{"format": "taskdecomp-plan/1", "subtasks": []' + " " * 10_000_000 + "}")
    return folder


def fill(arg: str) -> str:
    arg = arg.replace("{gen}", str(generated())).replace("{nul}", "\0")
    arg = re.sub(r"\{repeat:(\d+):([^}]*)\}", lambda m: m.group(2) * int(m.group(1)), arg)
    return re.sub(r"\{byte:([0-9a-fA-F]{2})\}", lambda m: chr(0xDC00 + int(m.group(1), 16)), arg)
