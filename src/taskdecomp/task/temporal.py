"""Order and constraints in a person's words: the parts of a command that make it a task with
time.

Holds:
    Constraint -- one constraint said in words, with its LTLf formula.
    split_constraints -- a command's words -> (the words left for the task grammar, the
        constraints), or CommandError for a constraint the scene cannot hold.
    says_order -- whether the words put the objectives in order ("first", "then", ...).
    spec_text -- tasks, order and constraints -> the LTLf formula of the command.

The forms read (a thing, door, container or room by any of its names or aliases; a name said
word for word wins over longer ones ending with it, as in a task):

- "without opening / closing / entering / taking X", "without going into R";
- "don't / do not / never open / close / enter / take X", "don't go into R";
- "avoid R" (a room: never enter it; a door or container: never open it; a thing: never
  take it), "stay out of R", "keep out of R";
- "keep X closed" (never open it), "keep X open" / "leave X open" (never close it once open).

Each becomes a safety constraint: ``G !open(X)``, ``G(open(X) -> G open(X))``, ``G !at(R)``,
``G !holding(X)``. Objectives said with "first", "then", "after that", "next", "finally" are
ordered, ``F(o1 & o2 & ...) & (!o2 U o1) & ...``: all hold at the end, and each is reached
only after the one before; joined by "and" alone they are one final state, as before. An
order word starts a group: "A and B, then C" is ``(!C U A) & (!C U B)``, A and B in no order.
"""

from __future__ import annotations

from dataclasses import dataclass

from taskdecomp.scene.model import Scene
from taskdecomp.task.lexicon import PHRASES, orders
from taskdecomp.task.model import Task
from taskdecomp.task.rewrites import is_verb
from taskdecomp.task.words import (
    CommandError,
    Entity,
    Vocabulary,
    choices,
    either,
    exact_first,
)

__all__ = [
    "WORDS",
    "Constraint",
    "check_constraints",
    "says_order",
    "spec_text",
    "split_constraints",
]

#: the words that start a constraint and the verb form after them
_NEGATIONS = {("without",): "gerund", ("don't",): "verb", ("dont",): "verb",
              ("do", "not"): "verb", ("never",): "verb", ("please", "don't"): "verb",
              ("avoid",): "avoid", ("avoiding",): "avoid", ("stay", "out", "of"): "room",
              ("keep", "out", "of"): "room", ("staying", "out", "of"): "room",
              ("keeping", "out", "of"): "room", ("stay", "away", "from"): "room",
              ("staying", "away", "from"): "room", ("keep", "away", "from"): "room",
              ("keeping", "away", "from"): "room", ("steer", "clear", "of"): "room",
              ("steering", "clear", "of"): "room", ("stay", "clear", "of"): "room",
              ("keep", "clear", "of"): "room", ("keep",): "keep", ("keeping",): "keep",
              ("leave",): "leave", ("leaving",): "leave", ("skip",): "room",
              ("skipping",): "room", ("bypass",): "room", ("bypassing",): "room"}  # fmt: skip
#: verb phrase -> what it does to its object
_VERBS = {
    "open": "open", "opening": "open", "close": "close", "closing": "close", "shut": "close",
    "shutting": "close", "enter": "enter", "entering": "enter", "go into": "enter",
    "going into": "enter", "go in": "enter", "going in": "enter", "walk into": "enter",
    "walking into": "enter", "step into": "enter", "stepping into": "enter", "go to": "enter",
    "going to": "enter", "visit": "enter", "visiting": "enter", "take": "take",
    "taking": "take", "pick up": "take", "picking up": "take", "touch": "take",
    "touching": "take", "move": "take", "moving": "take", "carry": "take",
    "carrying": "take", "hold": "take", "holding": "take", "set foot in": "enter",
    "setting foot in": "enter", "set foot into": "enter", "setting foot into": "enter",
    "step in": "enter", "stepping in": "enter", "go through": "enter",
    "going through": "enter", "walk through": "enter", "walking through": "enter",
    "pass through": "enter", "passing through": "enter",
}  # fmt: skip
#: the states "keep X ..." and "leave X ..." keep
_STATES = {"open": "close", "closed": "open", "shut": "open", "locked": "open"}
#: what "keep X ..." and "leave X ..." also say of a thing left as it is: it is never taken
_STILL = [("where", "it", "is"), ("where", "they", "are"), ("where", "they're"),
          ("as", "it", "is"), ("as", "they", "are"), ("alone",), ("untouched",), ("be",),
          ("in", "place")]  # fmt: skip
