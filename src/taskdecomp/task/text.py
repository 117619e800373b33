"""Commands in a person's words -> tasks: the parser's entry point.

Holds:
    Reading -- the tasks a command asks for, the roles of each (thing, source, destination,
        room), the notes on how words were mapped, and the corrections applied.
    parse_command -- (scene, "take the apple out of the fridge and put it on the table") ->
        Reading: the tasks, the roles found, notes and corrections.
    parse_text -- the tasks alone.
    task_of -- a Task, a command of one objective, or None (the scene's default) -> Task.

Three stages: the scene's Vocabulary classes the words (:mod:`taskdecomp.task.words`: names
and aliases, the grammar's phrases, near misses), lark parses the classes into clauses
(:mod:`taskdecomp.task.grammar`), and the clauses are read against the scene into checked
tasks (:mod:`taskdecomp.task.reading`). Nothing is guessed silently: a near miss is applied
only when ``confirm`` accepts it, and every mapping that is not word for word is a note.
"""

from __future__ import annotations

import re
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field

from taskdecomp.inputs import text_fault
from taskdecomp.scene.model import Scene
from taskdecomp.task import phrasing, temporal
from taskdecomp.task.grammar import parse_clauses
from taskdecomp.task.model import Task, TaskError, default_task
from taskdecomp.task.reading import read_clauses
from taskdecomp.task.temporal import (
    Constraint,
    check_constraints,
    says_order,
    spec_text,
    split_constraints,
)
from taskdecomp.task.words import CommandError, Vocabulary
from taskdecomp.task.words import _split as split_words

#: the words the rewrites and the constraints read as they are, and those a near miss may be
_READ = (frozenset(phrasing.WORDS | temporal.WORDS), frozenset(temporal.WORDS))

__all__ = ["Reading", "parse_command", "parse_text", "task_of"]


@dataclass(frozen=True)
class Reading:
    """A command as understood: ``tasks`` to plan, with ``roles`` (one dict per task:
    object, source, destination, room), ``notes`` on each mapping that was not word for word,
    and ``corrections`` ({written: meant}) accepted for near misses."""

    text: str
    tasks: tuple[Task, ...]
    roles: tuple[dict, ...]
    notes: tuple[str, ...] = ()
    corrections: dict[str, str] = field(default_factory=dict)
    #: the objectives in the order said ("first ..., then ..."), not one final state
    ordered: bool = False
    #: the constraints said ("without opening the fridge"), each with its formula
    constraints: tuple[Constraint, ...] = ()
    #: in order, the group of each task (0, 1, ...): "A and B, then C" is (0, 0, 1), a group
    #: done after the whole group before it, in no order inside a group
    groups: tuple[int, ...] = ()
    #: (task, group) of each place a thing is put on the way, not where it ends ("put the
    #: key on the table, then put it back in the drawer": on(key, table) in group 0)
    on_the_way: tuple[tuple[Task, int], ...] = ()

    @property
    def understood(self) -> str:
        """'put the apple on the table in the living room', objectives joined by ';' (in
        order, a group's by 'and' and the groups by '; then'), the constraints after."""
        if self.ordered:
            said = [*self.on_the_way, *zip(self.tasks, self.groups, strict=True)]
            text = "; then ".join(
                " and ".join(t.mission for t, g in said if g == group)
                for group in sorted({g for _, g in said})
            )
        else:
            text = "; ".join(task.mission for task in self.tasks)
        return "; ".join([text, *(c.said for c in self.constraints)])

    @property
    def spec_text(self) -> str | None:
        """The LTLf formula of a command with order, constraints or several objectives (None:
        one objective, a plain task)."""
        if not (self.ordered or self.constraints or len(self.tasks) > 1):
            return None
        groups = self.groups if self.ordered else (0,) * len(self.tasks)
        return spec_text(self.tasks, groups, self.constraints, self.on_the_way)

    @property
    def corrected(self) -> str:
        """The command with the accepted corrections written in."""
        text = self.text
        for written, meant in self.corrections.items():
            text = re.sub(rf"(?i)(?<![^\W_]){re.escape(written)}(?![^\W_])", meant, text)
        return text

    def to_dict(self) -> dict:
        return {
            "text": self.text,
            "corrected": self.corrected,
            "understood": self.understood,
            "roles": list(self.roles),
            "notes": list(self.notes),
            "corrections": dict(self.corrections),
            **({"spec": self.spec_text} if self.spec_text is not None else {}),
        }


#: how many scenes' vocabularies stay built (scenes are not hashable: kept by identity)
_VOCABULARIES = 16
_built: OrderedDict[int, tuple[Scene, Vocabulary]] = OrderedDict()


def _vocabulary(scene: Scene) -> Vocabulary:
    kept = _built.get(id(scene))
    if kept is not None and kept[0] is scene:
        _built.move_to_end(id(scene))
        return kept[1]
    vocabulary = Vocabulary(scene)
    _built[id(scene)] = (scene, vocabulary)
    while len(_built) > _VOCABULARIES:
        _built.popitem(last=False)
    return vocabulary


