"""A home's grounded game kept in the cache: a new command on a home planned before is
planned without loading TextWorld.

Holds:
    Arg, Fact -- a fact of the grounded game as plain tuples (its predicate, each argument's
        entity id and type), printed as TextWorld prints its Proposition: ``in(o_1: o, I)``.
    KeptHome -- what is kept of a home: the grounding's facts and actions for the verbs the
        quest planner grounds (:data:`~taskdecomp.planner.grounded.SKIPPED_VERBS` left out),
        the start's facts, and each entity's id, type and scene name.
    KeptGame -- a quest on a kept home: what :class:`~taskdecomp.planner.grounded.GroundedGame`
        reads of a TextGame (``parts``, ``name_of``, ``scene``), the TextWorld game built only
        when asked (``full``: why a task has no plan, another set of verbs).
    quest_game -- the GroundedGame of a plain quest: from the kept home when the cache holds
        it, else from the TextWorld game, whose home is kept then.

Why it is the same game. The TextWorld game of a scene (:func:`~taskdecomp.abstraction.game.
build_game`) is its world, which the scene alone makes, and the quest, which the tasks make:
each task's ``relation(thing, holder)`` and the player in a zone of the goal room, one winning
event per zone. The grounding is of the world alone. So the kept home, keyed by the scene's
world (every field of the Scene but its name, description and tasks), TextWorld's version,
the logic files and the planner's and abstraction's code, and a quest built from the kept ids
as build_game builds it, give the GroundedGame the TextWorld game gives: the same facts in
the same order, actions, start and goal (``tests/planner/test_homes.py`` checks it on every
bundled scene and home and on generated houses, plan for plan).
"""

from __future__ import annotations

import dataclasses
import hashlib
import pickle
from dataclasses import dataclass
from typing import TYPE_CHECKING, NamedTuple

from taskdecomp.abstraction.default_logic import keep, logic_digest
from taskdecomp.cachefile import cache_root, read_entry
from taskdecomp.files import source_digest
from taskdecomp.planner.grounded import SKIPPED_VERBS, GroundedGame, game_parts
from taskdecomp.scene.model import Scene
from taskdecomp.task.model import Task

if TYPE_CHECKING:
    from taskdecomp.abstraction.game import TextGame

__all__ = ["Arg", "Fact", "KeptGame", "KeptHome", "quest_game"]

HOME_FORMAT = "kept-home/1"
#: the Scene's fields that are not its world: the text game's facts never read them
NOT_THE_WORLD = ("name", "description", "task", "objectives", "source", "spec", "spec_line")


class Arg(NamedTuple):
    """An argument of a fact: an entity id ('o_1', 'r_0', 'P', 'I') and its type."""

    name: str
    type: str

    def __str__(self) -> str:
        return self.name if self.type == self.name else f"{self.name}: {self.type}"


class Fact(NamedTuple):
    """A fact of the grounded game: its predicate and arguments."""

    name: str
    arguments: tuple[Arg, ...]

    def __str__(self) -> str:
        return f"{self.name}({', '.join(map(str, self.arguments))})"


def _fact(proposition) -> Fact:
    return Fact(proposition.name, tuple(Arg(v.name, v.type) for v in proposition.arguments))


@dataclass(frozen=True)
class KeptHome:
    """What is kept of a home (see the module docstring)."""

    facts: tuple[Fact, ...]
    actions: tuple[tuple[str, tuple[int, ...], tuple[int, ...]], ...]
    start: tuple[Fact, ...]
    #: entity id -> the scene's name for it
    names: dict[str, str]
    #: a thing's (a door's, a piece of furniture's) name -> its entity
    things: dict[str, Arg]
    #: a zone's name -> its entity
    zones: dict[str, Arg]


