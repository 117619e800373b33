"""Naming things and places in a command's words: the part of reading that finds, for a noun
phrase, the entities of the scene it names.

Holds:
    Namer -- what a reading keeps as it goes (the things named, the last ones for "it" and
        "them", the last destination for "there" and "it" as a place, the notes), and
        ``resolve``: a noun phrase -> its entities of the role wanted, or a refusal that says
        what the scene has; ``fact``: a statement ("the key is in the drawer") checked
        against the scene, naming the thing for "it".

A name or alias said word for word wins over longer names ending with it ("the table" beside a
"hall table"); a room's name before a name is the room it is in ("the kitchen counter");
"the red one" and "the other one" name by colour and by what was not named yet.
"""

from __future__ import annotations

from taskdecomp.scene.model import Scene
from taskdecomp.task.facts import check_fact, is_at, relation_to, where
from taskdecomp.task.grammar import Clause, NounPhrase
from taskdecomp.task.words import CommandError, Entity, Vocabulary, choices, either, exact_first

__all__ = ["Namer"]


class Namer:
    """The scene's names, and what a reading has named so far."""

    def __init__(self, vocabulary: Vocabulary, command: str) -> None:
        self.vocabulary = vocabulary
        self.scene: Scene = vocabulary.scene
        self.command = command
        self.mentioned: list[Entity] = []
        self.last: list[Entity] = []
        self.last_place: Entity | None = None
        self.notes: list[str] = []

    def fail(self, problem: str) -> CommandError:
        return CommandError(f"{self.scene.label}: {self.command!r}: {problem}")

    # -- naming things ----------------------------------------------------------------------

    def resolve(self, np: NounPhrase, roles: tuple[str, ...], many: bool = False) -> list[Entity]:
        """The entities a noun phrase names, of one of ``roles``; exactly one unless the
        phrase is "them" (or, with ``many``, all that fit, for the caller to choose)."""
        if np.pronoun is not None and roles != ("movable",) and "movable" not in roles:
            if self.last_place is None:
                raise self.fail(f"'{np.pronoun}' as a place names nothing said before it: "
                                "name the place")  # fmt: skip
            return [self.last_place]
        if np.pronoun is not None:
            if not self.last:
                raise self.fail(f"'{np.pronoun}' names nothing said before it")
            two = ("both of them", "the both of them", "them both", "the two of them")
            if np.pronoun in two and len(self.last) != 2:
                named = " and ".join(f"the {e.name}" for e in self.last)
                raise self.fail(f"'{np.pronoun}' names two things; said before it: {named}")
            if np.pronoun in ("it", "this one") and len(self.last) > 1:
                both = " or ".join(dict.fromkeys(f"the {e.name}" for e in self.last))
                raise self.fail(f"'it' could be {both}; name the thing")
            return list(self.last)
        other = any(w in ("other", "another") for w in np.words)
        words = [w for w in np.words if w not in ("other", "another")]
        if not words or words[-1] == "one":
            pool = self._one(words[:-1] if words else [], roles, other)
        else:
            pool = [e for e in self.vocabulary.entities if e.matches(words)]
            if other:
                pool = [e for e in pool if e not in self.mentioned]
        said = " ".join(np.words)
        if not pool:
            pool = self._in_room(words, roles)
        if not pool:
            raise self.fail(self._nothing(words, said, other))
        fitting = [e for e in pool if e.role in roles]
        if not fitting:
            raise self.fail(self._wrong_role(exact_first(pool, words)[0], roles))
        if len(fitting) > 1 and many:
            return fitting
        fitting = exact_first(fitting, words)
        if len(fitting) > 1:
            raise self.fail(f"'the {said}' could be {either(fitting)}; say which")
        passed = [e for e in pool if e.named_exactly(words) and e not in fitting]
        if passed and not fitting[0].named_exactly(words):
            why = "cannot be moved" if roles == ("movable",) else "is not a place"
            self.notes.append(f"'the {said}' read as the {fitting[0].name}: the "
                              f"{passed[0].name} {why}")  # fmt: skip
        self.mentioned.extend(e for e in fitting if e not in self.mentioned)
        return fitting

    def _in_room(self, words: list[str], roles: tuple[str, ...]) -> list[Entity]:
        """'the kitchen counter', 'the living room table': a room's name before a name is
        the room it is in; none of that name there is refused, saying where it is."""
        rooms = [e for e in self.vocabulary.entities if e.role == "room"]
        for room in rooms:
            for phrase in room.phrases:
                size = len(phrase)
                if tuple(words[:size]) != phrase or len(words) <= size:
                    continue
                rest = words[size:]
                named = [e for e in self.vocabulary.entities if e.matches(rest)
                         and e.role in roles]  # fmt: skip
                here = [
                    e
                    for e in named
                    if self.scene.room_of(self.scene.object(e.name).cell) == room.name
                ]
                if named and not here:
                    elsewhere = "; ".join(f"the {e.name} is in the "
                                          f"{self.scene.room_of(self.scene.object(e.name).cell)}"
                                          for e in named)  # fmt: skip
                    raise self.fail(f"{elsewhere}, not in the {room.name}")
                return here
        return []

    def _one(self, adjectives: list[str], roles: tuple[str, ...], other: bool) -> list[Entity]:
        """'the red one', 'the other one': the entities of the role (not yet named, for
        "other"), of the colour or words said; with none said, those sharing a name's head
        with the last one named, if any do."""
        pool = [e for e in self.vocabulary.entities if e.role in roles]
        if other:
            pool = [e for e in pool if e not in self.mentioned]
        last = next((e for e in reversed(self.mentioned) if e.role in roles), None)
        if last is not None and not adjectives:
            pool = [e for e in pool if e.heads & last.heads] or pool
        fits = [e for e in pool if all(a == e.color or any(a in p for p in e.phrases)
                                       for a in adjectives)]  # fmt: skip
        # "the blue mug ... the red one": the red one of the mug's name, not yet named
        same = [e for e in fits if last and e.heads & last.heads and e not in self.mentioned]
        if last is not None and adjectives and len(fits) > 1 and same:
            named = " or the ".join(e.name for e in same)
            self.notes.append(f"'the {' '.join(adjectives)} one' read as the {named}: of "
                              f"the {last.name}'s name")  # fmt: skip
            return same
        return fits

    def _nothing(self, words: list[str], said: str, other: bool) -> str:
        same_head = [e for e in self.vocabulary.entities if words and words[-1] in e.heads]
        if other and same_head:
            return f"'the {said}': every {words[-1]} was named already"
        if same_head:
            listed = ", ".join(f"the {e.name} ({e.color})" if e.color else e.name
                               for e in same_head)  # fmt: skip
            return f"there is no {said} in the scene; it has {listed}"
        return f"'{said}' names nothing in the scene; it has {choices(self.scene)}"

    def _wrong_role(self, entity: Entity, roles: tuple[str, ...]) -> str:
        if "movable" in roles:
            movables = ", ".join(o.name for o in self.scene.objects if o.is_movable) or "(none)"
            return f"the {entity.name} cannot be moved; the things to move are: {movables}"
        holders = ", ".join(o.name for o in self.scene.holders) or "(none)"
        what = "a room" if entity.role == "room" else "a support or container"
        return f"the {entity.name} is not {what}; supports and containers: {holders}"

    def where(self, thing: Entity) -> str:
        return where(self.scene, thing)

    def relation_to(self, place: Entity) -> str:
        return relation_to(self.scene, place)

    def is_at(self, thing: Entity, place: Entity) -> bool:
        return is_at(self.scene, thing, place)

    def there(self) -> Entity:
        if self.last_place is None:
            raise self.fail("'there' names nothing said before it: name the place")
        return self.last_place

    def fact(self, clause: Clause) -> None:
        """'the key is in the drawer': checked against the scene, never an objective; 'it'
        names the thing after it."""
        assert clause.np is not None
        if clause.state is not None and clause.state not in ("open", "closed", "shut", "locked",
                                                             "unlocked"):  # fmt: skip
            raise self.fail(f"cannot read '{clause.np.text} is {clause.state}': say what goes "
                            "where ('put the apple on the table')")  # fmt: skip
        things = self.resolve(clause.np, ("movable", "holder", "fixed", "room"), many=True)
        if len(things) > 1:
            things = [t for t in things if t.role == "movable"] or things
        said = clause.np.text
        places: list[Entity | None] = [
            self.resolve(p.np, ("holder", "room", "floor"))[0] if p.cls != "THERE" else self.there()
            for p in clause.phrases
        ] or [None]  # a state ("the fridge is closed"), no place
        wrongs = {
            thing.name: [w for p in places if (w := check_fact(self.scene, thing, p,
                                                                        clause.state))]
            for thing in things
        }  # fmt: skip
        fits = [thing for thing in things if not wrongs[thing.name]]
        what = " and ".join(
            f"{self.relation_to(p)} the {p.name}" if p is not None else str(clause.state)
            for p in places
        )
        if not fits:
            now = "; ".join(dict.fromkeys(w for t in things for w in wrongs[t.name]))
            raise self.fail(
                f"'the {said} is {what}' does not fit the scene: {now}; a statement of how "
                "things are is checked, not made true (to move a thing, say where it goes: "
                "'put the ... on the ...')"
            )
        if len(fits) > 1:
            raise self.fail(f"'the {said}' could be {either(fits)}; say which")
        things = fits
        note = (f"'the {said} is {what}' checked against the scene: so the "
                f"{things[0].name} is (not an objective)")  # fmt: skip
        self.notes.append(note)
        self.last = things
        if things[0].role in ("holder", "room"):
            self.last_place = things[0]  # "the drawer is closed; take the key out of it"
