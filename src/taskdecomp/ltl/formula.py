"""Task specs with time: LTLf formulas over a scene's propositions, parsed and checked.

Holds:
    Atom -- one proposition: ``on(apple, table)``, ``in(apple, fridge)``, ``open(fridge)``,
        ``closed(door)``, ``holding(key)``, ``at(kitchen)``.
    Formula -- the tree of a formula (the node classes below), hashable, printed back as text.
    parse_formula -- text -> Formula, by a lark LALR grammar; a syntax error raises SpecError
        naming the column and what could come there.
    check_formula -- every atom against a scene: unknown predicates, names not in the scene
        (with the nearest ones), ``on`` where the holder is a container; SpecError names the
        atom's column.
    SpecError -- a spec that does not read or does not fit the scene.

Syntax (finite-trace LTL, Giacomo and Vardi 2013): ``F a`` (eventually), ``G a`` (always),
``a U b`` (until), ``a R b`` (release), ``!a``, ``a & b``, ``a | b``, ``a -> b``, ``true``,
``false``, parentheses. ``X`` (next) is refused in a task: the plan's commands and the agent's
moves are steps of different sizes, so "next" would mean two things; the formulas without it
are the same over both (they do not count repeated states).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

from lark import Lark, Transformer, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from taskdecomp.cachefile import lark_cache
from taskdecomp.errors import TaskdecompError
from taskdecomp.scene.kinds import kind_of
from taskdecomp.scene.model import Scene

__all__ = [
    "PREDICATES",
    "And",
    "Atom",
    "Const",
    "Formula",
    "Implies",
    "Not",
    "Or",
    "SpecError",
    "Temporal",
    "atoms_of",
    "check_formula",
    "parse_formula",
]


class SpecError(TaskdecompError):
    """A task spec that does not parse, or names what the scene does not have."""


#: predicate -> (its argument kinds, what it means)
PREDICATES = {
    "on": (("movable", "support"), "the thing lies on the support"),
    "in": (("movable", "container"), "the thing is in the container"),
    "open": (("opens",), "the door or container is open"),
    "closed": (("opens",), "the door or container is closed (or locked)"),
    "holding": (("movable",), "the agent holds the thing"),
    "at": (("room",), "the agent is in the room"),
}


@dataclass(frozen=True)
class Atom:
    predicate: str
    args: tuple[str, ...]
    column: int = 0  # where it starts in the text (1-based; 0: built, not parsed)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Atom) and (self.predicate, self.args) == (
            other.predicate,
            other.args,
        )

    def __hash__(self) -> int:
        return hash((self.predicate, self.args))

    def __str__(self) -> str:
        return f"{self.predicate}({', '.join(self.args)})"


@dataclass(frozen=True)
class Const:
    value: bool

    def __str__(self) -> str:
        return "true" if self.value else "false"


@dataclass(frozen=True)
class Not:
    arg: Formula

    def __str__(self) -> str:
        return f"!{_wrapped(self.arg)}"


@dataclass(frozen=True)
class And:
    left: Formula
    right: Formula

    def __str__(self) -> str:
        return f"{_wrapped(self.left, And)} & {_wrapped(self.right, And)}"


@dataclass(frozen=True)
class Or:
    left: Formula
    right: Formula

    def __str__(self) -> str:
        return f"{_wrapped(self.left, Or)} | {_wrapped(self.right, Or)}"


@dataclass(frozen=True)
class Implies:
    left: Formula
    right: Formula

    def __str__(self) -> str:
        return f"{_wrapped(self.left)} -> {_wrapped(self.right)}"


@dataclass(frozen=True)
class Temporal:
    """``op`` one of F, G, X (one argument), U, R (two: ``left op right``)."""

    op: str
    left: Formula | None
    right: Formula

    def __str__(self) -> str:
        if self.left is None:
            return f"{self.op}{_wrapped(self.right, space=True)}"
        return f"{_wrapped(self.left)} {self.op} {_wrapped(self.right)}"


Formula = Atom | Const | Not | And | Or | Implies | Temporal


def _wrapped(f: Formula, same: type | None = None, space: bool = False) -> str:
    if isinstance(f, Atom | Const) or (same is not None and isinstance(f, same)):
        return (" " if space else "") + str(f)
    if isinstance(f, Not) or (isinstance(f, Temporal) and f.left is None):
        return (" " if space else "") + str(f)
    return f"({f})"


GRAMMAR = r"""
?start: impl
?impl: disj | disj "->" impl      -> implies
?disj: conj | disj "|" conj        -> or_
?conj: binary | conj "&" binary    -> and_
?binary: unary | unary BINOP binary -> binary
?unary: "!" unary                  -> not_
      | UNOP unary                 -> unop
      | "(" impl ")"
      | atom
      | TRUE                       -> true
      | FALSE                      -> false