class KeptGame:
    """The quest of ``tasks`` on a kept home (see the module docstring)."""

    def __init__(self, home: KeptHome, scene: Scene, tasks: tuple[Task, ...]) -> None:
        self.home, self.scene, self.tasks = home, scene, tuple(tasks)
        self._full: TextGame | None = None

    def name_of(self, entity_id: str) -> str:
        """An entity id -> the scene's name for it (as TextGame.name_of)."""
        return entity_id if entity_id in ("P", "I") else self.home.names[entity_id]

    def parts(self, leave_out) -> tuple[list, list, list, list]:
        """The grounding's facts and actions, the start's facts and each winning event's
        facts (:func:`~taskdecomp.planner.grounded.game_parts`)."""
        if set(leave_out) != SKIPPED_VERBS:  # not the verbs kept: TextWorld's game
            return game_parts(self.full(), leave_out)
        home = self.home
        return list(home.facts), list(home.actions), list(home.start), self._events()

    def _events(self) -> list[list[Fact]]:
        if not self.tasks:
            return [[]]
        things = self.home.things
        conditions = {
            Fact(task.relation, (things[task.object], things[task.support])) for task in self.tasks
        }
        room = self.tasks[-1].room  # the goal room, as build_game's (abstraction.game.goal_room)
        player = Arg("P", "P")
        return [
            [*sorted(conditions), Fact("at", (player, self.home.zones[zone.name]))]
            for zone in self.scene.zones
            if zone.room == room
        ]

    def full(self) -> TextGame:
        """The TextWorld game of this quest (built once)."""
        if self._full is None:
            from taskdecomp.abstraction.game import build_game

            self._full = build_game(self.scene, self.tasks)
        return self._full


def quest_game(scene: Scene, tasks: tuple[Task, ...] | list[Task]) -> GroundedGame:
    """The GroundedGame of the quest of ``tasks`` (all together) on ``scene``, pruned: from
    the home kept in the cache when there is one, else from the TextWorld game (and the home
    is kept)."""
    tasks = tuple(tasks)
    key = home_key(scene)
    path = cache_root() / "homes" / f"{key}.pickle"
    home = read_entry(path, key, _parse_home)  # the checked loader of every cache entry
    if home is not None:
        return GroundedGame(KeptGame(home, scene, tasks))
    from taskdecomp.abstraction.game import build_game

    text_game = build_game(scene, tasks)
    grounded = GroundedGame(text_game)
    keep(path, key, kept_home(text_game))
    return grounded


def kept_home(text_game) -> KeptHome:
    """What is kept of the home of a TextGame (TextWorld loaded)."""
    from taskdecomp.planner.grounding import ground

    game = text_game.game
    facts, actions = ground(text_game, SKIPPED_VERBS)
    entities = {
        key: Arg(key, info.type) for key, info in game.infos.items() if info.name is not None
    }
    zones = {info.name: entities[key] for key, info in game.infos.items() if info.type == "r"}
    things = {
        info.name: entities[key]
        for key, info in game.infos.items()
        if info.type != "r" and key in entities
    }
    return KeptHome(
        facts=tuple(_fact(f) for f in facts),
        actions=tuple(actions),
        start=tuple(_fact(f) for f in game.world.state.facts),
        names={key: info.name for key, info in game.infos.items() if info.name is not None},
        things=things,
        zones=zones,
    )


def home_key(scene: Scene) -> str:
    """The cache key of a scene's home (see the module docstring)."""
    world = [
        (field.name, _canonical(getattr(scene, field.name)))
        for field in dataclasses.fields(scene)
        if field.name not in NOT_THE_WORLD and not field.name.startswith("_")
    ]
    content = [
        HOME_FORMAT,
        logic_digest(),
        source_digest("planner", "abstraction", "scene"),
        sorted(SKIPPED_VERBS),
        world,
    ]
    return hashlib.sha256(repr(content).encode()).hexdigest()[:24]


def _canonical(value):
    """``value`` with its sets and dicts in a fixed order (a string's hash, and so a set's
    order, differs from process to process)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return (
            type(value).__name__,
            *(
                (f.name, _canonical(getattr(value, f.name)))
                for f in dataclasses.fields(value)
                if not f.name.startswith("_")
            ),
        )
    if isinstance(value, set | frozenset):
        return ("set", *sorted(repr(_canonical(v)) for v in value))
    if isinstance(value, dict):
        return ("dict", *sorted(repr((_canonical(k), _canonical(v))) for k, v in value.items()))
    if isinstance(value, list | tuple):
        return tuple(_canonical(v) for v in value)
    return value


def _parse_home(payload: bytes) -> KeptHome:
    found = pickle.loads(payload)  # our own cache's file, its digest checked
    if not (isinstance(found, KeptHome) and all(isinstance(f, Fact) for f in found.facts)):
        raise ValueError("not a kept home")
    return found