_DETERMINERS = {"the", "a", "an", "my", "your", "our", "this", "that"}
_ENDS = {",", ";", "and", "or", "nor", "then", "but", "please", "also", "so", "while", "first",
         "if", "unless", "until", "when", "whenever", "once", "before", "after"}  # fmt: skip
#: words that may end a constraint without naming anything ("don't touch the pear again")
_FILLERS = {w for phrase, (cls, _) in PHRASES.items() if cls == "WRAP" for w in phrase} | {
    "ever", "at", "all", "either", "anymore", "any", "more", "time", "times",
}  # fmt: skip


@dataclass(frozen=True)
class Constraint:
    said: str  # the words, as said
    formula: str
    #: (effect, name) of each part: ("enter", "kitchen"), ("open", "fridge"), ("take", ...)
    effects: tuple[tuple[str, str], ...] = ()


def _formula(effect: str, name: str) -> str:
    return {
        "open": f"G !open({name})",
        "close": f"G(open({name}) -> G open({name}))",
        "enter": f"G !at({name})",
        "take": f"G !holding({name})",
    }[effect]


def _verb(words: list[str], i: int) -> tuple[str, int] | None:
    for size in (3, 2, 1):
        phrase = " ".join(words[i : i + size])
        if phrase in _VERBS and len(words[i : i + size]) == size:
            return _VERBS[phrase], size
    return None


def _noun(words: list[str], i: int) -> tuple[list[str], int]:
    j = i
    while j < len(words) and words[j] in _DETERMINERS:
        j += 1
    k = j
    while k < len(words) and words[k] not in _ENDS and tuple(words[k : k + 1]) not in _NEGATIONS:
        if k > j and (words[k] in _STATES or _still(words, k)):
            break
        k += 1
    return words[j:k], k


def _still(words: list[str], k: int) -> int:
    """How many words at ``k`` say a thing is left as it is ("where they are"), or 0."""
    return next((len(p) for p in _STILL if tuple(words[k : k + len(p)]) == p), 0)


def _joined(words: list[str], end: int) -> int:
    """Where the objective starts after a "while" or "as" at ``end`` that joins a constraint
    to it ("while you put ...", "as you put ...", "while putting ..."), or 0."""
    if end >= len(words) or words[end] not in ("while", "as"):
        return 0
    k = end + 1
    while k < len(words) and words[k] in ("you", "you're"):
        k += 1
    return k if k < len(words) and is_verb(words[k]) else 0


