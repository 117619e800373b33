"""Scene -> TextWorld game (Definitions 5-7), built with TextWorld's GameMaker.

Holds:
    AbstractionError -- what TextWorld cannot express, naming the rooms and doors at fault.
    TextGame -- the built game, its entity names, and the paths of its compiled files.
    build_game -- a scene and its tasks -> a TextWorld Game (not compiled).
    compile_game -- the same, written as .json (logic-only env) and .z8 (Inform7), cached by
        content under a cache folder.

The game's rooms are the scene's zones (:mod:`taskdecomp.scene.zones`): a room keeps its name
when it is one zone; each door is an exit on the side of each zone its cell lies on, and the
zones of one room are joined by open passages; a door with furniture in front of it is no
exit and not in the game (Scene.blocked_doors); containers, supports and movables keep their
names; keys match the locked doors of their colour.
"""

from __future__ import annotations

import contextlib
import glob
import hashlib
import json
import os
import pickle
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import textworld
from textworld import GameMaker
from textworld.generator.data import KnowledgeBase
from textworld.generator.game import Event, Game, GameOptions, Quest
from textworld.generator.text_grammar import Grammar

from taskdecomp.abstraction.knowledge import knowledge_base, logic_digest
from taskdecomp.cachefile import cache_root, read_entry, read_files, write_entry, write_files
from taskdecomp.errors import TaskdecompError
from taskdecomp.files import named, safe_slug, source_digest
from taskdecomp.scene.model import Scene
from taskdecomp.task.model import Task

__all__ = ["AbstractionError", "TextGame", "build_game", "cache_dir", "compile_game"]


class AbstractionError(TaskdecompError):
    """A game that cannot be built (no task). Two keys for one lock the scene loader refuses
    first; several doors on one side of a room, or between the same two rooms, it cuts into
    zones."""


@dataclass
class TextGame:
    """A TextWorld game of a scene and its tasks.

    Attributes:
        game: TextWorld's Game (its world, knowledge base and quest).
        scene: the scene it abstracts.
        tasks: the objectives its quest asks for, together.
        json_path / z8_path: the compiled files, once compiled.
    """

    game: Game
    scene: Scene
    tasks: tuple[Task, ...]
    json_path: Path | None = None
    z8_path: Path | None = None
    maker: GameMaker | None = field(default=None, repr=False, compare=False)

    def full(self) -> TextGame:
        """This game (a home kept in the cache, planner.homes.KeptGame, builds its own)."""
        return self

    def name_of(self, entity_id: str) -> str:
        """A TextWorld entity id ('r_0', 'c_0', 'P', 'I') -> the scene's name for it."""
        if entity_id in ("P", "I"):
            return entity_id
        return self.game.infos[entity_id].name


def goal_room(tasks: tuple[Task, ...]) -> str:
    """Where the player must end: the room of the last objective (Definition 8)."""
    return tasks[-1].room


def build_game(scene: Scene, tasks: tuple[Task, ...] | list[Task]) -> TextGame:
    """The TextWorld game of a scene whose quest is all ``tasks`` together (none: no quest).

    Raises:
        AbstractionError: the scene has what TextWorld cannot express.
    """
    tasks = tuple(tasks)
    options = GameOptions()
    options.kb = knowledge_base()
    maker = GameMaker(options)
    # the text game's rooms are the scene's zones: a room whole, or its parts
    rooms = {zone.name: maker.new_room(zone.name) for zone in scene.zones}
    entities = {}
    for link in scene.exits:
        (room_a, room_b), (side_a, side_b) = link.zones, link.sides
        path = maker.connect(getattr(rooms[room_a], side_a), getattr(rooms[room_b], side_b))
        if link.door is not None:
            entity = maker.new_door(path, name=link.door)
            entity.add_property(scene.object(link.door).state)
            entities[link.door] = entity
    for obj in scene.objects:
        if not obj.spec.door:
            entities[obj.name] = maker.new(type=obj.spec.textworld_type, name=obj.name)
            if obj.spec.opens:
                entities[obj.name].add_property(obj.state)
    for obj in scene.objects:
        if obj.spec.door:
            continue
        if obj.holder is not None:
            entities[obj.holder].add(entities[obj.name])
        else:
            rooms[scene.zone_of_object(obj.name) or ""].add(entities[obj.name])
    for key in scene.keys:
        for door in scene.door_objects:  # a blocked door is no exit: not in the game
            if door.state == "locked" and door.color == key.color and door.name in entities:
                maker.add_fact("match", entities[key.name], entities[door.name])
    maker.set_player(rooms[scene.zone_of(scene.agent_cell) or ""])
    maker.add_fact("handsfree", maker.inventory)
    if tasks:  # a task with time and no placement has no quest: its automaton is the goal
        conditions = {
            maker.new_fact(task.relation, entities[task.object], entities[task.support])
            for task in tasks
        }
        # the player ends in the goal room: in any of its zones, one winning event each
        zones = [z.name for z in scene.zones if z.room == goal_room(tasks)]
        events = [
            Event(conditions=conditions | {maker.new_fact("at", maker.player, rooms[zone])})
            for zone in zones
        ]
        maker.quests = [Quest(win_events=events)]
    files = _grammar_files(options)
    _load_grammar(files)
    # TextWorld's check of its constraints (a thing in one place, a door not both open and
    # locked) takes a tenth of a plan; the facts above hold them by construction from a
    # loaded scene (tests/abstraction: every bundled scene and home passes maker.validate())
    game = maker.build(validate=False)
    _keep_grammar(files)
    game.metadata["taskdecomp_scene"] = scene.name
    game.metadata["taskdecomp_tasks"] = [task.mission for task in tasks]
    return TextGame(game=game, scene=scene, tasks=tasks, maker=maker)


