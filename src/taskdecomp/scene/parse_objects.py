"""The objects, agent and task of a scene file: kinds, colours, states, placement, doors,
locks, the start direction and the default task.

Holds:
    ObjectParsing -- the scene parser's part that builds SceneObjects and Doors from the
        ``objects:`` mapping and the map letters, asking the kind table
        (:mod:`taskdecomp.scene.kinds`) what each kind allows, and reads ``agent:`` and
        ``task:``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NoReturn

from taskdecomp.scene.errors import SceneFieldError, SceneObjectError, SceneRoomError
from taskdecomp.scene.errors import did_you_mean as _did_you_mean
from taskdecomp.scene.geometry import STEPS
from taskdecomp.scene.kinds import KINDS
from taskdecomp.scene.model import COLORS, DIRECTIONS, Cell, Door, SceneObject

__all__ = ["OBJECT_FIELDS", "ObjectParsing"]

OBJECT_FIELDS = ("name", "kind", "state", "color", "in", "on", "aliases")
TEXT_FIELDS = ("name", "state", "in", "on")
AGENT_FIELDS = ("direction",)
TASK_FIELDS = ("object", "support", "room")


class ObjectParsing:
    """Mixed into the scene parser, which gives ``fail``, ``fail_at_cell``,
    ``check_fields`` and (from RoomParsing) ``read_aliases`` and ``claim_name``."""

    fail: Callable[..., NoReturn]
    fail_at_cell: Callable[..., NoReturn]
    check_fields: Any
    mapping: Any
    read_aliases: Any
    claim_name: Any
    pieces: dict[str, tuple[Cell, ...]]

    def build_objects(self, legend, letters, rooms) -> tuple[SceneObject, ...]:
        taken = {room.name.lower(): ("rooms", room.name) for room in rooms}
        for room in rooms:
            for alias in room.aliases:
                self.claim_name(taken, alias, ("rooms", room.name, "aliases"), "alias")
        entries = []
        for key, entry in legend.items():
            path = ("objects", key)
            if not isinstance(entry, dict):
                self.fail(SceneObjectError, "must be a mapping like {kind: ..., color: ...}", path)
            self.check_fields(entry, OBJECT_FIELDS, path)
            for field in TEXT_FIELDS:  # their text itself is checked as the file is read
                if entry.get(field) is not None and not isinstance(entry[field], str):
                    self.fail(SceneObjectError, f"must be text, not {type(entry[field]).__name__}",
                              (*path, field), f"Write '{field}: ...' as one name")  # fmt: skip
            kind = entry.get("kind")
            if kind is None:
                self.fail(
                    SceneObjectError, "has no kind", path, f"Add 'kind:', one of {', '.join(KINDS)}"
                )
            if not isinstance(kind, str) or kind not in KINDS:
                self.fail(
                    SceneObjectError,
                    f"unknown kind '{kind}'",
                    (*path, "kind"),
                    _did_you_mean(kind, KINDS),
                )
            is_letter = len(str(key)) == 1
            if is_letter and key not in letters:
                self.fail(
                    SceneObjectError,
                    f"letter '{key}' is not on the map",
                    path,
                    "Put the letter on the map, or give the object a name as its key",
                )
            if is_letter and "name" not in entry:
                self.fail(SceneObjectError, "a map letter needs a name", path, "Add 'name: ...'")
            name = str(entry.get("name", key))
            if not is_letter and name != str(key):
                self.fail(
                    SceneObjectError,
                    f"name '{name}' differs from its key '{key}'",
                    (*path, "name"),
                    "Drop 'name:' or make it equal the key",
                )
            if name.lower() in taken:
                other = ".".join(str(p) for p in taken[name.lower()])
                self.fail(
                    SceneObjectError,
                    f"name '{name}' is already used by {other}",
                    (*path, "name") if is_letter else path,
                    "Give each object and room its own name",
                )
            taken[name.lower()] = path
            aliases = self.read_aliases(entry.get("aliases"), path)
            for alias in aliases:
                self.claim_name(taken, alias, (*path, "aliases"), "alias")
            color = entry.get("color", KINDS[kind].color)
            if color not in COLORS:
                self.fail(
                    SceneObjectError,
                    f"unknown color '{color}'",
                    (*path, "color"),
                    _did_you_mean(color, COLORS),
                )
            entries.append((key, entry, name, kind, color, is_letter, aliases))

        kinds_by_name = {name: kind for _, _, name, kind, _, _, _ in entries}
        cells_by_name = {name: letters[key] for key, _, name, _, _, letter, _ in entries if letter}
        objects = []
        for key, entry, name, kind, color, is_letter, aliases in entries:
            path = ("objects", key)
            state = self.object_state(entry, kind, path)
            relation, holder = self.placement(entry, kind, is_letter, kinds_by_name, path)
            if holder is not None and holder not in cells_by_name:
                self.fail(
                    SceneObjectError, f"'{holder}' is itself not on the map", (*path, relation)
                )
            cell = letters[key] if is_letter or holder is None else cells_by_name[holder]
            objects.append(
                SceneObject(
                    name=name,
                    kind=kind,
                    color=color,
                    state=state,
                    cell=cell,
                    letter=key if is_letter else None,
                    holder=holder,
                    relation=relation,
                    aliases=aliases,
                    cells=self.pieces[key] if is_letter and len(self.pieces[key]) > 1 else (),
                )
            )
        return tuple(objects)

    def object_state(self, entry: dict, kind: str, path) -> str | None:
        allowed = KINDS[kind].states
        if "state" not in entry:
            return KINDS[kind].default_state
        state = entry["state"]
        if not allowed:
            self.fail(
                SceneObjectError, f"a {kind} has no state", (*path, "state"), "Remove 'state:'"
            )
        if state not in allowed:
            self.fail(
                SceneObjectError,
                f"a {kind} cannot be '{state}'",
                (*path, "state"),
                _did_you_mean(state, allowed),
            )
        return state

    def placement(
        self, entry, kind, is_letter, kinds_by_name, path
    ) -> tuple[str | None, str | None]:
        given = [rel for rel in ("in", "on") if rel in entry]
        if len(given) > 1:
            self.fail(SceneObjectError, "is both 'in' and 'on' something", path, "Keep one of them")
        if not given:
            if not is_letter:
                what = "'in: CONTAINER' or 'on: SUPPORT'" if KINDS[kind].movable else "a map letter"
                self.fail(
                    SceneObjectError,
                    "is not on the map and not in or on anything",
                    path,
                    f"Give it {what}",
                )
            return None, None
        relation = given[0]
        holder = str(entry[relation])
        field = (*path, relation)
        if not KINDS[kind].movable:
            self.fail(
                SceneObjectError,
                f"a {kind} cannot be {relation} something",
                field,
                "Only movables and keys can",
            )
        if is_letter:
            self.fail(
                SceneObjectError,
                f"is on the map and also {relation} '{holder}'",
                field,
                f"Remove its letter from the map or remove '{relation}:'",
            )
        wanted = "container" if relation == "in" else "support"
        if holder not in kinds_by_name:
            holders = [n for n, k in kinds_by_name.items() if KINDS[k].holds == relation]
            self.fail(
                SceneObjectError,
                f"no object named '{holder}'",
                field,
                _did_you_mean(holder, holders)
                if holders
                else f"The scene has no {wanted}: add one to the objects",
            )
        if KINDS[kinds_by_name[holder]].holds != relation:
            self.fail(
                SceneObjectError,
                f"'{holder}' is a {kinds_by_name[holder]}, not a {wanted}",
                field,
                "Things go 'in:' a container and 'on:' a support",
            )
        return relation, holder

    def build_door(self, door: SceneObject, room_of: dict[Cell, str]) -> Door:
        x, y = door.cell
        for side_a, side_b in (("west", "east"), ("north", "south")):
            (ax, ay), (bx, by) = STEPS[side_a], STEPS[side_b]
            room_a, room_b = room_of.get((x + ax, y + ay)), room_of.get((x + bx, y + by))
            across = [
                room_of.get((x + dx, y + dy))
                for dx, dy in (STEPS[s] for s in STEPS if s not in (side_a, side_b))
            ]
            if room_a and room_b and room_a != room_b and not any(across):
                # the door lies on room_a's side_b wall and on room_b's side_a wall
                return Door(door.name, door.cell, (room_a, room_b), (side_b, side_a))
        self.fail_at_cell(
            SceneObjectError,
            f"door '{door.letter}' ({door.name}) is not between two rooms",
            door.cell,
            "Put a door in a wall with a different room on each side and wall on the other two",
        )

    def check_locks(self, objects: tuple[SceneObject, ...]) -> None:
        key_colors = {obj.color for obj in objects if KINDS[obj.kind].unlocks}
        for obj in objects:
            if KINDS[obj.kind].door and obj.state == "locked" and obj.color not in key_colors:
                self.fail(
                    SceneObjectError,
                    f"locked door '{obj.name}' has no {obj.color} key anywhere",
                    ("objects", obj.letter, "state"),
                    f"Add a key with 'kind: key, color: {obj.color}', or make the door closed",
                )

    def check_doors(self, objects: tuple[SceneObject, ...], doors: tuple[Door, ...]) -> None:
        """A key matches one lock. (Several doors on one side of a room, or between the same
        two rooms, are cut into zones: :mod:`taskdecomp.scene.zones`.)"""
        locked = [o for o in objects if KINDS[o.kind].door and o.state == "locked"]
        keys = [o for o in objects if KINDS[o.kind].unlocks]
        for lock in locked:
            mine = [k.name for k in keys if k.color == lock.color]
            same = [d.name for d in locked if d.color == lock.color]
            if len(mine) > 1 or len(same) > 1:
                self.fail(
                    SceneObjectError,
                    f"locked door '{lock.name}' shares its colour {lock.color} with "
                    + (f"{len(mine)} keys ({', '.join(mine)})" if len(mine) > 1
                       else f"{len(same)} locked doors ({', '.join(same)})")
                    + "; a key matches one lock",
                    ("objects", lock.letter, "color"),
                    "Give each locked door and its one key a colour of their own",
                )  # fmt: skip

    def check_reachable(self, rooms, doors: tuple[Door, ...], agent_room: str | None) -> None:
        """Every room can be reached from the agent's through doors (locked ones too: their
        keys are checked apart), else nothing in it could ever be used."""
        reached, frontier = {agent_room}, [agent_room]
        while frontier:
            room = frontier.pop()
            for door in doors:
                if room in door.rooms:
                    other = door.rooms[1] if door.rooms[0] == room else door.rooms[0]
                    if other not in reached:
                        reached.add(other)
                        frontier.append(other)
        for room in rooms:
            if room.name not in reached:
                self.fail(
                    SceneRoomError,
                    f"the {room.name} cannot be reached from the {agent_room}, where the agent "
                    "starts: no chain of doors leads there",
                    ("rooms", room.name),
                    "Put a door in a wall between it and a room the agent can reach",
                )

    def check_task(self, task: dict[str, str], objects, rooms, room_of, path=("task",)) -> None:
        """The default task names a movable, a container or support, and the room it is in
        (the support's, when the file leaves it out)."""
        by_name = {obj.name: obj for obj in objects}
        movables = [o.name for o in objects if KINDS[o.kind].movable]
        holders = [o.name for o in objects if KINDS[o.kind].holds]
        if task["object"] not in movables:
            self.fail(SceneFieldError, f"'{task['object']}' is not a movable object of the scene",
                      (*path, "object"), _did_you_mean(task["object"], movables))  # fmt: skip
        if task["support"] not in holders:
            self.fail(SceneFieldError,
                      f"'{task['support']}' is not a support or container of the scene",
                      (*path, "support"), _did_you_mean(task["support"], holders))  # fmt: skip
        names = [r.name for r in rooms]
        task.setdefault("room", room_of.get(by_name[task["support"]].cell) or "")
        if task["room"] not in names:
            self.fail(SceneFieldError, f"'{task['room']}' is not a room of the scene",
                      (*path, "room"), _did_you_mean(task["room"], names))  # fmt: skip
        where = room_of.get(by_name[task["support"]].cell)
        if where != task["room"]:
            fix = f"Write 'room: {where}' or choose a support there"
            self.fail(SceneFieldError,
                      f"the {task['support']} is in the {where}, not in the {task['room']}",
                      (*path, "room"), fix)  # fmt: skip

    def parse_agent(self, data: dict) -> int | None:
        agent = self.mapping(data, "agent", (), required=False)
        self.check_fields(agent, AGENT_FIELDS, ("agent",))
        direction = agent.get("direction", "random")
        choices = ("random", *DIRECTIONS)
        if direction not in choices:
            self.fail(
                SceneFieldError,
                f"unknown direction '{direction}'",
                ("agent", "direction"),
                _did_you_mean(direction, choices),
            )
        return None if direction == "random" else DIRECTIONS.index(direction)

    def parse_task(self, data: dict) -> list[dict[str, str]]:
        """``task:`` as one objective {object, support, room} or a list of them (planned
        together); [] when there is none."""
        if "task" not in data:
            return []
        entries = data["task"] if isinstance(data["task"], list) else [None]
        if not entries or len(entries) > 3:
            self.fail(SceneFieldError, "a task list has 1 to 3 objectives", ("task",))
        objectives = []
        for i, entry in enumerate(entries):
            path: tuple[Any, ...] = ("task",) if entry is None else ("task", i)
            task = self.mapping(data, "task", (), required=True) if entry is None else entry
            if not isinstance(task, dict):
                self.fail(SceneFieldError, "must be a mapping {object, support, room}", path)
            self.check_fields(task, TASK_FIELDS, path)
            for key in TASK_FIELDS[:2]:  # the room, when left out, is the support's
                if key not in task:
                    self.fail(
                        SceneFieldError,
                        f"missing '{key}'",
                        path,
                        "A task is {object, support, room}",
                    )
            objectives.append({key: str(task[key]) for key in TASK_FIELDS if key in task})
        return objectives
