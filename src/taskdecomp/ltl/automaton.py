"""LTLf -> a minimal DFA over the formula's atoms, by formula progression.

Holds:
    TaskAutomaton -- the DFA: a letter is the set of atoms true in one state of the world (a
        bit mask over ``atoms``); ``step(q, letter)``; ``accepting``; ``dead`` (the state
        from which nothing is accepted: a violated constraint); ``distance`` (the fewest
        letters to acceptance).
    compile_formula -- Formula -> TaskAutomaton.
    holds_on -- the textbook semantics of a formula on a finite trace (for the tests that
        check the compiler against it).

How. A formula is put in negation normal form (with the weak next of LTLf: the negation of
``X a`` is ``WX !a``) and progressed over letters (Bacchus and Kabanza 2000; for finite traces
Giacomo and Vardi 2013): ``prog(a U b, s) = prog(b, s) | (prog(a, s) & a U b)`` and so on, with
``X a`` becoming ``a`` conjoined with an obligation that the trace goes on. The state after a
prefix is the progressed formula; it accepts when that formula holds on the empty rest of the
trace (U, F, X and atoms do not; R, G and weak next do). Conjunctions and disjunctions are kept
as flattened sets, so the progressed formulas are finitely many; the reachable ones are then
merged by Moore's partition refinement into the minimal DFA.

The trace of a task is the world's states from the start: the first letter is the start state.
"""

from __future__ import annotations

from dataclasses import dataclass

from taskdecomp.ltl.formula import (
    And,
    Atom,
    Const,
    Formula,
    Implies,
    Not,
    Or,
    SpecError,
    Temporal,
    atoms_of,
)

__all__ = ["MAX_ATOMS", "TaskAutomaton", "compile_formula", "holds_on"]

#: letters are all subsets of the atoms: 2**12 of them at most
MAX_ATOMS = 12

TRUE: tuple = ("T",)
FALSE: tuple = ("F",)
GOES_ON = ("U", TRUE, TRUE)  # F true: the trace has one more state (false on the empty rest)
ENDS_OR_GOES_ON = ("R", FALSE, FALSE)  # G false: true only on the empty rest


@dataclass(frozen=True)
class TaskAutomaton:
    """A DFA over letters (bit masks over ``atoms``): state 0 is the start."""

    atoms: tuple[Atom, ...]
    delta: tuple[tuple[int, ...], ...]  # state -> letter -> state
    accepting: frozenset[int]
    dead: int | None  # the rejecting sink, when some prefix can never be accepted
    distance: tuple[int | None, ...]  # fewest letters from the state to acceptance

    @property
    def states(self) -> int:
        return len(self.delta)

    def step(self, state: int, letter: int) -> int:
        return self.delta[state][letter]

    def start(self, letter: int) -> int:
        """The state after reading the first letter (the start of the episode)."""
        return self.delta[0][letter]

    def letter(self, truth) -> int:
        """The letter of a world: ``truth(atom) -> bool`` for each atom."""
        return sum(1 << i for i, atom in enumerate(self.atoms) if truth(atom))

    def accepts(self, letters) -> bool:
        state = 0
        for letter in letters:
            state = self.delta[state][letter]
        return state in self.accepting


def _nnf(f: Formula, negate: bool, index: dict[Atom, int]) -> tuple:
    if isinstance(f, Const):
        return TRUE if f.value != negate else FALSE
    if isinstance(f, Atom):
        return ("n", index[f]) if negate else ("a", index[f])
    if isinstance(f, Not):
        return _nnf(f.arg, not negate, index)
    if isinstance(f, Implies):
        return _nnf(Or(Not(f.left), f.right), negate, index)
    if isinstance(f, And | Or):
        kind = "&" if isinstance(f, And) != negate else "|"
        return _join(kind, [_nnf(f.left, negate, index), _nnf(f.right, negate, index)])
    assert isinstance(f, Temporal)
    right = _nnf(f.right, negate, index)
    if f.op == "F":  # F a = true U a; !F a = G !a = false R !a
        return ("R", FALSE, right) if negate else ("U", TRUE, right)
    if f.op == "G":
        return ("U", TRUE, right) if negate else ("R", FALSE, right)
    if f.op == "X":
        return ("WX", right) if negate else ("X", right)
    assert f.left is not None
    left = _nnf(f.left, negate, index)
    op = {"U": "R", "R": "U"}[f.op] if negate else f.op
    return (op, left, right)


