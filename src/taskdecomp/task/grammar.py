"""The command grammar: classed words -> clauses with their noun and prepositional phrases.

Holds:
    GRAMMAR -- the grammar in lark's EBNF, over the word classes of
        :mod:`taskdecomp.task.lexicon`.
    NounPhrase, Phrase, Clause -- what one objective's words say, before the scene resolves
        them.
    parse_clauses -- Words -> [Clause], by lark's Earley parser; a command outside the grammar
        raises CommandError naming the word where reading stopped and what could come there.

A command is clauses between separators. A clause is a verb with an optional noun phrase and
its prepositional phrases ("put the apple on the table"), a step of any plan ("go to the
kitchen", "open the fridge"), a noun phrase with its places ("and the pear in the fridge",
"the apple goes on the table"), or places alone ("and then in the fridge"). Which phrase is
a source, a destination or the destination's room is decided with the scene
(:mod:`taskdecomp.task.reading`), not here.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.lexer import Lexer

from taskdecomp.task.lexicon import CLASS_NAMES
from taskdecomp.task.words import CommandError, Word

__all__ = ["GRAMMAR", "Clause", "NounPhrase", "Phrase", "parse_clauses"]

GRAMMAR = r"""
start: SEP* clause (SEP+ clause)* SEP*
clause: VERB ME? PART? np? PART? pp*     -> act
      | STEP PART? np? pp*               -> step
      | np BE? pp*                       -> state
      | pp+                              -> state
pp: prep np
prep: PREP_SRC | PREP_LOC | PREP_DEST | WITH
np: DET? ENT+ | PRON
%declare VERB STEP PART PREP_SRC PREP_LOC PREP_DEST WITH DET PRON ME BE SEP ENT
"""


@dataclass(frozen=True)
class NounPhrase:
    """The words naming one thing: ``words`` are the ENT words ("red", "ball"); ``pronoun``
    is "it" or "them" instead."""

    words: tuple[str, ...] = ()
    pronoun: str | None = None

    @property
    def text(self) -> str:
        return self.pronoun or " ".join(self.words)


@dataclass(frozen=True)
class Phrase:
    """A prepositional phrase: its class (PREP_SRC, PREP_LOC, PREP_DEST), the preposition
    and the noun phrase."""

    cls: str
    prep: str
    np: NounPhrase


@dataclass
class Clause:
    """One clause: ``kind`` is "act" (a verb moves the thing), "step" or "state"."""

    kind: str
    verb: str | None = None
    particles: tuple[str, ...] = ()
    me: bool = False
    be: bool = False
    np: NounPhrase | None = None
    phrases: list[Phrase] = field(default_factory=list)

    @property
    def said(self) -> str:
        """The clause's words, without the ones that carry no role."""
        words = [self.verb or "", *self.particles, self.np.text if self.np else ""]
        words += [f"{p.prep} the {p.np.text}" for p in self.phrases]
        return " ".join(w for w in words if w)


class _WordLexer(Lexer):
    """Hands lark the tokens the vocabulary already classed."""

    def __init__(self, lexer_conf) -> None:
        pass

    def lex(self, data):  # type: ignore[override]
        yield from data


@cache
def _parser() -> Lark:
    return Lark(GRAMMAR, parser="earley", lexer=_WordLexer)


def _noun(tree: Tree) -> NounPhrase:
    tokens = [t for t in tree.children if isinstance(t, Token)]
    if tokens[0].type == "PRON":
        return NounPhrase(pronoun=tokens[0].value)
    return NounPhrase(words=tuple(t.value for t in tokens if t.type == "ENT"))


def _clause(tree: Tree) -> Clause:
    clause = Clause(kind=str(tree.data))
    for child in tree.children:
        if isinstance(child, Token):
            if child.type in ("VERB", "STEP"):
                clause.verb = child.value
            elif child.type == "PART":
                clause.particles += (child.value,)
            elif child.type == "ME":
                clause.me = True
            elif child.type == "BE":
                clause.be = True
        elif child.data == "np":
            clause.np = _noun(child)
        elif child.data == "pp":
            prep_tree, np_tree = child.children
            (prep,) = prep_tree.children
            assert isinstance(prep, Token)
            clause.phrases.append(Phrase(prep.type, prep.value, _noun(np_tree)))
    return clause


def _expected(names) -> str:
    wanted = sorted({CLASS_NAMES.get(n, n.lower()) for n in names})
    return ", ".join(wanted)


def parse_clauses(words: list[Word], command: str, label: str) -> list[Clause]:
    """The clauses of a command's Words.

    Raises:
        CommandError: the words are outside the grammar (no verb or thing, a preposition
            with no place after it, two things with nothing between).
    """
    if not words:
        raise CommandError(f"{label}: {command!r} says nothing to do; say what goes where")
    tokens = [Token(w.cls, w.text, start_pos=i) for i, w in enumerate(words)]
    try:
        tree = _parser().parse(tokens)  # type: ignore[arg-type]
    except UnexpectedEOF as error:
        raise CommandError(
            f"{label}: {command!r} ends too soon: expected {_expected(error.expected)} after "
            f"'{words[-1].said}'"
        ) from None
    except UnexpectedToken as error:
        position = error.token.start_pos
        said = words[position].said if isinstance(position, int) else str(error.token)
        raise CommandError(
            f"{label}: cannot read {command!r} at '{said}': expected {_expected(error.expected)}"
        ) from None
    except UnexpectedInput as error:  # pragma: no cover - the lexer hands only known classes
        raise CommandError(f"{label}: cannot read {command!r}: {error}") from None
    return [_clause(child) for child in tree.children if isinstance(child, Tree)]
