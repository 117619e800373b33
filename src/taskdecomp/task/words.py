"""A command's words, classed: the lexer of the command grammar.

Holds:
    Entity -- a thing or room of the scene as the words may name it (name, aliases, colour).
    exact_first -- the entities some words name, narrowed to those they name word for word.
    either -- "the a, the b or the c", for a refusal that lists what the words could name.
    Word -- one classed token: its class, its canonical text, the words the person wrote.
    CommandError -- a command the parser refuses; carries the suggestions for near misses.
    Vocabulary -- a scene's entities and words; ``correct`` finds near misses, ``lex`` turns
        words into Words.

Near misses come first, before anything reads the words: a word neither the scene nor the
grammar knows is matched by Damerau-Levenshtein distance (a swap of two letters is one edit)
against the words a command may mean, never a word of a class the parser refuses; a near
match is a suggestion, applied only when ``confirm`` says so. The lexer then matches, at each
position, the longest of: a scene name or alias (every word of it an ENT), a phrase of
:data:`~taskdecomp.task.lexicon.PHRASES`, one word of a scene name, a colour, "one" or
"other".

A name said word for word wins over the longer names that end with it: "the table" is the
table, not the hall table (:func:`exact_first`); "the book" beside a red book and a blue book
and no book still names both.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from taskdecomp.scene.model import COLORS, Scene
from taskdecomp.task.lexicon import COLOR_WORDS, PHRASES, REFUSED
from taskdecomp.task.model import TaskError

__all__ = ["CommandError", "Entity", "Vocabulary", "Word", "choices", "either", "exact_first"]

#: the least rapidfuzz ratio (0-100) of a near name in the menu ("aple" -> "apple" is 89)
NEAR = 80
#: words of the grammar a scene name may not be: the lexer would read them as the name
_RESERVED = {p[0] for p, (cls, _) in PHRASES.items() if len(p) == 1 and cls != "WRAP"}


class CommandError(TaskError):
    """A command refused; ``suggestions`` maps each unknown word to its near match."""

    def __init__(self, message: str, suggestions: dict[str, str] | None = None) -> None:
        super().__init__(message)
        self.suggestions = suggestions or {}


@dataclass(frozen=True)
class Entity:
    """A scene object or room as words name it.

    ``role`` is "movable", "holder", "room", "fixed" (doors and other things that are
    neither moved nor held in) or "floor" (where a thing held by nothing lies).
    """

    name: str
    role: str
    phrases: tuple[tuple[str, ...], ...]
    color: str | None

    @property
    def heads(self) -> set[str]:
        return {phrase[-1] for phrase in self.phrases}

    def matches(self, words: list[str]) -> bool:
        """Do these words (a noun phrase without its article) name it? The last word is the
        head of its name or an alias; each other word is a word of that name, or its colour."""
        for phrase in self.phrases:
            if words == list(phrase):
                return True
            if words[-1] == phrase[-1] and all(
                w in phrase[:-1] or w == self.color for w in words[:-1]
            ):
                return True
        return False

    def named_exactly(self, words) -> bool:
        """Are these words its name or one of its aliases, word for word?"""
        return tuple(words) in self.phrases


def exact_first(entities: list[Entity], words) -> list[Entity]:
    """Those of ``entities`` that ``words`` name word for word (by name or alias), where any
    do; else all of them. Several left: the words are ambiguous, and the caller lists these."""
    exact = [e for e in entities if e.named_exactly(words)]
    return exact or list(entities)


def either(entities: list[Entity]) -> str:
    """'the a, the b or the c'."""
    return ", ".join(f"the {e.name}" for e in entities[:-1]) + f" or the {entities[-1].name}"


@dataclass(frozen=True)
class Word:
    cls: str
    text: str
    said: str


def _split(command: str) -> list[str]:
    text = command.lower().replace("\u2019", "'")
    text = re.sub(r"\s*(?:->|=>|\u2192)\s*", " to ", text).replace("-", " ")  # "apple -> table"
    # a full stop or question mark inside the command separates objectives like a comma
    text = re.sub(r"[.!?:]+(?=\s*[^\s.!?:])", ",", text)
    return re.findall(r"[^\W_]+(?:'[^\W_]+)*|[,;()]", text)


def _edits(word: str) -> int:
    """How many edits (Damerau-Levenshtein: a swap of two letters is one) a near miss may
    have: one up to 5 letters ("kye", "teh", "moev", "tabel"), two up to 9, three beyond."""
    return 1 if len(word) <= 5 else 2 if len(word) <= 9 else 3


def choices(scene: Scene) -> str:
    """What the scene has, for error messages."""
    movables = ", ".join(o.name for o in scene.objects if o.is_movable) or "(none)"
    holders = ", ".join(o.name for o in scene.holders) or "(none)"
    rooms = ", ".join(r.name for r in scene.rooms) or "(none)"
    return f"objects: {movables}; supports and containers: {holders}; rooms: {rooms}"


class Vocabulary:
    """The words of one scene: its entities, and everything the lexer knows."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        entities = []
        for obj in scene.objects:
            role = "movable" if obj.is_movable else "holder" if obj.is_holder else "fixed"
            names = (obj.name, *obj.aliases)
            entities.append(Entity(obj.name, role, self._phrases(names), obj.color))
        for room in scene.rooms:
            entities.append(
                Entity(room.name, "room", self._phrases((room.name, *room.aliases)), None)
            )
        if not any("floor" in e.heads for e in entities):
            # where a thing lies that is in or on nothing: a source, never a destination
            entities.append(Entity("floor", "floor", (("floor",),), None))
        self.entities = tuple(entities)
        self.full = {phrase: e for e in entities for phrase in e.phrases}
        self.name_words = {w for e in entities for p in e.phrases for w in p}
        self.longest = max(len(p) for p in [*self.full, *PHRASES])
        #: what a near miss may be taken for: no word of a class the parser refuses
        refused = {w for p, (cls, _) in PHRASES.items() if cls in REFUSED for w in p}
        meant = {w for p, (cls, _) in PHRASES.items() if cls not in REFUSED for w in p}
        self.grammar_words = {w for phrase in PHRASES for w in phrase}
        self.targets = (self.name_words | set(COLORS) | meant | {"other"}) - (refused - meant)
        self._read: tuple[frozenset[str], frozenset[str]] | None = None
        self._known: set[str] = set()
        self._targets: list[str] = []

    def _phrases(self, names) -> tuple[tuple[str, ...], ...]:
        phrases = tuple(tuple(_split(name)) for name in names)
        for name, phrase in zip(names, phrases, strict=True):
            if len(phrase) == 1 and phrase[0] in _RESERVED:
                raise TaskError(
                    f"{self.scene.label}: the name or alias '{name}' is a word of the command "
                    f"grammar; commands could not name it: choose another (e.g. '{name} 1')"
                )
        return phrases

    def name_of(self, answer: str, values: list[str]) -> tuple[str | None, str | None]:
        """(the one of ``values`` the answer names, by words of its name or an alias, a name
        said word for word winning; a near name when it names none)."""
        words = _split(answer)
        named = [
            e
            for e in self.entities
            if e.name in values and words and any(set(words) <= set(p) for p in e.phrases)
        ]
        named = exact_first(named, words)
        if len(named) == 1:
            return named[0].name, None
        from rapidfuzz import fuzz, process

        near = process.extractOne(answer.lower(), values, scorer=fuzz.ratio, score_cutoff=NEAR)
        return None, near[0] if near else None

    def correct(
        self,
        words: list[str],
        read: tuple[frozenset[str], frozenset[str]],
        confirm: Callable[[str, str], bool] | None = None,
    ) -> tuple[list[str], dict[str, str], dict[str, str]]:
        """Near misses, before anything else reads the words: (the words with the corrections
        ``confirm`` accepted, those corrections {written: meant}, the suggestions not
        applied). ``read`` is (the words the rewrites and the constraints read, known as they
        are; those of them a near miss may be taken for: the constraints'). A suggestion is
        never a word the parser refuses ("lokc" is not "lock"); of the nearest, a name of the
        scene first, then a word of the constraints ("wehre they are": "where", not "were"),
        then the closest by rapidfuzz's ratio."""
        if self._read is not read:
            self._read = read
            self._known = self.grammar_words | self.name_words | set(COLORS) | read[0] | {"one"}
            self._targets = sorted(w for w in self.targets | read[1] if len(w) >= 3)
        out: list[str] = []
        corrections: dict[str, str] = {}
        suggestions: dict[str, str] = {}
        for word in words:
            if word in self._known or len(word) < 3 or not word.isalpha() or word in COLOR_WORDS:
                out.append(word)
                continue
            # imported only here: a command of known words never loads rapidfuzz
            from rapidfuzz import fuzz, process
            from rapidfuzz.distance import DamerauLevenshtein

            near = process.extract(word, self._targets, scorer=DamerauLevenshtein.distance,
                                   score_cutoff=_edits(word), limit=None)  # fmt: skip
            if not near:
                out.append(word)
                continue
            best = min(near, key=lambda m: (m[1], m[0] not in self.name_words,
                                            m[0] not in read[1],
                                            -fuzz.ratio(word, m[0]), m[0]))[0]  # fmt: skip
            if confirm is not None and confirm(word, best):
                corrections[word] = best
                out.append(best)
            else:
                suggestions[word] = best
                out.append(word)
        return out, corrections, suggestions

    def lex(self, words: list[str], command: str, suggestions: dict[str, str] | None = None):
        """The Words of a command's (corrected, rewritten) words.

        Raises:
            CommandError: a phrase the parser refuses (negation, condition, quantity, unknown
                verb or place), or unknown words (with their near matches as suggestions).
        """
        suggestions = suggestions or {}
        out: list[Word] = []
        unknown: dict[str, str | None] = {}
        i = 0
        while i < len(words):
            found = self._match(words, i)
            if found is None:
                unknown[words[i]] = suggestions.get(words[i])
                i += 1
                continue
            cls, text, size = found
            said = " ".join(words[i : i + size])
            if cls in REFUSED:
                raise CommandError(f"{self.scene.label}: {command!r}: '{said}' {self._why(cls)}")
            if cls == "ENT" and size == 1:
                out.append(Word("ENT", text, said))
            elif cls == "ENT":
                out.extend(Word("ENT", w, w) for w in words[i : i + size])
            elif cls != "WRAP":
                out.append(Word(cls, text, said))
            i += size
        if unknown:
            self._refuse_unknown(command, unknown)
        return out

    def _match(self, words: list[str], i: int) -> tuple[str, str, int] | None:
        for size in range(min(self.longest, len(words) - i), 0, -1):
            phrase = tuple(words[i : i + size])
            if phrase in self.full:
                return "ENT", " ".join(phrase), size
            if phrase in PHRASES:
                return (*PHRASES[phrase], size)
        word = words[i]
        if word in self.name_words or word in COLORS or word in ("one", "other", "another"):
            return "ENT", word, 1
        if word in COLOR_WORDS:
            return "ENT", COLOR_WORDS[word], 1
        if word.isdigit():
            return "QUANT", word, 1
        return None

    @staticmethod
    def _why(cls: str) -> str:
        reason = REFUSED[cls]
        return reason if cls in ("BADVERB", "BADREL", "CHOICE") else f"cannot be read: {reason}"

    def refuse_near_misses(self, command: str, suggestions: dict[str, str]) -> None:
        """Raise the refusal of the near misses not applied ("'teh' (did you mean 'the'?)"):
        where the command is read once they are applied, the typos are the fault ("keep teh
        fridge closed" is not "'teh fridge' names nothing")."""
        if suggestions:
            self._refuse_unknown(command, dict(suggestions))

    def _refuse_unknown(self, command: str, unknown: dict[str, str | None]) -> None:
        parts = [f"'{w}' (did you mean '{s}'?)" if s else f"'{w}'" for w, s in unknown.items()]
        suggestions = {w: s for w, s in unknown.items() if s}
        fix = " Pass --yes to accept the suggestions." if suggestions else ""
        raise CommandError(
            f"{self.scene.label}: unknown word{'s' if len(parts) > 1 else ''} "
            f"{', '.join(parts)} in {command!r}; the scene has {choices(self.scene)}.{fix}",
            suggestions,
        )
