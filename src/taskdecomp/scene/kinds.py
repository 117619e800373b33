"""The kinds of object a scene may hold, in one table.

Holds:
    Kind -- what every layer needs to know of a kind: whether it is carried, what it holds
        and how ("in" or "on"), whether it opens and locks, the states a scene file may give
        it, its default colour, its TextWorld type and the MiniGrid object that stands for it.
    KINDS -- kind name -> Kind, in the order messages list them.
    kind_of -- the Kind of a name (KeyError for an unknown one; the loader reports those).

Code below and above this module asks a kind's flags (``kind_of(obj.kind).holds``), never
its name, so a new kind is one row here (and a MiniGrid object class if none fits).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["KINDS", "Kind", "kind_of"]


@dataclass(frozen=True)
class Kind:
    """One kind of scene object.

    Attributes:
        name: as a scene file spells it (``kind: container``).
        movable: the agent can take, put and drop it.
        holds: "in" for a container, "on" for a support, None for a kind that holds nothing.
        opens: the agent opens and closes it (a door, a container).
        door: it stands in a wall between two rooms.
        unlocks: it unlocks the locked door of its colour (a key).
        states: the ``state:`` values a scene file may give it.
        default_state: its state when the scene file gives none.
        color: the colour it takes when the scene file gives none.
        textworld_type: its type in TextWorld's knowledge base (``o``, ``k``, ``c``, ``s``,
            ``d``).
        minigrid: the MiniGrid object standing for it, ``module:factory``, called as
            ``factory(name, color, state)`` (a string, so this table imports no simulator).
    """

    name: str
    movable: bool = False
    holds: str | None = None
    opens: bool = False
    door: bool = False
    unlocks: bool = False
    states: tuple[str, ...] = ()
    default_state: str | None = None
    color: str = "red"
    textworld_type: str = "o"
    minigrid: str = "taskdecomp.simulator.objects:make_movable"


KINDS: dict[str, Kind] = {
    kind.name: kind
    for kind in (
        Kind("movable", movable=True),
        Kind(
            "key",
            movable=True,
            unlocks=True,
            color="yellow",
            textworld_type="k",
            minigrid="taskdecomp.simulator.objects:make_key",
        ),
        Kind(
            "container",
            holds="in",
            opens=True,
            states=("open", "closed"),
            default_state="closed",
            color="blue",
            textworld_type="c",
            minigrid="taskdecomp.simulator.objects:make_container",
        ),
        Kind(
            "support",
            holds="on",
            color="purple",
            textworld_type="s",
            minigrid="taskdecomp.simulator.objects:make_support",
        ),
        Kind(
            "door",
            opens=True,
            door=True,
            states=("open", "closed", "locked"),
            default_state="closed",
            color="yellow",
            textworld_type="d",
            minigrid="taskdecomp.simulator.objects:make_door",
        ),
    )
}


def kind_of(name: str) -> Kind:
    """The Kind called ``name``."""
    return KINDS[name]
