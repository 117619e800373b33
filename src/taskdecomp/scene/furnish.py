"""The furniture of a generated home (:mod:`taskdecomp.scene.home`): what stands in each kind
of room, and where a piece may stand.

Holds:
    ROOM_KINDS -- room -> its furniture (name, kind, width, height), the main piece first.
    spot -- the cells a piece covers against a wall of a room, leaving the room usable, or
        None.
    room_to_drop -- whether some things can be set down in a room, one after the other,
        without blocking its way.

What a spot must leave: the room's free cells one piece, at least half the room free, a
free cell beside every piece, the cells kept (in front of the doors, the agent's) free, and
room to set three things down (else two, else one: a small room with a bed): the text game
does not count how many things a room has room for, the simulator does (its drop cell keeps
every door, piece and thing beside the walkable cells, as ``zones.zones_without_drop``).
"""

from __future__ import annotations

import random

from taskdecomp.scene.geometry import components, neighbours
from taskdecomp.scene.model import Cell

__all__ = ["ROOM_KINDS", "room_to_drop", "spot"]

ROOM_KINDS = (
    ("kitchen", (("counter", "support", 3, 1), ("fridge", "container", 1, 1))),
    ("living room", (("sofa", "support", 3, 1), ("tv cabinet", "container", 2, 1))),
    ("bedroom", (("bed", "support", 2, 2), ("bedside drawer", "container", 1, 1))),
    ("bathroom", (("towel rack", "support", 1, 1), ("cabinet", "container", 1, 1))),
    ("study", (("desk", "support", 2, 1), ("desk drawer", "container", 1, 1))),
    ("dining room", (("dining table", "support", 2, 2), ("sideboard", "container", 2, 1))),
    ("kids room", (("bunk bed", "support", 2, 1), ("toy box", "container", 1, 1))),
    ("guest room", (("guest bed", "support", 2, 2), ("wardrobe", "container", 2, 1))),
    ("laundry", (("laundry shelf", "support", 2, 1), ("washing machine", "container", 1, 1))),
    ("pantry", (("pantry shelf", "support", 2, 1), ("bread bin", "container", 1, 1))),
    ("office", (("office desk", "support", 2, 1), ("filing cabinet", "container", 1, 1))),
    ("garage", (("workbench", "support", 3, 1), ("toolbox", "container", 1, 1))),
    ("library", (("bookshelf", "support", 3, 1), ("chest", "container", 1, 1))),
    ("nursery", (("cot", "support", 2, 1), ("basket", "container", 1, 1))),
    ("porch", (("bench", "support", 2, 1), ("shoe box", "container", 1, 1))),
    ("closet", (("coat shelf", "support", 2, 1), ("trunk", "container", 1, 1))),
)


def spot(
    rng: random.Random,
    grid: list[list[str]],
    box: tuple[int, int, int, int],
    kept: set[Cell],
    size: tuple[int, int],
) -> list[Cell] | None:
    """The cells of a piece of ``size`` (width, height; turned, or one cell, where it does
    not fit) against a wall of the room ``box`` (x0, y0, width, height), in reading order;
    None if none is left. ``grid``: the map so far ('.' and '@' free)."""
    x0, y0, w, h = box
    cells = {(x, y) for x in range(x0, x0 + w) for y in range(y0, y0 + h)}
    furnished = {c for c in cells if grid[c[1]][c[0]] not in ".@"}
    pieces: dict[str, set[Cell]] = {}
    for x, y in furnished:
        pieces.setdefault(grid[y][x], set()).add((x, y))
    width, height = size
    shapes = dict.fromkeys([(width, height), (height, width), (1, 1)])
    for need, (sw, sh) in ((n, s) for n in (3, 2, 1) for s in shapes):
        spots = [(x, y) for y in range(y0, y0 + h - sh + 1) for x in range(x0, x0 + w - sw + 1)
                 if x in (x0, x0 + w - sw) or y in (y0, y0 + h - sh)]  # fmt: skip
        rng.shuffle(spots)
        for x, y in spots:
            cover = {(x + i, y + j) for i in range(sw) for j in range(sh)}
            if cover & (furnished | kept):
                continue
            free = cells - furnished - cover
            if (
                len(components(free)) == 1
                and 2 * len(free) >= len(cells)
                and all(
                    any(free.intersection(neighbours(c)) for c in p)
                    for p in [cover, *pieces.values()]
                )
                and room_to_drop(free, furnished | cover, kept, need)
            ):
                return sorted(cover, key=lambda c: (c[1], c[0]))
    return None


def room_to_drop(free: set[Cell], furniture: set[Cell], kept: set[Cell], things: int) -> bool:
    """Whether ``things`` can be set down one after the other, each on a free cell (not
    kept) that leaves the free cells one piece and every faced piece, door or thing beside a
    free one (``zones.zones_without_drop`` asks this of one; the text game counts none)."""
    free, faced = set(free), {c for c in furniture if free.intersection(neighbours(c))}
    for _ in range(things):
        cell = next((c for c in sorted(free - kept) if len(components(free - {c})) == 1
                     and all((free - {c}).intersection(neighbours(f)) for f in faced)),
                    None)  # fmt: skip
        if cell is None:
            return False
        free.discard(cell)
        faced.add(cell)
    return True