atom: PRED "(" ARG ("," ARG)* ")"
UNOP: "F" | "G" | "X"
BINOP: "U" | "R"
TRUE: "true"
FALSE: "false"
PRED.2: /[a-z_]+(?=\s*\()/
ARG: /[A-Za-z0-9][A-Za-z0-9 _'\-]*/
%ignore /\s+/
"""


#: a task spec's limits: its characters, its propositions, and how deep its operators and
#: brackets nest (a task of a home needs a few of each; the automaton grows with them)
MAX_SPEC_CHARS, MAX_SPEC_ATOMS, MAX_SPEC_DEPTH = 2000, 32, 16


def _check_size(tree: Tree, text: str) -> None:
    """Refuse a spec past MAX_SPEC_ATOMS propositions or nested past MAX_SPEC_DEPTH
    (operators or brackets), before the recursive steps that follow would fail or crawl."""
    brackets = deepest = 0
    for char in text:
        brackets += (char == "(") - (char == ")")
        deepest = max(deepest, brackets)
    atoms, stack = 0, [(tree, 1)]
    while stack:
        node, depth = stack.pop()
        atoms += node.data == "atom"
        deepest = max(deepest, depth if node.data != "atom" else 0)
        for child in node.children:  # a chain of & (or of |) is one level, not one a term
            if isinstance(child, Tree):
                flat = child.data == node.data and node.data in ("and_", "or_")
                stack.append((child, depth + (not flat)))
    if atoms > MAX_SPEC_ATOMS:
        raise SpecError(
            f"the spec has {atoms} propositions, more than the {MAX_SPEC_ATOMS} a "
            f"task spec may have: {text!r}; split the task"
        )
    if deepest > MAX_SPEC_DEPTH:
        raise SpecError(
            f"the spec nests {deepest} levels deep, more than the {MAX_SPEC_DEPTH} a "
            f"task spec may: {text!r}; write it flatter"
        )


class _Build(Transformer):
    def atom(self, items):
        pred, *args = items
        return Atom(str(pred), tuple(" ".join(str(a).split()) for a in args), pred.column)

    def true(self, _):
        return Const(True)

    def false(self, _):
        return Const(False)

    def not_(self, items):
        return Not(items[0])

    def and_(self, items):
        return And(items[0], items[1])

    def or_(self, items):
        return Or(items[0], items[1])

    def implies(self, items):
        return Implies(items[0], items[1])

    def unop(self, items):
        op, arg = items
        if str(op) == "X":
            raise SpecError(
                f"column {op.column}: 'X' (next) is not allowed in a task: the plan's commands "
                "and the agent's moves are steps of different sizes; write F, G, U or R"
            )
        return Temporal(str(op), None, arg)

    def binary(self, items):
        left, op, right = items
        return Temporal(str(op), left, right)


@cache
def _parser() -> Lark:
    """Kept by lark in the cache folder: read back in milliseconds, not built anew."""
    return Lark(GRAMMAR, parser="lalr", maybe_placeholders=False, cache=lark_cache("ltl-grammar"))


def _expected(error: UnexpectedInput) -> str:
    names = {
        "LPAR": "'('", "RPAR": "')'", "COMMA": "','", "ARG": "a name", "PRED": "a proposition",
        "UNOP": "F or G", "BINOP": "U or R", "AMPERSAND": "'&'", "VBAR": "'|'", "BANG": "'!'",
        "TRUE": "true", "FALSE": "false", "__ANON_0": "'->'", "$END": "the end",
    }  # fmt: skip
    expected = getattr(error, "expected", None) or getattr(error, "allowed", None) or set()
    said = sorted({names.get(e, e) for e in expected})
    return ", ".join(said) if said else "something else"


def parse_formula(text: str) -> Formula:
    """Parse an LTLf task spec.

    Raises:
        SpecError: a syntax error (its column, what was found, what could come there), an
            empty spec, or ``X``.
    """
    if not isinstance(text, str) or not text.strip():
        raise SpecError("the spec is empty; write a formula such as 'F(on(apple, table))'")
    if len(text) > MAX_SPEC_CHARS:
        raise SpecError(
            f"the spec has {len(text):,} characters, more than the "
            f"{MAX_SPEC_CHARS:,} a task spec may have; split the task"
        )
    try:
        tree = _parser().parse(text)
    except UnexpectedEOF as error:
        raise SpecError(f"the spec ends too soon: {text!r}; expected {_expected(error)}") from None
    except (UnexpectedToken, UnexpectedCharacters) as error:
        if isinstance(error, UnexpectedToken):
            found = f"'{error.token}'"
        else:
            found = repr(text[error.pos_in_stream or 0])
        if isinstance(error, UnexpectedToken) and error.token.type == "$END":
            raise SpecError(
                f"the spec ends too soon: {text!r}; expected {_expected(error)}"
            ) from None
        column = getattr(error, "column", "?")
        raise SpecError(
            f"column {column} of {text!r}: unexpected {found}; expected {_expected(error)}"
        ) from None
    _check_size(tree, text)
    try:
        return _Build().transform(tree)
    except Exception as error:  # lark wraps what a callback raises
        inner = getattr(error, "orig_exc", error)
        if isinstance(inner, SpecError):
            raise SpecError(f"{inner} (in {text!r})") from None
        raise


def signed_atoms(f: Formula, negated: bool = False):
    """Each occurrence of an atom, in order, with whether it stands under a negation (the
    left of an implication counts as negated)."""
    if isinstance(f, Atom):
        yield f, negated
    elif isinstance(f, Not):
        yield from signed_atoms(f.arg, not negated)
    elif isinstance(f, Implies):
        yield from signed_atoms(f.left, not negated)
        yield from signed_atoms(f.right, negated)
    elif isinstance(f, And | Or):
        yield from signed_atoms(f.left, negated)
        yield from signed_atoms(f.right, negated)
    elif isinstance(f, Temporal):
        if f.left is not None:
            yield from signed_atoms(f.left, negated)
        yield from signed_atoms(f.right, negated)


def atoms_of(formula: Formula) -> list[Atom]:
    """The distinct atoms in the order they first appear."""
    return list(dict.fromkeys(atom for atom, _ in signed_atoms(formula)))


def _names(scene: Scene, want: str) -> list[str]:
    if want == "room":
        return [r.name for r in scene.rooms]
    if want == "movable":
        return [o.name for o in scene.objects if o.is_movable]
    if want == "opens":
        return [o.name for o in scene.objects if o.spec.opens]
    return [
        o.name for o in scene.holders if o.spec.holds == ("in" if want == "container" else "on")
    ]


def check_formula(scene: Scene, formula: Formula, text: str = "") -> None:
    """Every atom names a predicate and things of the scene of the right kinds.

    Raises:
        SpecError: naming the atom, its column, and the choices (the nearest first).
    """
    where = f" of {text!r}" if text else ""
    for atom in atoms_of(formula):
        place = f"column {atom.column}{where}: '{atom}'"
        if atom.predicate not in PREDICATES:
            raise SpecError(
                f"{scene.label}: {place}: unknown proposition '{atom.predicate}'; choose one "
                "of: "
                + ", ".join(f"{p}({', '.join(k)})" for p, (k, _) in PREDICATES.items()).replace(
                    "opens", "door or container"
                )
            )
        kinds, _ = PREDICATES[atom.predicate]
        if len(atom.args) != len(kinds):
            raise SpecError(
                f"{scene.label}: {place}: '{atom.predicate}' takes {len(kinds)} argument"
                f"{'s' if len(kinds) > 1 else ''} ({', '.join(kinds)}), got {len(atom.args)}"
            )
        for arg, want in zip(atom.args, kinds, strict=True):
            choices = _names(scene, want)
            if arg in choices:
                continue
            other = _misplaced(scene, atom, arg)
            if other:
                raise SpecError(f"{scene.label}: {place}: {other}")
            from rapidfuzz import process  # only for a name that is not found

            near = [m[0] for m in process.extract(arg, choices, limit=3, score_cutoff=60)]
            hint = f"did you mean {' or '.join(repr(n) for n in near)}? " if near else ""
            what = "door or container" if want == "opens" else want
            raise SpecError(
                f"{scene.label}: {place}: '{arg}' is not a {what} of the scene; "
                f"{hint}choose one of: {', '.join(choices) or '(none)'}"
            )


def _misplaced(scene: Scene, atom: Atom, arg: str) -> str | None:
    """The one-line fix when ``arg`` is a thing of the scene but of another kind."""
    try:
        obj = scene.object(arg)
    except KeyError:
        return None
    holds = kind_of(obj.kind).holds
    if atom.predicate in ("on", "in") and arg == atom.args[1] and holds and holds != atom.predicate:
        return f"the {arg} is a {obj.kind}: write {holds}({atom.args[0]}, {arg})"
    return f"the {arg} is a {obj.kind}, which '{atom.predicate}' does not take here"
