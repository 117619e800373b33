"""Reading and checking scene files.

Holds:
    load_scene -- a bundled scene by name, or a user's YAML file by path -> Scene.
    parse_scene -- YAML text -> Scene.
    bundled_scenes -- names of the scenes shipped in ``taskdecomp/scene/scenes``.
    SceneError and its subclasses -- every way a scene file can be wrong, each naming the
        file, the line and the field at fault and what would fix it.

Rooms are found, not drawn: free cells joined without crossing a wall or a door form a room,
and the file names each room once by any one of its cells.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Any, NoReturn

import yaml

from taskdecomp.files import size_limit, yaml_anchor_line
from taskdecomp.scene.errors import (
    SceneError,
    SceneFieldError,
    SceneMapError,
    SceneObjectError,
    SceneRoomError,
    SceneSyntaxError,
)
from taskdecomp.scene.errors import did_you_mean as _did_you_mean
from taskdecomp.scene.geometry import components
from taskdecomp.scene.kinds import KINDS
from taskdecomp.scene.limits import (
    MAX_CELLS,
    MAX_CELLS_VARIABLE,
    SceneLoader,
    check_size,
)
from taskdecomp.scene.model import Cell, Scene
from taskdecomp.scene.parse_objects import ObjectParsing
from taskdecomp.scene.parse_rooms import RoomParsing

__all__ = [
    "SceneError",
    "SceneFieldError",
    "SceneMapError",
    "SceneObjectError",
    "SceneRoomError",
    "SceneSyntaxError",
    "bundled_scenes",
    "load_scene",
    "parse_scene",
    "scene_text",
]

TOP_FIELDS = ("name", "description", "map", "rooms", "objects", "agent", "task", "spec")
WALL, FLOOR, AGENT = "#", ".", "@"


def bundled_scenes() -> list[str]:
    """Names of the scenes that ship with taskdecomp, sorted."""
    folder = resources.files("taskdecomp.scene") / "scenes"
    return sorted(p.name[: -len(".yaml")] for p in folder.iterdir() if p.name.endswith(".yaml"))


def _locate(source: str | Path) -> Path:
    text_source = str(source)
    if text_source in bundled_scenes():
        return Path(str(resources.files("taskdecomp.scene") / "scenes" / f"{text_source}.yaml"))
    path = Path(source)
    if not path.is_file():
        raise SceneError(
            f"no scene '{source}': not a bundled scene and not a file",
            file=text_source,
            fix=f"Give a path to a YAML scene file or one of: {', '.join(bundled_scenes())}",
        )
    return path


def scene_text(source: str | Path) -> str:
    """The text of a bundled scene (by name) or a scene file (by path)."""
    path = _locate(source)
    try:
        check_size(path.stat().st_size, str(path))
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise SceneSyntaxError(f"cannot read the file ({error})", file=str(path)) from error


def load_scene(source: str | Path) -> Scene:
    """Load a bundled scene by name ("medium") or a scene file by path.

    Raises:
        SceneError: the name is neither a bundled scene nor a readable file, or the file is bad.
    """
    return parse_scene(scene_text(source), source=_locate(source))


def parse_scene(text: str, source: Path | None = None) -> Scene:
    """Build a Scene from YAML text, checking everything a later stage relies on."""
    return _SceneParser(text, source).parse()


class _SceneParser(ObjectParsing, RoomParsing):
    """One pass over one file: YAML nodes for line numbers, plain values for the content."""

    def __init__(self, text: str, source: Path | None) -> None:
        self.text = text
        self.source = source
        self.file = str(source) if source else "<text>"
        self.lines: dict[tuple[Any, ...], int] = {}
        self.map_first_line = 1

    # -- errors ---------------------------------------------------------------------------

    def fail(
        self, kind: type[SceneError], problem: str, path: tuple[Any, ...] = (), fix=None
    ) -> NoReturn:
        field = ".".join(str(p) for p in path) or None
        line = None
        for depth in range(len(path), 0, -1):
            if path[:depth] in self.lines:
                line = self.lines[path[:depth]]
                break
        raise kind(problem, file=self.file, line=line, field=field, fix=fix)

    def fail_at_cell(self, kind: type[SceneError], problem: str, cell: Cell, fix=None) -> NoReturn:
        line = self.map_first_line + cell[1]
        where = f"map row {cell[1]}, column {cell[0]}"
        raise kind(f"{where}: {problem}", file=self.file, line=line, field="map", fix=fix)

    # -- YAML -----------------------------------------------------------------------------

    def read_yaml(self) -> dict[str, Any]:
        check_size(len(self.text.encode("utf-8", "replace")), self.file)
        try:
            anchor = yaml_anchor_line(self.text)
            if anchor is not None:
                raise SceneSyntaxError(
                    "YAML anchors and aliases (&name, *name) are not allowed in a scene file",
                    file=self.file,
                    line=anchor,
                    fix="Write the value out where it is used",
                )
            root = yaml.compose(self.text, Loader=SceneLoader)
            data = yaml.load(self.text, Loader=SceneLoader)
        except yaml.MarkedYAMLError as error:
            mark = error.problem_mark or error.context_mark
            line = mark.line + 1 if mark else None
            raise SceneSyntaxError(
                f"not valid YAML: {' '.join(str(error.problem or error).split())}",
                file=self.file,
                line=line,
                fix="Check the indentation and quoting on that line",
            ) from error
        except yaml.YAMLError as error:
            text = " ".join(str(error).split())  # one line
            raise SceneSyntaxError(f"not valid YAML: {text}", file=self.file) from error
        if not isinstance(data, dict) or not isinstance(root, yaml.MappingNode):
            raise SceneSyntaxError(
                "a scene file is a YAML mapping of fields",
                file=self.file,
                fix=f"Start it with the fields {', '.join(TOP_FIELDS)}",
            )
        self.index_lines(root, ())
        map_node = next((v for k, v in root.value if k.value == "map"), None)
        if map_node is not None:
            block = isinstance(map_node, yaml.ScalarNode) and map_node.style in ("|", ">")
            self.map_first_line = map_node.start_mark.line + 1 + int(block)
        return data

    def index_lines(self, node: yaml.Node, path: tuple[Any, ...]) -> None:
        if isinstance(node, yaml.MappingNode):
            seen: dict[str, int] = {}
            for key, value in node.value:
                line = key.start_mark.line + 1
                if key.value in seen:
                    raise SceneFieldError(
                        f"'{key.value}' is used twice (first on line {seen[key.value]})",
                        file=self.file,
                        line=line,
                        field=".".join(str(p) for p in (*path, key.value)),
                        fix="Give each entry its own name",
                    )
                seen[key.value] = line
                self.lines[(*path, key.value)] = line
                self.index_lines(value, (*path, key.value))
        elif isinstance(node, yaml.SequenceNode):
            for i, value in enumerate(node.value):
                self.lines[(*path, i)] = value.start_mark.line + 1
                self.index_lines(value, (*path, i))

    def check_fields(self, data: dict, allowed: tuple[str, ...], path: tuple[Any, ...]) -> None:
        for key in data:
            if key not in allowed:
                self.fail(
                    SceneFieldError, "unknown field", (*path, key), _did_you_mean(key, allowed)
                )

    def mapping(self, data: dict, key: str, path: tuple[Any, ...], required: bool) -> dict:
        value = data.get(key)
        if value is None:
            if required:
                self.fail(SceneFieldError, "missing", (*path, key), f"Add a '{key}:' mapping")
            return {}
        if not isinstance(value, dict):
            self.fail(SceneFieldError, "must be a mapping of name: value", (*path, key))
        return value

    # -- the scene ------------------------------------------------------------------------

    def parse(self) -> Scene:
        data = self.read_yaml()
        self.check_fields(data, TOP_FIELDS, ())
        if not isinstance(data.get("map"), str):
            self.fail(SceneFieldError, "missing or not text", ("map",), "Add 'map: |' and the rows")
        rows = self.parse_map(data["map"])
        legend = self.mapping(data, "objects", (), required=False)
        letters = self.place_letters(rows, legend)
        agent_cell = self.find_agent(rows)
        walls = frozenset(
            (x, y) for y, row in enumerate(rows) for x, char in enumerate(row) if char == WALL
        )
        door_cells = {cell: key for key, cell in letters.items() if self.entry_is_door(legend, key)}
        components = self.find_components(rows, walls, set(door_cells))
        rooms = self.name_rooms(data, components, rows)
        room_of = {cell: room.name for room in rooms for cell in room.cells}
        objects = self.build_objects(legend, letters, rooms)
        doors = tuple(self.build_door(obj, room_of) for obj in objects if KINDS[obj.kind].door)
        self.check_locks(objects)
        self.check_doors(objects, doors)
        self.check_reachable(rooms, doors, room_of.get(agent_cell))
        direction = self.parse_agent(data)
        objectives = self.parse_task(data)
        for i, objective in enumerate(objectives):
            where = ("task",) if not isinstance(data.get("task"), list) else ("task", i)
            self.check_task(objective, objects, rooms, room_of, where)
        spec = data.get("spec")
        if spec is not None:
            if not isinstance(spec, str) or not spec.strip() or len(spec) > 2000:
                self.fail(SceneFieldError, "must be an LTLf formula as text (at most 2,000 "
                          "characters)", ("spec",), 'e.g. spec: "F(on(apple, table))"')  # fmt: skip
            if objectives:
                self.fail(SceneFieldError, "give the default task as 'task:' or as 'spec:', "
                          "not both", ("spec",), "Remove one of them")  # fmt: skip
        name = data.get("name", self.source.stem if self.source else "scene")
        return Scene(
            name=str(name),
            description=str(data.get("description", "")),
            width=len(rows[0]),
            height=len(rows),
            map_rows=tuple(rows),
            walls=walls,
            rooms=rooms,
            doors=doors,
            objects=objects,
            agent_cell=agent_cell,
            agent_direction=direction,
            task=objectives[0] if objectives else None,
            objectives=tuple(objectives),
            source=self.source,
            spec=spec,
            spec_line=self.lines.get(("spec",)),
        )

    def parse_map(self, text: str) -> list[str]:
        rows = [row.rstrip() for row in text.split("\n")]
        while rows and not rows[-1]:
            rows.pop()
        if len(rows) < 3:
            self.fail(SceneMapError, "a map needs at least 3 rows", ("map",))
        width = len(rows[0])
        for y, row in enumerate(rows):
            if len(row) != width:
                self.fail_at_cell(
                    SceneMapError,
                    f"ragged map: this row has {len(row)} cells, the first has {width}",
                    (0, y),
                    "Make every row the same length",
                )
        limit = size_limit(MAX_CELLS_VARIABLE, MAX_CELLS)
        if width * len(rows) > limit:
            self.fail(
                SceneMapError,
                f"the map has {width} x {len(rows)} = {width * len(rows):,} cells, more than "
                f"the {limit:,} allowed",
                ("map",),
                f"Draw the home smaller, or set {MAX_CELLS_VARIABLE} to raise the limit",
            )
        return rows

    def entry_is_door(self, legend: dict, key: str) -> bool:
        entry = legend.get(key)
        kind = KINDS.get(str(entry.get("kind"))) if isinstance(entry, dict) else None
        return kind is not None and kind.door

    def place_letters(self, rows: list[str], legend: dict) -> dict[str, Cell]:
        letters: dict[str, Cell] = {}
        for y, row in enumerate(rows):
            for x, char in enumerate(row):
                if char in (WALL, FLOOR, AGENT):
                    continue
                if char not in legend:
                    self.fail_at_cell(
                        SceneMapError,
                        f"letter '{char}' has no entry under objects",
                        (x, y),
                        f"Add '{char}: {{name: ..., kind: ...}}' under objects, "
                        "or use '#' for wall and '.' for floor",
                    )
                if char in letters:
                    first = letters[char]
                    self.fail_at_cell(
                        SceneMapError,
                        f"letter '{char}' is also at column {first[0]}, row {first[1]}",
                        (x, y),
                        "Each letter places one object: give the second its own letter",
                    )
                letters[char] = (x, y)
        height, width = len(rows), len(rows[0])
        for y, row in enumerate(rows):
            for x, char in enumerate(row):
                if x in (0, width - 1) or y in (0, height - 1):
                    if char in letters:
                        self.fail_at_cell(
                            SceneObjectError,
                            f"object '{char}' stands on the outer wall",
                            (x, y),
                            "Objects stand inside rooms and doors in inner walls: move it in",
                        )
                    if char != WALL:
                        self.fail_at_cell(
                            SceneMapError,
                            "the map is not closed by walls",
                            (x, y),
                            "Make the first and last row and column all '#'",
                        )
        return letters

    def find_agent(self, rows: list[str]) -> Cell:
        cells = [
            (x, y) for y, row in enumerate(rows) for x, char in enumerate(row) if char == AGENT
        ]
        if not cells:
            self.fail(
                SceneMapError,
                "no agent: the map has no '@'",
                ("map",),
                "Put one '@' on a free cell",
            )
        if len(cells) > 1:
            self.fail_at_cell(
                SceneMapError,
                f"a second agent '@' (the first is at column {cells[0][0]}, row {cells[0][1]})",
                cells[1],
                "Keep exactly one '@'",
            )
        return cells[0]

    def find_components(self, rows, walls, door_cells) -> list[frozenset[Cell]]:
        """Free cells joined without crossing a wall or a door, in reading order."""
        blocked = walls | door_cells
        return components(
            (x, y) for y, row in enumerate(rows) for x in range(len(row)) if (x, y) not in blocked
        )
