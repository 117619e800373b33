"""The rooms of a scene file and the aliases of rooms and objects.

Holds:
    RoomParsing -- the scene parser's part that names the map's rooms from ``rooms:``
        (``NAME: [x, y]`` or ``NAME: {cell: [x, y], aliases: [...]}``) and reads the
        ``aliases:`` lists commands may use for rooms and objects.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NoReturn

from taskdecomp.scene.errors import SceneObjectError, SceneRoomError
from taskdecomp.scene.model import Room

__all__ = ["RoomParsing"]

WALL = "#"


class RoomParsing:
    """Mixed into the scene parser, which gives ``fail``, ``check_fields`` and ``mapping``."""

    fail: Callable[..., NoReturn]
    check_fields: Any
    mapping: Any

    def read_aliases(self, value, path) -> tuple[str, ...]:
        """An ``aliases:`` list: other names a command may use for the object or room."""
        if value is None:
            return ()
        if not isinstance(value, list) or not all(
            isinstance(v, str) and v.strip() and all(c.isalnum() or c in " '" for c in v)
            for v in value
        ):
            self.fail(
                SceneObjectError,
                "aliases must be a list of names of letters, digits and spaces",
                (*path, "aliases"),
                "Write 'aliases: [refrigerator, icebox]'",
            )
        return tuple(" ".join(v.lower().split()) for v in value)

    def claim_name(self, taken: dict, name: str, path, what: str) -> None:
        if name.lower() in taken:
            other = ".".join(str(p) for p in taken[name.lower()])
            self.fail(
                SceneObjectError,
                f"{what} '{name}' is already used by {other}",
                path,
                "Give each object and room names of its own",
            )
        taken[name.lower()] = path

    def name_rooms(self, data, components, rows) -> tuple[Room, ...]:
        names = self.mapping(data, "rooms", (), required=True)
        owner: dict[int, str] = {}
        aliases: dict[str, tuple[str, ...]] = {}
        for name, cell in names.items():
            path = ("rooms", name)
            if isinstance(cell, dict):
                self.check_fields(cell, ("cell", "aliases"), path)
                aliases[str(name)] = self.read_aliases(cell.get("aliases"), path)
                cell = cell.get("cell")
            if (
                not isinstance(cell, list)
                or len(cell) != 2
                or not all(isinstance(c, int) and not isinstance(c, bool) for c in cell)
            ):
                self.fail(
                    SceneRoomError,
                    "a room is named by one of its cells, [x, y]",
                    path,
                    "Write 'NAME: [x, y]' or 'NAME: {cell: [x, y], aliases: [other names]}'",
                )
            x, y = cell
            if not (0 <= y < len(rows) and 0 <= x < len(rows[0])):
                self.fail(SceneRoomError, f"cell [{x}, {y}] is outside the map", path)
            index = next((i for i, comp in enumerate(components) if (x, y) in comp), None)
            if index is None:
                what = "a wall" if rows[y][x] == WALL else "a door"
                self.fail(
                    SceneRoomError,
                    f"cell [{x}, {y}] is {what}, not inside a room",
                    path,
                    "Name the room by one of its free cells",
                )
            if index in owner:
                self.fail(
                    SceneRoomError,
                    f"this room is already named '{owner[index]}' (cell [{x}, {y}] is in it)",
                    path,
                    "Name each room once; a wall or a door between them makes two rooms",
                )
            owner[index] = str(name)
        for i, component in enumerate(components):
            if i not in owner:
                x, y = min(component, key=lambda c: (c[1], c[0]))
                self.fail(
                    SceneRoomError,
                    f"the room holding cell [{x}, {y}] has no name",
                    ("rooms",),
                    f"Add 'NAME: [{x}, {y}]' under rooms",
                )
        return tuple(
            Room(owner[i], comp, aliases.get(owner[i], ())) for i, comp in enumerate(components)
        )
