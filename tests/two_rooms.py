"""The two-room house the reachability tests walk: a living room with the table (the key on
it) and a kitchen with the shelf (the apple on it), joined by one door at (6, 2)."""

from __future__ import annotations

from taskdecomp.scene import parse_scene
from taskdecomp.scene.model import Scene

HOUSE = """
name: two rooms
map: |
  #############
  #.@...#.....#
  #.B...D.....#
  #.....#.{pear}.C.#
  #############
rooms:
  living room: [2, 2]
  kitchen: [9, 2]
objects:
  'B': {{name: table, kind: support}}
  'C': {{name: shelf, kind: support}}
  'D': {{name: door, kind: door, state: {door}, color: red}}{pear_object}
  key: {{kind: key, color: red, on: table}}
  apple: {{kind: movable, color: red, on: shelf}}
agent: {{direction: {facing}}}
task: {{object: apple, support: table, room: living room}}
"""
DOOR, PEAR, SHELF = (6, 2), (8, 3), (10, 3)


def two_rooms(door: str = "open", *, pear: bool = False, facing: str = "east") -> Scene:
    """The house with its door ``door`` (open, closed, locked), with ``pear`` a pear on the
    kitchen's floor at :data:`PEAR`, the agent at (2, 1) facing ``facing``."""
    return parse_scene(HOUSE.format(
        door=door,
        facing=facing,
        pear="P" if pear else ".",
        pear_object="\n  'P': {name: pear, kind: movable, color: green}" if pear else "",
    ))  # fmt: skip