#: the most characters of a command in words (a few sentences; the grammar recurses on clauses)
MAX_COMMAND = 1000


def _rewritten(vocabulary: Vocabulary, text: str, words: list[str]):
    """(the words without the constraints, the constraints, the notes of the rewrites)."""
    words, rewritten = phrasing.rephrase(vocabulary, text, words)
    kept, constraints = split_constraints(vocabulary, text, words)
    return kept, constraints, rewritten


def _reads(scene: Scene, text: str) -> bool:
    """Whether the command is read with every near miss applied."""
    try:
        parse_command(scene, text, lambda written, meant: True)
    except CommandError:
        return False
    return True


def parse_command(
    scene: Scene, text: str, confirm: Callable[[str, str], bool] | None = None
) -> Reading:
    """What a command asks for in the scene.

    Args:
        confirm: asked (written word, near match) for each word the scene and the grammar do
            not know but nearly do; True applies the match. Without it, near misses are
            refused with the suggestion in the message.

    Raises:
        CommandError: a word or phrase that cannot be read (with the reason, and the
            suggestions for near misses), or a reading that does not fit the scene.
    """
    if not any(char.isalnum() for char in text):  # no words at all: nothing to parse
        parse_clauses([], text, scene.label)  # says so
    spaced = text.replace("\n", " ").replace("\r", " ").replace("\t", " ")  # all spaces
    fault = text_fault(spaced, limit=MAX_COMMAND)
    if fault:
        fix = "say it shorter" if "characters long" in fault else "retype it as plain text"
        raise CommandError(f"{scene.label}: the command {fault}; {fix}")
    vocabulary = _vocabulary(scene)
    words, corrections, suggestions = vocabulary.correct(split_words(text), _READ, confirm)
    try:
        kept, constraints, rewritten = _rewritten(vocabulary, text, words)
    except CommandError:
        if suggestions and _reads(scene, text):
            vocabulary.refuse_near_misses(text, suggestions)  # the typo is the fault
        raise
    if constraints and not [w for w in kept if w not in (",", ";")]:
        said = "; ".join(c.said for c in constraints)
        raise CommandError(
            f"{scene.label}: {text!r}: '{said}' is a constraint with no objective: say what "
            "goes where as well ('put the apple on the table without opening the fridge')"
        )
    lexed = vocabulary.lex(kept, text, suggestions)
    clauses = parse_clauses(lexed, text, scene.label)
    tasks, roles, notes, said_in, waypoints = read_clauses(vocabulary, text, clauses)
    notes[:0] = [f"'{w}' read as '{m}'" for w, m in corrections.items()] + rewritten
    if len(set(said_in)) == 1 and says_order(kept):
        said_in = list(range(len(tasks)))  # "first A and B", "A and B, in that order": in turn
    rank = {g: i for i, g in enumerate(sorted(set(said_in)))}
    ordered = len(rank) > 1
    groups = [rank[g] for g in said_in] if ordered else []
    on_the_way = tuple(zip(tasks[:waypoints], groups[:waypoints], strict=True))
    tasks, roles, groups = tasks[waypoints:], roles[waypoints:], groups[waypoints:]
    if ordered:  # a group's tasks together, the groups in the order said
        order = sorted(range(len(tasks)), key=lambda i: groups[i])
        tasks, roles = [tasks[i] for i in order], [roles[i] for i in order]
        groups = [groups[i] for i in order]
        in_order = [*on_the_way, *zip(tasks, groups, strict=True)]
        moved = {t.object for t, _ in on_the_way}  # with its place: said more than once
        notes.append("in the order said: " + ", then ".join(" and ".join(
            f"the {t.object}" + (f" {t.relation} the {t.support}" if t.object in moved else "")
            for t, g in in_order if g == k) for k in range(len(rank))))  # fmt: skip
    # a place on the way counts: the thing is put there, so a constraint must let it be
    check_constraints(scene, text, [*tasks, *(t for t, _ in on_the_way)], constraints)
    notes += [f"'{c.said}' read as the constraint {c.formula}" for c in constraints]
    return Reading(text, tuple(tasks), tuple(roles), tuple(notes), corrections, ordered,
                   tuple(constraints), tuple(groups), on_the_way)  # fmt: skip


def parse_text(scene: Scene, text: str) -> list[Task]:
    """The tasks of a command (:func:`parse_command` without near misses)."""
    return list(parse_command(scene, text).tasks)


def task_of(scene: Scene, task: Task | str | None) -> Task:
    """One objective: the Task given, a command in words, or the scene's default.

    Raises:
        TaskError: the words do not read as exactly one objective of the scene.
    """
    if task is None:
        return default_task(scene)
    if isinstance(task, Task):
        return task
    reading = parse_command(scene, task)
    if reading.spec_text is not None:
        raise TaskError(
            f"{scene.label}: {task!r} is a task with time ({reading.spec_text}); give it "
            "where one is taken (spec=, --spec, or the words to plan, verify or train)"
        )
    tasks = reading.tasks
    if len(tasks) != 1:
        raise TaskError(
            f"{scene.label}: {task!r} has {len(tasks)} objectives; this takes one at a time"
        )
    return tasks[0]
