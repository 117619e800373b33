"""The command grammar: classed words -> clauses with their noun and prepositional phrases.

Holds:
    GRAMMAR -- the grammar in lark's EBNF, over the word classes of
        :mod:`taskdecomp.task.lexicon`.
    NounPhrase, Phrase, Clause -- what one objective's words say, before the scene resolves
        them.
    parse_clauses -- Words -> [Clause], by lark's LALR(1) parser; a command outside the grammar
        raises CommandError naming the word where reading stopped and what could come there.

A command is clauses between separators. A clause is a verb with an optional noun phrase and
its prepositional phrases ("put the apple on the table", "put on the table the apple"), a
step of any plan ("go to the kitchen", "go through the red door", "open the fridge"), a
statement of how things are, checked against the scene ("the key is in the drawer", "the
fridge is closed"), a noun phrase with its places ("and the pear in the fridge", "the apple
goes on the table"), or places alone ("and then in the fridge"). "There" is a place alone:
the last destination said. Which phrase is
a source, a destination or the destination's room is decided with the scene
(:mod:`taskdecomp.task.reading`), not here.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.lexer import Lexer

from taskdecomp.cachefile import lark_cache
from taskdecomp.task.lexicon import CLASS_NAMES, orders
from taskdecomp.task.words import CommandError, Word

__all__ = ["GRAMMAR", "Clause", "NounPhrase", "Phrase", "parse_clauses"]

GRAMMAR = r"""
start: SEP* clause (SEP+ clause)* SEP*
clause: VERB ME? PART? np? PART? pp*     -> act
      | VERB PART? pp np pp*             -> act
      | STEP PART? np? (pp | via)*       -> step
      | np FACT (pp+ | STATE | STEP)     -> fact
      | np BE? pp*                       -> state
      | pp+                              -> state
pp: prep np | THERE
via: VIA np
prep: PREP_SRC | PREP_LOC | PREP_DEST | WITH
np: DET? ENT+ | PRON
%declare VERB STEP PART PREP_SRC PREP_LOC PREP_DEST WITH DET PRON ME BE SEP ENT THERE VIA FACT
%declare STATE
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
    """A prepositional phrase: its class (PREP_SRC, PREP_LOC, PREP_DEST, or THERE: the last
    destination, with no noun phrase), the preposition and the noun phrase."""

    cls: str
    prep: str
    np: NounPhrase


@dataclass
class Clause:
    """One clause: ``kind`` is "act" (a verb moves the thing), "step", "state" or "fact" (how
    things are: ``phrases``, or ``state``, "open", "closed", "locked")."""

    kind: str
    verb: str | None = None
    particles: tuple[str, ...] = ()
    me: bool = False
    be: bool = False
    np: NounPhrase | None = None
    phrases: list[Phrase] = field(default_factory=list)
    state: str | None = None
    #: said after an order word ("then", "after that"): done after the clauses before it
    later: bool = False

    @property
    def said(self) -> str:
        """The clause's words, without the ones that carry no role."""
        words = [self.verb or "", *self.particles, self.np.text if self.np else ""]
        words += [f"{p.prep} the {p.np.text}" if p.np.text else p.prep for p in self.phrases]
        return " ".join(w for w in words if w)


class _WordLexer(Lexer):
    """Hands lark the tokens the vocabulary already classed."""

    def __init__(self, lexer_conf) -> None:
        pass

    def lex(self, data):  # type: ignore[override]
        yield from data


@cache
def _parser() -> Lark:
    """LALR(1): the grammar has no conflicts (lark refuses one), and its parser loads from
    lark's cache in milliseconds where Earley's is built anew in every process."""
    return Lark(GRAMMAR, parser="lalr", lexer=_WordLexer, cache=lark_cache("command-grammar"))


def _noun(tree: Tree) -> NounPhrase:
    tokens = [t for t in tree.children if isinstance(t, Token)]
    if tokens[0].type == "PRON":
        return NounPhrase(pronoun=tokens[0].value)
    return NounPhrase(words=tuple(t.value for t in tokens if t.type == "ENT"))


def _clause(tree: Tree) -> Clause:
    clause = Clause(kind=str(tree.data))
    for child in tree.children:
        if isinstance(child, Token):
            if child.type in ("VERB", "STEP") and clause.kind == "fact" or child.type == "STATE":
                clause.state = child.value
            elif child.type in ("VERB", "STEP"):
                clause.verb = child.value
            elif child.type == "PART":
                clause.particles += (child.value,)
            elif child.type == "ME":
                clause.me = True
            elif child.type == "BE":
                clause.be = True
        elif child.data == "np":
            clause.np = _noun(child)
        elif child.data == "via":
            (np_tree,) = [c for c in child.children if isinstance(c, Tree)]
            clause.phrases.append(Phrase("VIA", "through", _noun(np_tree)))
        elif child.data == "pp" and len(child.children) == 1:
            (there,) = child.children
            clause.phrases.append(Phrase("THERE", str(there), NounPhrase()))
        elif child.data == "pp":
            prep_tree, np_tree = child.children
            (prep,) = prep_tree.children
            assert isinstance(prep, Token)
            clause.phrases.append(Phrase(prep.type, prep.value, _noun(np_tree)))
    return clause


def _expected(names) -> str:
    wanted = sorted({CLASS_NAMES.get(n, n.lower()) for n in names})
    return ", ".join(wanted)


def _too_soon(label: str, command: str, words: list[Word], expected) -> CommandError:
    return CommandError(
        f"{label}: {command!r} ends too soon: expected {_expected(expected)} after "
        f"'{words[-1].said}'"
    )


def parse_clauses(words: list[Word], command: str, label: str) -> list[Clause]:
    """The clauses of a command's Words.

    Raises:
        CommandError: the words are outside the grammar (no verb or thing, a preposition
            with no place after it, two things with nothing between).
    """
    if not words:
        said = repr(command) if command.strip() else "an empty command"
        raise CommandError(f"{label}: {said} says nothing to do; say what goes where")
    tokens = [Token(w.cls, w.text, start_pos=i) for i, w in enumerate(words)]
    try:
        tree = _parser().parse(tokens)  # type: ignore[arg-type]
    except UnexpectedEOF as error:
        raise _too_soon(label, command, words, error.expected) from None
    except UnexpectedToken as error:
        if error.token.type == "$END":
            raise _too_soon(label, command, words, error.expected) from None
        position = error.token.start_pos
        said = words[position].said if isinstance(position, int) else str(error.token)
        raise CommandError(
            f"{label}: cannot read {command!r} at '{said}': expected {_expected(error.expected)}"
        ) from None
    except UnexpectedInput as error:  # pragma: no cover - the lexer hands only known classes
        raise CommandError(f"{label}: cannot read {command!r}: {error}") from None
    clauses: list[Clause] = []
    later = False
    for child in tree.children:
        if isinstance(child, Token):
            later = later or orders(str(child.value))
            continue
        clauses.append(_clause(child))
        clauses[-1].later, later = later and len(clauses) > 1, False
    if later and len(clauses) > 1:
        clauses[-1].later = True  # "put the apple in the box and the pear on the table next"
    return clauses
