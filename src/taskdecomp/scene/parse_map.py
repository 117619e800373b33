"""The map of a scene file: its rows, its letters, furniture drawn over several cells, the
agent's cell and the rooms it falls into.

Holds:
    MapParsing -- the scene parser's part that reads ``map:`` (rows closed by walls, the same
        length), places each letter (a piece of furniture may cover neighbouring cells: one
        piece, no hole), finds the agent and the free cells' rooms.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NoReturn

from taskdecomp.files import size_limit
from taskdecomp.scene.errors import SceneMapError, SceneObjectError
from taskdecomp.scene.geometry import components
from taskdecomp.scene.kinds import KINDS
from taskdecomp.scene.limits import MAX_CELLS, MAX_CELLS_VARIABLE
from taskdecomp.scene.model import Cell

__all__ = ["MapParsing"]

WALL, FLOOR, AGENT = "#", ".", "@"


def _hole(cells: set[Cell]) -> Cell | None:
    """A cell that a piece of furniture's cells enclose (not reachable from outside its
    bounding box without crossing it), or None."""
    xs, ys = [c[0] for c in cells], [c[1] for c in cells]
    box = {(x, y) for x in range(min(xs) - 1, max(xs) + 2) for y in range(min(ys) - 1, max(ys) + 2)}
    outside = next(c for c in box if c not in cells and (c[0] < min(xs) or c[1] < min(ys)))
    reached = next(p for p in components(box - cells) if outside in p)
    holes = box - cells - reached
    return min(holes, key=lambda c: (c[1], c[0])) if holes else None


class MapParsing:
    """Mixed into the scene parser, which gives ``fail`` and ``fail_at_cell``."""

    fail: Callable[..., NoReturn]
    fail_at_cell: Callable[..., NoReturn]
    pieces: dict[str, tuple[Cell, ...]]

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
        """Letter -> its first cell in reading order; ``self.pieces`` keeps every cell of a
        letter, which furniture may draw over several neighbouring cells."""
        drawn: dict[str, list[Cell]] = {}
        for y, row in enumerate(rows):
            for x, char in enumerate(row):
                if char in (WALL, FLOOR, AGENT):
                    continue
                if char.isspace() or not char.isprintable():
                    shown = {"\t": "a tab", " ": "a space"}.get(char, f"the character {char!r}")
                    self.fail_at_cell(
                        SceneMapError,
                        f"{shown} is not a map character",
                        (x, y),
                        "A map row holds '#', '.', '@' and letters only: replace "
                        "it with '.' or '#'",
                    )
                if char not in legend:
                    self.fail_at_cell(
                        SceneMapError,
                        f"letter '{char}' has no entry under objects",
                        (x, y),
                        f"Add '{char}: {{name: ..., kind: ...}}'"
                        " under objects, or use '#' for wall and '.' for floor",
                    )
                drawn.setdefault(char, []).append((x, y))
        self.pieces: dict[str, tuple[Cell, ...]] = {}
        for char, cells in drawn.items():
            self.check_piece(char, cells, legend)
            self.pieces[char] = tuple(cells)
        letters = {char: cells[0] for char, cells in drawn.items()}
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

    def check_piece(self, char: str, cells: list[Cell], legend: dict) -> None:
        """A letter drawn on several cells is one piece of furniture: a container or a
        support, its cells joined side by side, with no hole."""
        if len(cells) == 1:
            return
        entry = legend.get(char)
        kind = KINDS.get(str(entry.get("kind"))) if isinstance(entry, dict) else None
        first = cells[0]
        if kind is None or kind.holds is None:
            what = kind.name if kind is not None else "object"
            self.fail_at_cell(
                SceneMapError,
                f"letter '{char}' is also at column {first[0]}, row {first[1]}; a {what} "
                "covers one cell",
                cells[1],
                "Only furniture (a container or a support) is drawn over several cells: "
                "give the second its own letter",
            )
        parts = components(cells)
        if len(parts) > 1:
            other = min(parts[1], key=lambda c: (c[1], c[0]))
            self.fail_at_cell(
                SceneMapError,
                f"letter '{char}' is drawn in {len(parts)} pieces that do not touch (one at "
                f"column {first[0]}, row {first[1]}); a letter is one piece of furniture",
                other,
                "Give each piece its own letter, or join its cells side by side",
            )
        hole = _hole(set(cells))
        if hole is not None:
            self.fail_at_cell(
                SceneMapError,
                f"the piece '{char}' surrounds this cell, which no one could reach",
                hole,
                f"Draw '{char}' as a solid piece: fill the hole with '{char}' or open its ring",
            )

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