class _Splitter:
    def __init__(self, vocabulary: Vocabulary, command: str) -> None:
        self.vocabulary, self.command = vocabulary, command
        self.label = vocabulary.scene.label
        self.effects: list[tuple[str, str]] = []

    def fail(self, problem: str) -> CommandError:
        return CommandError(f"{self.label}: {self.command!r}: {problem}")

    def named(self, words: list[str]) -> list[Entity]:
        """The entities the words name, those named word for word if any are."""
        found = [e for e in self.vocabulary.entities if words and e.matches(words)]
        return exact_first(found, words)

    def entity(self, words: list[str], said: str) -> Entity:
        if not words:
            raise self.fail(f"'{said}' names nothing: say what (the fridge, the kitchen)")
        found = self.named(words)
        while not found and len(words) > 1 and words[-1] in _FILLERS:
            words = words[:-1]  # "don't touch the pear again"
            found = self.named(words)
        if len(found) == 1:
            return found[0]
        named = " ".join(words)
        if found:
            raise self.fail(f"'{named}' in '{said}' could be {either(found)}; say which")
        names = [" ".join(p) for e in self.vocabulary.entities for p in e.phrases]
        from rapidfuzz import fuzz, process  # only for a name that is not found

        near = process.extractOne(named, names, scorer=fuzz.ratio, score_cutoff=70)
        hint = f" (did you mean '{near[0]}'?)" if near else ""
        raise self.fail(
            f"'{named}' in '{said}' names nothing in the scene{hint}; it has "
            f"{choices(self.vocabulary.scene)}"
        )

    def effect_on(self, effect: str, entity: Entity, said: str) -> str:
        """The constraint's formula, checked against what the entity is (and the effect kept
        in ``self.effects``, for the checks against the objectives)."""
        scene = self.vocabulary.scene
        opens = (
            entity.role != "room"
            and entity.role != "floor"
            and scene.object(entity.name).spec.opens
        )
        if effect == "avoid":
            effect = "enter" if entity.role == "room" else "open" if opens else "take"
        if effect == "enter" and entity.role != "room":
            raise self.fail(f"'{said}': the {entity.name} is not a room; say a room to keep out of")
        if effect in ("open", "close") and not opens:
            raise self.fail(f"'{said}': the {entity.name} does not open or close")
        if effect == "take" and entity.role != "movable":
            raise self.fail(f"'{said}': the {entity.name} cannot be moved")
        if effect == "enter" and scene.room_of(scene.agent_cell) == entity.name:
            others = ", ".join(r.name for r in scene.rooms if r.name != entity.name)
            raise self.fail(
                f"'{said}': the robot starts in the {entity.name}, so it is there from the "
                f"start and the constraint {_formula(effect, entity.name)} is broken before "
                f"anything is done; keep out of a room it does not start in ({others}), or "
                f"give another formula with --spec (G(!at({entity.name}) -> G "
                f"!at({entity.name})): once out of it, never back)"
            )
        self.effects.append((effect, entity.name))
        return _formula(effect, entity.name)

    def check_state(self, entity: Entity, state: str, said: str) -> None:
        """'keep the door locked' of a door that is not locked, 'keep the box closed' of an
        open box: refused, the start already breaks it."""
        obj = self.vocabulary.scene.object(entity.name)
        now = obj.state or "closed"
        if state == "locked" and now != "locked":
            raise self.fail(f"'{said}': the {entity.name} is not locked at the start ({now})")
        if state in ("closed", "shut") and now == "open":
            raise self.fail(
                f"'{said}': the {entity.name} is open at the start; say 'don't close the "
                f"{entity.name}' or 'leave the {entity.name} open'"
            )

    def split(self, words: list[str]) -> tuple[list[str], list[Constraint]]:
        kept: list[str] = []
        constraints: list[Constraint] = []
        i = 0
        while i < len(words):
            start = next((s for s in (3, 2, 1) if tuple(words[i : i + s]) in _NEGATIONS), None)
            if start is None:
                kept.append(words[i])
                i += 1
                continue
            self.effects = []
            found = self.constraint(words, i, start)
            if found is None:
                kept.append(words[i])  # "keep the apple on the table": a placement verb
                i += 1
                continue
            said, formula, end = found
            constraints.append(Constraint(said, formula, tuple(self.effects)))
            while kept and kept[-1] in (",", ";", "and", "but", "please", "while", "so"):
                kept.pop()  # the connective before the constraint
            joined = _joined(words, end)
            if joined:
                # "keep away from the kitchen while you put the socks on the bed": "while"
                # joins the constraint to the objective, it is no condition ("while the door
                # is open" is one: left in place, and refused)
                end = joined
                if kept:
                    kept.append(",")
            i = end
        return kept, constraints

    def constraint(self, words: list[str], i: int, start: int) -> tuple[str, str, int] | None:
        """(said, formula, where the words after it start) of the constraint at ``i`` (its
        first ``start`` words a key of ``_NEGATIONS``), or None for "keep" and "leave" that
        place a thing ("leave the apple on the table")."""
        form = _NEGATIONS[tuple(words[i : i + start])]
        j = i + start
        if form in ("keep", "leave"):
            noun, k = _noun(words, j)
            state = words[k] if k < len(words) else None
            still = _still(words, k)
            if still:  # "leave the socks where they are": never taken
                said = " ".join(words[i : k + still])
                return said, self.effect_on("take", self.entity(noun, said), said), k + still
            if state not in _STATES:
                return None
            said = " ".join(words[i : k + 1])
            entity = self.entity(noun, said)
            formula = self.effect_on(_STATES[state], entity, said)
            self.check_state(entity, state, said)
            return said, formula, k + 1
        if form in ("room", "avoid"):
            verb = _verb(words, j) if form == "avoid" else None
            effect, size = verb if verb else ("enter" if form == "room" else "avoid", 0)
        else:
            verb = _verb(words, j)
            if verb is None:
                said = " ".join(words[i : j + 2])
                raise self.fail(
                    f"'{said}': this negation is not one the parser reads; say "
                    "'without opening the fridge', 'don't enter the kitchen', 'keep "
                    "the door open', or give the formula with --spec"
                )
            effect, size = verb
        noun, end = _noun(words, j + size)
        said = " ".join(words[i:end])
        placed = any(PHRASES.get((w,), ("",))[0].startswith("PREP_") for w in noun)
        if noun and (placed or noun[0] in ("it", "them", "that", "this", "one", "there")):
            raise self.fail(
                f"'{said}': this negation is not one the parser reads: a constraint "
                "names its thing ('don't touch the apple'); give other formulas with "
                "--spec"
            )
        formula = self.effect_on(effect, self.entity(noun, said), said)
        # "without opening the fridge or the box": one constraint per thing named
        while end < len(words) and words[end] in ("or", "nor", "and"):
            more, after = _noun(words, end + 1)
            found = self.named(more)
            if len(found) != 1 or (after < len(words) and words[after] not in _ENDS):
                break
            said = " ".join(words[i:after])
            formula += " & " + self.effect_on(effect, found[0], said)
            end = after
        return said, formula, end


