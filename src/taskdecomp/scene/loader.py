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

from taskdecomp.inputs import load_yaml
from taskdecomp.scene.errors import (
    SceneError,
    SceneFieldError,
    SceneMapError,
    SceneObjectError,
    SceneRoomError,
    SceneSyntaxError,
)
from taskdecomp.scene.errors import did_you_mean as _did_you_mean
from taskdecomp.scene.kinds import KINDS
from taskdecomp.scene.limits import check_size
from taskdecomp.scene.model import Cell, Scene
from taskdecomp.scene.parse_map import MapParsing
from taskdecomp.scene.parse_objects import ObjectParsing
from taskdecomp.scene.parse_rooms import RoomParsing
from taskdecomp.scene.structure import blocked_door_names
from taskdecomp.scene.zones import ZoneError, plan_zones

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
#: the fields whose text may run over several lines (the others are one line each)
MULTILINE = ("map", "description", "spec")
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


class _SceneParser(MapParsing, ObjectParsing, RoomParsing):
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
        data, root = load_yaml(
            self.text,
            self.file,
            what="scene file",
            multiline=MULTILINE,
            error=SceneSyntaxError,
            field_error=SceneFieldError,
        )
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
        if isinstance(node, yaml.MappingNode):  # keys said twice: refused by load_yaml
            for key, value in node.value:
                line = key.start_mark.line + 1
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
        for key in ("name", "description"):
            if key in data and not isinstance(data[key], str):
                self.fail(
                    SceneFieldError,
                    f"must be text, not {type(data[key]).__name__}",
                    (key,),
                    f"Write '{key}: ...' as one line of text",
                )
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
        zones, exits, holder_zones = self.cut_zones(rooms, doors, objects)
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
            zones=zones,
            exits=exits,
            holder_zones=holder_zones,
        )

    def cut_zones(self, rooms, doors, objects):
        """The text game's places (:mod:`taskdecomp.scene.zones`), or the room it cannot
        express, at its first cell."""
        obstacles = {c: o.name for o in objects if o.is_holder for c in o.covers}
        floor = [o.cell for o in objects if o.is_movable and o.holder is None]
        blocked = blocked_door_names(doors, obstacles)  # no exit: no agent passes them
        try:
            return plan_zones(
                ((r.name, r.cells) for r in rooms),
                ((d.name, d.cell, d.rooms, d.sides) for d in doors if d.name not in blocked),
                obstacles,
                floor,
            )
        except ZoneError as error:
            self.fail_at_cell(
                SceneObjectError,
                str(error),
                error.cell,
                "Move a door to another wall of the room, or split the room with a wall",
            )
