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

from taskdecomp.task.lexicon import PHRASES, orders
from taskdecomp.task.model import Task
from taskdecomp.task.words import (
    CommandError,
    Entity,
    Vocabulary,
    choices,
    either,
    exact_first,
)

__all__ = ["WORDS", "Constraint", "says_order", "spec_text", "split_constraints"]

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
              ("leave",): "leave", ("leaving",): "leave"}  # fmt: skip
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
_DETERMINERS = {"the", "a", "an", "my", "your", "our", "this", "that"}
_ENDS = {",", ";", "and", "or", "nor", "then", "but", "please", "also", "so", "while", "first"}
#: words that may end a constraint without naming anything ("don't touch the pear again")
_FILLERS = {w for phrase, (cls, _) in PHRASES.items() if cls == "WRAP" for w in phrase} | {
    "ever", "at", "all", "either", "anymore", "any", "more", "time", "times",
}  # fmt: skip


@dataclass(frozen=True)
class Constraint:
    said: str  # the words, as said
    formula: str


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
        if words[k] in _STATES and k > j:
            break
        k += 1
    return words[j:k], k


class _Splitter:
    def __init__(self, vocabulary: Vocabulary, command: str) -> None:
        self.vocabulary, self.command = vocabulary, command
        self.label = vocabulary.scene.label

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
        """The constraint's formula, checked against what the entity is."""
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
            form = _NEGATIONS[tuple(words[i : i + start])]
            j = i + start
            if form in ("keep", "leave"):
                noun, k = _noun(words, j)
                state = words[k] if k < len(words) else None
                if state not in _STATES:
                    kept.append(words[i])  # "keep the apple on the table": a placement verb
                    i += 1
                    continue
                said = " ".join(words[i : k + 1])
                entity = self.entity(noun, said)
                formula = self.effect_on(_STATES[state], entity, said)
                self.check_state(entity, state, said)
                end = k + 1
            else:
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
            constraints.append(Constraint(said, formula))
            while kept and kept[-1] in (",", ";", "and", "but", "please", "while", "so"):
                kept.pop()  # the connective before the constraint
            i = end
        return kept, constraints


def split_constraints(vocabulary: Vocabulary, command: str, words: list[str]):
    """(the words without the constraints, [Constraint]) of a command's lowercased words."""
    return _Splitter(vocabulary, command).split(words)


def says_order(words: list[str]) -> bool:
    return "first" in words or orders(" ".join(words))


def spec_text(
    tasks: tuple[Task, ...],
    groups: tuple[int, ...],
    constraints,
    on_the_way: tuple[tuple[Task, int], ...] = (),
) -> str:
    """``F(o1 & ... & on & at(room))``, the state every objective ends in, with each
    constraint conjoined; with groups in order (``groups[i]`` the group of ``tasks[i]``:
    "A and B, then C" is (0, 0, 1)), also ``(!y U x)`` for each objective y and each x of
    the group before y's: each objective is reached only after every one of the group
    before it (an objective that already held when its turn came would not be one said
    after), none inside a group before another, and the final state keeps the earlier
    ones, so none is undone on the way. "First A, then B" is ``(!B U A)``.

    ``on_the_way``: (task, group) of a place a thing is put before the group that says where
    it ends: ordered with the groups, not in the final state. The end of such a thing may
    hold from the start (it is put back), so it is ordered after the group before it by
    ``F(x & F(final))``: the final state is reached again after x."""

    def atom(task: Task) -> str:
        return f"{task.relation}({task.object}, {task.support})"

    atoms = [atom(t) for t in tasks]
    final = " & ".join([*atoms, f"at({tasks[-1].room})"])
    parts = [f"F({final})"]
    said = [*on_the_way, *zip(tasks, groups, strict=True)]
    moved = {t.object: g for t, g in on_the_way}  # things put somewhere on the way, first
    order = sorted({g for _, g in said})
    for before, after in zip(order, order[1:], strict=False):
        for later, g in said:
            for earlier, h in said:
                if g != after or h != before:
                    continue
                if later in tasks and moved.get(later.object, after) < after:
                    parts.append(f"F({atom(earlier)} & F({final}))")
                else:
                    parts.append(f"(!{atom(later)} U {atom(earlier)})")
    return " & ".join([*parts, *(c.formula for c in constraints)])


#: the words the constraints read
WORDS = {w for phrase in [*_NEGATIONS, *(v.split() for v in _VERBS)] for w in phrase} | set(_STATES)