def _grammar_files(options: GameOptions) -> list[str]:
    """The text-grammar files GameMaker.build parses (TextWorld's Grammar finds them so)."""
    theme = glob.escape(options.grammar.theme) + "*.twg"
    files = glob.glob(os.path.join(KnowledgeBase.default().text_grammars_path, theme))
    return sorted(files + glob.glob(os.path.join(options.kb.text_grammars_path, theme)))


def _grammar_cache(files: list[str]) -> tuple[Path, str]:
    digest = hashlib.sha256(textworld.__version__.encode())
    for name in files:
        digest.update(name.encode() + b"\0" + Path(name).read_bytes())
    key = f"text-grammar-{digest.hexdigest()[:16]}"
    return cache_dir() / "grammar" / f"{key}.pickle", key


def _parse_grammar(files: list[str]):
    def parse(payload: bytes) -> dict:
        from textworld.textgen import TextGrammar

        parsed = pickle.loads(payload)  # our own cache's file, its digest checked
        if not isinstance(parsed, dict) or not set(files) <= set(parsed):
            raise ValueError("not the grammar of these files")
        if not all(isinstance(parsed[name], TextGrammar) for name in files):
            raise ValueError("not TextWorld's parsed grammars")
        return parsed

    return parse


def _load_grammar(files: list[str]) -> None:
    """TextWorld parses its text grammar (names and descriptions) once per process, about
    two seconds: the parsed grammar is kept in the cache, by its files' content, and read
    back here through the checked loader; a damaged entry is parsed again."""
    if all(name in Grammar._cache for name in files):
        return
    path, key = _grammar_cache(files)
    parsed = read_entry(path, key, _parse_grammar(files))
    if parsed is not None:
        Grammar._cache.update({name: parsed[name] for name in files})


def _keep_grammar(files: list[str]) -> None:
    path, key = _grammar_cache(files)
    if path.exists() or not all(name in Grammar._cache for name in files):
        return
    write_entry(path, key, pickle.dumps({name: Grammar._cache[name] for name in files}))


def cache_dir() -> Path:
    """Where compiled games are kept: $TASKDECOMP_CACHE, else ~/.cache/taskdecomp."""
    return cache_root()


def content_key(scene: Scene, tasks: tuple[Task, ...]) -> str:
    """A hash of everything the compiled game depends on."""
    content = {
        "map": scene.map_rows,
        "rooms": sorted((r.name, sorted(r.cells)) for r in scene.rooms),
        "zones": [(z.name, sorted(z.cells)) for z in scene.zones],
        "exits": [repr(e) for e in scene.exits],
        "holder_zones": sorted(scene.holder_zones.items()),
        "objects": [repr(o) for o in scene.objects],
        "agent": scene.agent_cell,
        "tasks": [repr(t) for t in tasks],
        "logic": logic_digest(),
        "code": source_digest("abstraction"),
    }
    return hashlib.sha256(json.dumps(content, sort_keys=True).encode()).hexdigest()[:20]


@contextlib.contextmanager
def _home(folder: Path):
    """HOME set to ``folder`` for a while (for the subprocesses started meanwhile)."""
    before = os.environ.get("HOME")
    os.environ["HOME"] = str(folder)
    try:
        yield
    finally:
        if before is None:
            os.environ.pop("HOME", None)
        else:
            os.environ["HOME"] = before


def compile_game(
    scene: Scene, tasks: tuple[Task, ...] | list[Task], folder: Path | None = None
) -> TextGame:
    """Build the game and compile it with the Inform7 compiler TextWorld ships.

    The .json (for TextWorld's logic-only env) and .z8 (for play) are cached by the content of
    the scene and tasks, so a second call with the same scene compiles nothing.
    """
    tasks = tuple(tasks)
    text_game = build_game(scene, tasks)
    folder = Path(folder) if folder is not None else cache_dir() / "games"
    stem = f"{safe_slug(scene.name)}-{content_key(scene, tasks)}"
    json_path, z8_path = folder / f"{stem}.json", folder / f"{stem}.z8"
    manifest = folder / f"{stem}.sha256"
    if not read_files(manifest, stem, [json_path, z8_path]):  # missing, cut or changed
        try:
            folder.mkdir(parents=True, exist_ok=True)
            _compile(text_game, folder, stem, json_path, z8_path)
        except OSError as error:
            raise named(error, folder) from error
        write_files(manifest, stem, [json_path, z8_path])
    text_game.json_path, text_game.z8_path = json_path, z8_path
    return text_game


def _compile(text_game: TextGame, folder: Path, stem: str, json_path: Path, z8_path: Path):
    with tempfile.TemporaryDirectory(dir=folder, prefix=".compile-") as tmp:
        assert text_game.maker is not None  # build_game keeps it
        with _home(Path(tmp)):  # the Inform7 compiler writes $HOME/Inform: keep it here
            tmp_z8 = text_game.maker.compile(str(Path(tmp) / f"{stem}.z8"))
        text_game.game.save(str(Path(tmp) / f"{stem}.json"))
        os.replace(Path(tmp) / f"{stem}.json", json_path)
        os.replace(tmp_z8, z8_path)