def split_constraints(vocabulary: Vocabulary, command: str, words: list[str]):
    """(the words without the constraints, [Constraint]) of a command's lowercased words."""
    return _Splitter(vocabulary, command).split(words)


def check_constraints(scene: Scene, command: str, tasks, constraints) -> None:
    """Refuse a constraint the objectives or the start break: a room kept out of that holds
    a thing to move or its destination, a container never to be opened that holds one or
    is open already, a thing never to be taken that is to be moved."""
    things = {t.object: t for t in tasks}
    for constraint in constraints:
        for effect, name in constraint.effects:
            problem = None
            if effect == "enter":
                inside = [f"the {t.object}" for t in tasks
                          if scene.room_of(scene.object(t.object).cell) == name]  # fmt: skip
                inside += [f"the {t.support} (the destination of the {t.object})" for t in tasks
                           if t.room == name]  # fmt: skip
                if inside:
                    problem = f"the {name} holds {' and '.join(inside)}"
            elif effect == "open":
                obj = scene.object(name)
                held = [t.object for t in tasks if scene.object(t.object).holder == name]
                if obj.state == "open":
                    problem = f"the {name} is open at the start"
                elif held or any(t.support == name for t in tasks):
                    what = f"the {held[0]} is in it" if held else "a thing goes in it"
                    problem = f"the {name} is closed and {what}"
            elif effect == "take" and name in things:
                problem = f"the objective moves the {name}"
            if problem:
                raise CommandError(
                    f"{scene.label}: {command!r}: '{constraint.said}' ({constraint.formula}) "
                    f"cannot hold: {problem}; drop the constraint or change the objective"
                )


def says_order(words: list[str]) -> bool:
    return "first" in words or orders(" ".join(words))


def spec_text(tasks: tuple[Task, ...], groups: tuple[int, ...], constraints) -> str:
    """``F(o1 & ... & on & at(room))``, the state every objective ends in, with each
    constraint conjoined; with groups in order (``groups[i]`` the group of ``tasks[i]``:
    "A and B, then C" is (0, 0, 1)), also ``(!y U x)`` for each objective y and each x of
    the group before y's: each objective is reached only after every one of the group
    before it (an objective that already held when its turn came would not be one said
    after), none inside a group before another, and the final state keeps the earlier
    ones, so none is undone on the way. "First A, then B" is ``(!B U A)``."""
    atoms = [f"{t.relation}({t.object}, {t.support})" for t in tasks]
    parts = [f"F({' & '.join([*atoms, f'at({tasks[-1].room})'])})"]
    order = list(dict.fromkeys(groups))
    for before, after in zip(order, order[1:], strict=False):
        parts += [
            f"(!{later} U {earlier})"
            for later, g in zip(atoms, groups, strict=True)
            if g == after
            for earlier, h in zip(atoms, groups, strict=True)
            if h == before
        ]
    return " & ".join([*parts, *(c.formula for c in constraints)])


#: the words the constraints read
WORDS = {
    w for phrase in [*_NEGATIONS, *(v.split() for v in _VERBS), *_STILL] for w in phrase
} | set(_STATES)