def _join(kind: str, parts) -> tuple:
    """A flattened, simplified conjunction ('&') or disjunction ('|') of NNF formulas."""
    unit, zero = (TRUE, FALSE) if kind == "&" else (FALSE, TRUE)
    items: set = set()
    for part in parts:
        if part == zero:
            return zero
        if part == unit:
            continue
        items.update(part[1] if part[0] == kind else [part])
    if not items:
        return unit
    return next(iter(items)) if len(items) == 1 else (kind, frozenset(items))


# A state is a formula in disjunctive normal form: a set of clauses, each a set of
# elementary formulas (a literal, X, WX, U or R node of the original formula). The elementary
# formulas come from a finite set, so the states do too.
DNF_TRUE: frozenset = frozenset([frozenset()])
DNF_FALSE: frozenset = frozenset()
GOES_ON_DNF = frozenset([frozenset([GOES_ON])])
ENDS_DNF = frozenset([frozenset([ENDS_OR_GOES_ON])])


def _absorb(clauses) -> frozenset:
    """The clauses without those that contain another (implied) or an atom and its negation."""
    kept = sorted(set(clauses), key=len)
    out: list[frozenset] = []
    for c in kept:
        if any(o <= c for o in out):
            continue
        if any(e[0] in ("a", "n") and ({"a": "n", "n": "a"}[e[0]], e[1]) in c for e in c):
            continue  # a contradiction
        out.append(c)
    return frozenset(out)


def _or(a: frozenset, b: frozenset) -> frozenset:
    return _absorb(a | b)


def _and(a: frozenset, b: frozenset) -> frozenset:
    return _absorb(x | y for x in a for y in b)


def _dnf(f: tuple) -> frozenset:
    kind = f[0]
    if kind == "T":
        return DNF_TRUE
    if kind == "F":
        return DNF_FALSE
    if kind == "&":
        out = DNF_TRUE
        for g in f[1]:
            out = _and(out, _dnf(g))
        return out
    if kind == "|":
        out = DNF_FALSE
        for g in f[1]:
            out = _or(out, _dnf(g))
        return out
    return frozenset([frozenset([f])])


def _prog_elem(e: tuple, letter: int) -> frozenset:
    kind = e[0]
    if kind == "a":
        return DNF_TRUE if letter >> e[1] & 1 else DNF_FALSE
    if kind == "n":
        return DNF_FALSE if letter >> e[1] & 1 else DNF_TRUE
    if kind == "X":
        return _and(_dnf(e[1]), GOES_ON_DNF)
    if kind == "WX":
        return _or(_dnf(e[1]), ENDS_DNF)
    itself = frozenset([frozenset([e])])
    left, right = _prog(_dnf(e[1]), letter), _prog(_dnf(e[2]), letter)
    if kind == "U":
        return _or(right, _and(left, itself))
    return _and(right, _or(left, itself))  # R


def _prog(state: frozenset, letter: int) -> frozenset:
    out = DNF_FALSE
    for clause in state:
        part = DNF_TRUE
        for e in clause:
            part = _and(part, _prog_elem(e, letter))
            if not part:
                break
        out = _or(out, part)
    return out


def _accepts_empty(state: frozenset) -> bool:
    return any(all(e[0] in ("WX", "R") for e in clause) for clause in state)


def compile_formula(formula: Formula, max_states: int = 10_000) -> TaskAutomaton:
    """The minimal DFA of ``formula``.

    Raises:
        SpecError: more than MAX_ATOMS atoms, or more than ``max_states`` progressed formulas.
    """
    atoms = tuple(atoms_of(formula))
    if len(atoms) > MAX_ATOMS:
        raise SpecError(
            f"the spec has {len(atoms)} propositions; at most {MAX_ATOMS} fit in one automaton"
        )
    index = {atom: i for i, atom in enumerate(atoms)}
    letters = 1 << len(atoms)
    root = _dnf(_nnf(formula, False, index))
    start: frozenset = frozenset(
        [frozenset([("start",)])]
    )  # before any letter: its own state, never entered again
    found = {start: 0}
    order: list[frozenset] = [start]
    table: list[list[int]] = []
    while len(table) < len(order):
        current = order[len(table)]
        row = []
        for letter in range(letters):
            after = _prog(root if current is start else current, letter)
            if after not in found:
                if len(order) >= max_states:
                    raise SpecError(f"the spec's automaton has more than {max_states:,} states")
                found[after] = len(order)
                order.append(after)
            row.append(found[after])
        table.append(row)
    # the start accepts nothing: a trace has at least one state
    accepting = [f is not start and _accepts_empty(f) for f in order]
    return _minimal(atoms, table, accepting)


