"""Pages generated at build time (mkdocs-gen-files): the scene format and the training
options from the code's own field lists, and the benchmarks from bench/results/*.txt."""

from __future__ import annotations

from pathlib import Path

import mkdocs_gen_files

from taskdecomp.scene.kinds import KINDS
from taskdecomp.scene.loader import TOP_FIELDS
from taskdecomp.scene.model import COLORS, DIRECTIONS
from taskdecomp.scene.parse_objects import AGENT_FIELDS, OBJECT_FIELDS, TASK_FIELDS
from taskdecomp.train.config import TrainConfig

ROOT = Path(__file__).parents[1]

OBJECT_HELP = {
    "name": "the object's name (a map letter's entry needs one; a named entry's key is its name)",
    "kind": "one of the kinds below",
    "state": "a door's or container's state (the kind's states)",
    "color": "one of MiniGrid's colours",
    "in": "the container it starts in",
    "on": "the support it starts on",
    "aliases": "other names commands and the menu accept (letters, digits, spaces)",
}
TOP_HELP = {
    "name": "the scene's name (default: the file's stem)",
    "description": "one line on what the scene is",
    "map": "the ASCII map: `#` wall, `.` floor, `@` the agent's start, a letter an object",
    "rooms": "a name per room, by any one of its cells `[x, y]`, or `{cell: [x, y], aliases: [...]}`",
    "objects": "a map letter or a name -> the object's fields (below)",
    "agent": "`direction`: east, south, west, north or random",
    "task": "the default task `{object, support, room}`, or a list of up to three",
    "spec": "the default task with time instead, an LTLf formula "
    '(`"F(on(key, table) & F on(apple, table))"`; see [tasks with time](../tasks-with-time.md))',
}


def scene_format() -> str:
    lines = ["# Scene format reference", "",
             "Generated from the loader's field lists (`scene/loader.py`, `scene/parse_objects.py`)",
             "and the kind table (`scene/kinds.py`).", "", "## Top level", "",
             "| field | what it is |", "|---|---|"]  # fmt: skip
    lines += [f"| `{f}` | {TOP_HELP.get(f, '')} |" for f in TOP_FIELDS]
    lines += ["", "## An object", "", "| field | what it is |", "|---|---|"]
    lines += [f"| `{f}` | {OBJECT_HELP.get(f, '')} |" for f in OBJECT_FIELDS]
    lines += ["", f"`agent`: {', '.join(f'`{f}`' for f in AGENT_FIELDS)} "
              f"({', '.join(DIRECTIONS)} or random). `task`: "
              f"{', '.join(f'`{f}`' for f in TASK_FIELDS)}.", "",
              f"Colours: {', '.join(COLORS)}.", "", "## Kinds", "",
              "| kind | carried | holds | opens | door | unlocks | states | default colour |",
              "|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for kind in KINDS.values():
        states = ", ".join(kind.states) if kind.states else "-"
        lines.append(
            f"| `{kind.name}` | {'yes' if kind.movable else ''} | {kind.holds or ''} | "
            f"{'yes' if kind.opens else ''} | {'yes' if kind.door else ''} | "
            f"{'yes' if kind.unlocks else ''} | {states} | {kind.color} |"
        )
    return "\n".join(lines) + "\n"


def training_options() -> str:
    lines = ["# Training options reference", "",
             "Every setting of `TrainConfig`, generated from the settings' declarations: the",
             "core's fields (`train/config.py`), the reward add-ons (`reward/addons.py`), the",
             "trainer's components (`train/components.py`) and the research variants",
             "(`reward/research.py`, `train/research.py`). Each is a flag of `taskdecomp train`",
             "(`--n-steps` for `n_steps`) and a key of grid files and `config.json`; the default",
             "is the base the presets are written over (the paper's, every component off).", "",
             "| option | group | default | range | what it does |", "|---|---|---|---|---|"]  # fmt: skip
    for setting in TrainConfig.settings():
        flag = "--" + setting.name.replace("_", "-")
        help_text = setting.help.replace("|", "\\|")
        lines.append(
            f"| `{flag}` | {setting.group} | `{setting.default}` | {setting.rule or ''} | "
            f"{help_text} |"
        )
    return "\n".join(lines) + "\n"


def benchmarks() -> str:
    lines = ["# Benchmarks", "",
             "`make bench` runs `bench/*.py`; each page section is the last output committed in",
             "`bench/results/`, included as it is.", ""]  # fmt: skip
    for result in sorted((ROOT / "bench" / "results").glob("*.txt")):
        script = ROOT / "bench" / f"{result.stem}.py"
        doc = script.read_text().split('"""')[1].strip().split("\n\n")[0] if script.exists() else ""
        lines += [f"## {result.stem}", "", doc.replace("\n", " "), "",
                  f"`python bench/{result.stem}.py`:", "", "```", result.read_text().rstrip(),
                  "```", ""]  # fmt: skip
    return "\n".join(lines)


for path, text in (
    ("reference/scene-format.md", scene_format()),
    ("reference/training-options.md", training_options()),
    ("benchmarks.md", benchmarks()),
):
    with mkdocs_gen_files.open(path, "w") as handle:
        handle.write(text)
