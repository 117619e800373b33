"""MiniGrid objects for a home: containers, supports and named movables.

Holds:
    Container -- a fridge, a box: toggle opens and closes it; while open, pickup in front of it
        takes what is inside and drop in front of it puts the carried object inside.
    Support -- a table, a counter: drop in front of it puts the carried object on it, pickup
        takes it back.
    Movable -- a named ball-like object (an apple); stock MiniGrid keys serve as keys.

Observation encoding (MiniGrid's (type, colour, state) per cell):

    ============  =====  ===========================================================
    object        type   state
    ============  =====  ===========================================================
    door (stock)  4      0 open, 1 closed, 2 locked
    key (stock)   5      0
    movable       6      0 (MiniGrid's ball)
    container     11     0 open and empty, 1 closed, 2 + colour of the top item when
                         open and holding something (2..7)
    support       12     0 empty, 1 + colour of the top item (1..6)
    ============  =====  ===========================================================

A closed container hides what is inside, as a real fridge does. Colours are MiniGrid's
COLOR_TO_IDX (red 0, green 1, blue 2, purple 3, yellow 4, grey 5). Importing this module adds
"container" and "support" to MiniGrid's OBJECT_TO_IDX so WorldObj accepts them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from minigrid.core.constants import COLOR_TO_IDX, COLORS, IDX_TO_OBJECT, OBJECT_TO_IDX
from minigrid.core.world_object import Ball, Door, Key, WorldObj
from minigrid.utils.rendering import fill_coords, point_in_circle, point_in_rect

if TYPE_CHECKING:
    from minigrid.minigrid_env import MiniGridEnv

__all__ = [
    "CONTAINER_TYPE",
    "SUPPORT_TYPE",
    "Container",
    "Holder",
    "Key",
    "Movable",
    "Support",
    "build_object",
    "make_container",
    "make_door",
    "make_key",
    "make_movable",
    "make_support",
]

CONTAINER_TYPE, SUPPORT_TYPE = 11, 12
for _type_name, _index in (("container", CONTAINER_TYPE), ("support", SUPPORT_TYPE)):
    OBJECT_TO_IDX.setdefault(_type_name, _index)
    IDX_TO_OBJECT.setdefault(_index, _type_name)


class Movable(Ball):
    """A movable object with a name; drawn and encoded as MiniGrid's ball."""

    def __init__(self, name: str, color: str = "red") -> None:
        super().__init__(color)
        self.name = name


class Holder(WorldObj):
    """What containers and supports share: a stack of items, the top one taken first."""

    def __init__(self, type_name: str, name: str, color: str) -> None:
        super().__init__(type_name, color)
        self.name = name
        self.items: list[WorldObj] = []

    def accepts(self) -> bool:
        """Whether a drop in front of it puts the carried object in or on it now."""
        return True

    def gives(self) -> bool:
        """Whether a pickup in front of it takes its top item now."""
        return bool(self.items)

    def _top_color(self) -> int:
        return COLOR_TO_IDX[self.items[-1].color]

    def _render_top_item(self, img, cy: float) -> None:
        if self.items:
            fill_coords(img, point_in_circle(0.5, cy, 0.16), COLORS[self.items[-1].color])


class Container(Holder):
    """A container (fridge): opens and closes; never walkable, never carried."""

    def __init__(self, name: str, color: str = "blue", is_open: bool = False) -> None:
        super().__init__("container", name, color)
        self.is_open = is_open

    def toggle(self, env: MiniGridEnv, pos: tuple[int, int]) -> bool:
        self.is_open = not self.is_open
        return True

    def accepts(self) -> bool:
        return self.is_open

    def gives(self) -> bool:
        return self.is_open and bool(self.items)

    def encode(self) -> tuple[int, int, int]:
        if not self.is_open:
            return (CONTAINER_TYPE, COLOR_TO_IDX[self.color], 1)
        state = 2 + self._top_color() if self.items else 0
        return (CONTAINER_TYPE, COLOR_TO_IDX[self.color], state)

    def render(self, img):
        color = COLORS[self.color]
        fill_coords(img, point_in_rect(0.15, 0.85, 0.06, 0.94), color)
        if self.is_open:
            # the door swung aside: a dark inside and what it holds
            fill_coords(img, point_in_rect(0.22, 0.78, 0.13, 0.87), (20, 20, 20))
            self._render_top_item(img, 0.5)
        else:
            fill_coords(img, point_in_rect(0.15, 0.85, 0.40, 0.43), (0, 0, 0))
            fill_coords(img, point_in_rect(0.70, 0.76, 0.16, 0.34), (230, 230, 230))
            fill_coords(img, point_in_rect(0.70, 0.76, 0.50, 0.80), (230, 230, 230))


class Support(Holder):
    """A support (table): not walkable; things are put on it and taken back."""

    def __init__(self, name: str, color: str = "purple") -> None:
        super().__init__("support", name, color)

    def encode(self) -> tuple[int, int, int]:
        state = 1 + self._top_color() if self.items else 0
        return (SUPPORT_TYPE, COLOR_TO_IDX[self.color], state)

    def render(self, img):
        color = COLORS[self.color]
        fill_coords(img, point_in_rect(0.08, 0.92, 0.45, 0.58), color)  # top
        fill_coords(img, point_in_rect(0.14, 0.22, 0.58, 0.92), color)  # legs
        fill_coords(img, point_in_rect(0.78, 0.86, 0.58, 0.92), color)
        self._render_top_item(img, 0.28)


# -- the factories the kind table names (taskdecomp.scene.kinds), as factory(name, color, state)


def make_movable(name: str, color: str, state: str | None) -> WorldObj:
    return Movable(name, color)


def make_key(name: str, color: str, state: str | None) -> WorldObj:
    return Key(color)


def make_container(name: str, color: str, state: str | None) -> WorldObj:
    return Container(name, color, is_open=state == "open")


def make_support(name: str, color: str, state: str | None) -> WorldObj:
    return Support(name, color)


def make_door(name: str, color: str, state: str | None) -> WorldObj:
    return Door(color, is_open=state == "open", is_locked=state == "locked")


_FACTORIES: dict[str, object] = {}


def build_object(obj) -> WorldObj:
    """The MiniGrid object of a SceneObject, built by its kind's factory, named as in the
    scene."""
    entry = obj.spec.minigrid
    factory = _FACTORIES.get(entry)
    if factory is None:
        import importlib

        module, _, name = entry.partition(":")
        factory = _FACTORIES[entry] = getattr(importlib.import_module(module), name)
    world = factory(obj.name, obj.color, obj.state)  # type: ignore[operator]
    world.name = obj.name
    return world