def _minimal(atoms, table, accepting) -> TaskAutomaton:
    """Moore's partition refinement, the start kept as state 0 and the rest in BFS order."""
    block = [(0 if i == 0 else 1 if accepting[i] else 2) for i in range(len(table))]
    while True:
        signature = [(block[i], tuple(block[j] for j in row)) for i, row in enumerate(table)]
        ids: dict = {}
        refined = [ids.setdefault(s, len(ids)) for s in signature]
        if len(ids) == len(set(block)):
            break
        block = refined
    # renumber: start first, then breadth-first over the letters
    number = {block[0]: 0}
    frontier = [0]
    representative = {block[0]: 0}
    while frontier:
        i = frontier.pop(0)
        for j in table[i]:
            if block[j] not in number:
                number[block[j]] = len(number)
                representative[block[j]] = j
                frontier.append(j)
    states = sorted(number, key=lambda b: number[b])
    delta = tuple(tuple(number[block[j]] for j in table[representative[b]]) for b in states)
    accept = frozenset(number[b] for b in states if accepting[representative[b]])
    distance = _distances(delta, accept)
    dead = next((q for q in range(len(delta)) if distance[q] is None), None)
    return TaskAutomaton(tuple(atoms), delta, accept, dead, distance)


def _distances(delta, accept) -> tuple[int | None, ...]:
    """Fewest letters from each state to an accepting one (breadth-first, backwards)."""
    into: dict[int, set[int]] = {}
    for q, row in enumerate(delta):
        for r in row:
            into.setdefault(r, set()).add(q)
    distance: list[int | None] = [None] * len(delta)
    frontier = sorted(accept)
    for q in frontier:
        distance[q] = 0
    while frontier:
        nxt = []
        for r in frontier:
            for q in sorted(into.get(r, ())):
                if distance[q] is None:
                    distance[q] = (distance[r] or 0) + 1
                    nxt.append(q)
        frontier = nxt
    return tuple(distance)


def holds_on(formula: Formula, trace: list[frozenset[Atom]], i: int = 0) -> bool:
    """Whether the finite, non-empty ``trace`` (the atoms true at each state) satisfies
    ``formula`` from position ``i``: LTLf's semantics written out, for checking."""
    n = len(trace)
    f = formula
    if isinstance(f, Const):
        return f.value
    if isinstance(f, Atom):
        return f in trace[i]
    if isinstance(f, Not):
        return not holds_on(f.arg, trace, i)
    if isinstance(f, And):
        return holds_on(f.left, trace, i) and holds_on(f.right, trace, i)
    if isinstance(f, Or):
        return holds_on(f.left, trace, i) or holds_on(f.right, trace, i)
    if isinstance(f, Implies):
        return not holds_on(f.left, trace, i) or holds_on(f.right, trace, i)
    assert isinstance(f, Temporal)
    if f.op == "X":
        return i + 1 < n and holds_on(f.right, trace, i + 1)
    if f.op == "F":
        return any(holds_on(f.right, trace, j) for j in range(i, n))
    if f.op == "G":
        return all(holds_on(f.right, trace, j) for j in range(i, n))
    assert f.left is not None
    if f.op == "U":
        return any(
            holds_on(f.right, trace, j) and all(holds_on(f.left, trace, k) for k in range(i, j))
            for j in range(i, n)
        )
    # a R b: b holds up to and including the first a, or always
    return all(
        holds_on(f.right, trace, j) or any(holds_on(f.left, trace, k) for k in range(i, j))
        for j in range(i, n)
    )
