"""Sub-tasks: the plan's commands parsed, and the merge of Section 2.7a.

Holds:
    SubTask -- one manipulation of sigma' (open, close, take, put, insert, drop).
    merge -- sigma -> sigma': navigation dropped, 'unlock d with k' and the next 'open d'
        folded into one (MiniGrid's toggle unlocks and opens a door in one action).

The sub-task list is the only thing that crosses from the TextWorld side to the MiniGrid
side; its JSON form (``SubTask.to_dict``) is what the reward wrapper reads.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from taskdecomp.abstraction.commands import PlanError, parse_game_command
from taskdecomp.scene.model import Scene

__all__ = ["PlanError", "SubTask", "check_subtasks", "merge"]

#: sub-task verbs and the rule of Section 2.7b each follows (drop is ours: faithful plans
#: put a key down on the floor before taking the apple).
RULES = {
    "open": "R1.1",
    "close": "R1.2",
    "take": "R2.1",
    "put": "R2.2",
    "insert": "R2.3",
    "drop": "R2.4 (drop on the floor)",
}


@dataclass(frozen=True)
class SubTask:
    """One manipulation sub-task of sigma'.

    Attributes:
        verb: open, close, take, put, insert or drop.
        object: what is opened, closed, taken, put, inserted or dropped.
        target: the container or support taken from, put on or inserted into, if any.
        key: for 'open' of a locked door, the key that unlocks it.
    """

    verb: str
    object: str
    target: str | None = None
    key: str | None = None

    @property
    def text(self) -> str:
        if self.verb == "take" and self.target:
            return f"take {self.object} from {self.target}"
        if self.verb == "put":
            return f"put {self.object} on {self.target}"
        if self.verb == "insert":
            return f"insert {self.object} into {self.target}"
        if self.verb == "open" and self.key:
            return f"open {self.object} (unlock with {self.key})"
        return f"{self.verb} {self.object}"

    @property
    def rule(self) -> str:
        return RULES[self.verb]

    def to_dict(self) -> dict:
        return {**asdict(self), "text": self.text, "rule": self.rule}

    @classmethod
    def from_dict(cls, data: dict, where: str = "sub-task") -> SubTask:
        if not isinstance(data, dict) or data.get("verb") not in RULES or "object" not in data:
            raise PlanError(
                f"{where}: a sub-task is {{verb, object[, target, key]}} with verb one of "
                f"{', '.join(RULES)}; got {data!r}"
            )
        for field in ("object", "target", "key"):
            if not isinstance(data.get(field, ""), (str, type(None))) or data.get(field) == "":
                raise PlanError(
                    f"{where}: field '{field}' must be the name of an object, got {data[field]!r}"
                )
        return cls(data["verb"], data["object"], data.get("target"), data.get("key"))


def check_subtasks(scene: Scene, subtasks, where: str = "sub-task") -> None:
    """Raise PlanError unless each sub-task acts on what it can act on in ``scene``: open
    and close an opening thing (with a key of its colour to open a locked door), take,
    put, insert and drop a movable, put on a support, insert into a container."""
    by_name = {obj.name: obj for obj in scene.objects}
    for number, sub in enumerate(subtasks, start=1):
        place = f"{where} {number}"
        if not isinstance(sub, SubTask):
            raise PlanError(f"{place} is a {type(sub).__name__}, not a SubTask")
        for name in (sub.object, sub.target, sub.key):
            if name is not None and name not in by_name:
                raise PlanError(
                    f"{place} '{sub.text}': '{name}' is not an object of {scene.label}; it has: "
                    f"{', '.join(sorted(by_name))}"
                )
        thing = by_name[sub.object].spec
        target = by_name[sub.target].spec if sub.target is not None else None
        wrong = None
        if sub.verb in ("open", "close"):
            if not thing.opens:
                wrong = f"a {thing.name} does not open or close"
            elif sub.target is not None:
                wrong = f"'{sub.verb}' takes no target"
            elif sub.key is not None:
                key = by_name[sub.key]
                start = by_name[sub.object]
                if sub.verb == "close" or not key.spec.unlocks or key.color != start.color:
                    wrong = f"'{sub.key}' cannot unlock the {start.color} {sub.object}"
        elif not thing.movable:
            wrong = f"a {thing.name} cannot be carried"
        elif sub.key is not None:
            wrong = f"'{sub.verb}' takes no key"
        elif sub.verb == "take" and target is not None and not target.holds:
            wrong = f"nothing is taken from a {target.name}"
        elif sub.verb in ("put", "insert") and (
            target is None or target.holds != ("on" if sub.verb == "put" else "in")
        ):
            wanted = "a support" if sub.verb == "put" else "a container"
            wrong = f"'{sub.verb}' needs {wanted} as its target, got {sub.target}"
        elif sub.verb == "drop" and sub.target is not None:
            wrong = "'drop' takes no target (it drops on the floor)"
        if wrong:
            raise PlanError(f"{place} '{sub.text}': {wrong}")


def merge(scene: Scene, commands: tuple[str, ...] | list[str]) -> tuple[SubTask, ...]:
    """sigma -> sigma' (Section 2.7a).

    'unlock d with k' and the next 'open d' become one 'open d' sub-task at the unlock's
    place: MiniGrid's toggle opens the door as it unlocks it, while the key is in hand, even
    when the TextWorld plan puts the key down between the two.
    """
    subtasks: list[SubTask] = []
    unlocked: set[str] = set()  # doors whose 'open' was already folded into their unlock
    for text in commands:
        command = parse_game_command(scene, text)
        if command.verb == "go":
            continue
        if command.verb == "unlock":
            subtasks.append(SubTask("open", command.object, key=command.target))
            unlocked.add(command.object)
        elif command.verb == "lock":
            raise PlanError(f"{scene.label}: '{text}': MiniGrid cannot lock a door again")
        elif command.verb == "open" and command.object in unlocked:
            unlocked.discard(command.object)
        else:
            subtasks.append(SubTask(command.verb, command.object, command.target))
    return tuple(subtasks)
