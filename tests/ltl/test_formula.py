"""Task specs: the grammar, the checks against a scene, and the compiler against LTLf's
semantics."""

from __future__ import annotations

import random

import pytest

from taskdecomp.ltl import SpecError, compile_formula, holds_on, make_spec, parse_formula
from taskdecomp.ltl.formula import And, Atom, Const, Implies, Not, Or, Temporal
from taskdecomp.scene import load_scene
from taskdecomp.task import default_task

ATOMS = [Atom("on", ("a", "b")), Atom("open", ("c",)), Atom("at", ("r",))]


def _random_formula(rng: random.Random, depth: int):
    if depth == 0 or rng.random() < 0.25:
        return rng.choice([*ATOMS, Const(True), Const(False)])
    op = rng.choice("!&|>FGXUR")
    if op == ">":
        return Implies(_random_formula(rng, depth - 1), _random_formula(rng, depth - 1))
    if op == "!":
        return Not(_random_formula(rng, depth - 1))
    if op in "&|":
        pair = (_random_formula(rng, depth - 1), _random_formula(rng, depth - 1))
        return And(*pair) if op == "&" else Or(*pair)
    if op in "FGX":
        return Temporal(op, None, _random_formula(rng, depth - 1))
    return Temporal(op, _random_formula(rng, depth - 1), _random_formula(rng, depth - 1))


def test_the_automaton_accepts_exactly_the_traces_that_satisfy_the_formula():
    rng = random.Random(7)
    for _ in range(300):
        formula = _random_formula(rng, 4)
        automaton = compile_formula(formula)
        for _ in range(25):
            trace = [
                frozenset(a for a in ATOMS if rng.random() < 0.5) for _ in range(rng.randint(1, 6))
            ]
            letters = [automaton.letter(lambda atom, s=s: atom in s) for s in trace]
            assert automaton.accepts(letters) == holds_on(formula, trace), (formula, trace)


def test_the_automaton_is_minimal_and_marks_the_dead_state():
    ordered = compile_formula(parse_formula("F(on(a, b) & F open(c))"))
    assert ordered.states == 4 and ordered.dead is None and ordered.distance[0] == 1
    avoid = compile_formula(parse_formula("F on(a, b) & G !open(c)"))
    assert avoid.dead is not None and avoid.distance[avoid.dead] is None
    # a letter with open(c) true leads to the dead state from the start
    assert avoid.start(0b10) == avoid.dead


def test_text_round_trips_through_the_tree():
    for text in ["F(on(key, table) & F on(apple, table))", "!open(door) U on(key, table)",
                 "G(!open(door) | G open(door))", "F on(apple, table) & G !at(kitchen)",
                 "G(open(door) -> G open(door))"]:  # fmt: skip
        formula = parse_formula(text)
        assert str(formula) == text
        assert parse_formula(str(formula)) == formula


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("F(", "ends too soon"),
        ("F(on(apple, table)) $", "column 21"),
        ("F on(apple, table) &", "ends too soon"),
        ("X on(apple, table)", "'X' (next) is not allowed"),
        ("", "empty"),
        ("F on(apple table) & ", "ends too soon"),
    ],
)
def test_syntax_errors_name_the_place(text, words):
    with pytest.raises(SpecError, match=None) as error:
        parse_formula(text)
    assert words in str(error.value)


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("F on(aple, table)", ["column 3", "'aple' is not a movable", "did you mean 'apple'"]),
        ("F in(apple, table)", ["the table is a support: write on(apple, table)"]),
        ("F fridge(apple)", ["unknown proposition 'fridge'", "holding(movable)"]),
        ("F on(apple)", ["'on' takes 2 arguments"]),
        ("G !at(garage)", ["'garage' is not a room", "living room, kitchen"]),
        ("F(on(apple, table) & !on(apple, table))", ["unsatisfiable"]),
    ],
)
def test_a_spec_that_does_not_fit_the_scene_is_refused_with_the_fix(text, words):
    with pytest.raises(SpecError) as error:
        make_spec(load_scene("medium"), text)
    for word in words:
        assert word in str(error.value)


def test_a_final_state_spec_is_the_papers_task():
    scene = load_scene("medium")
    spec = make_spec(scene, "F(on(apple, table) & at(living room))")
    assert spec.reach == (default_task(scene),) and not spec.constrained
    assert make_spec(scene, "F on(apple, table) & G !closed(door)").reach is None
    assert make_spec(scene, "F(on(apple, table) & at(kitchen))").reach is None  # another room


def _mona_dfa(formula_text: str):
    """ltlf2dfa's DFA (MONA's) as (initial, accepting, [(source, target, guard)])."""
    import re

    from ltlf2dfa.parser.ltlf import LTLfParser

    dot = LTLfParser()(formula_text).to_dfa()
    accepting = set()
    for line in dot.splitlines():
        if "doublecircle" in line:
            accepting |= {int(n) for n in re.findall(r"\b(\d+)\b", line.split("]", 1)[1])}
    initial = int(re.search(r"init -> (\d+)", dot).group(1))
    edges = [(int(a), int(b), guard) for a, b, guard in
             re.findall(r"(\d+) -> (\d+) \[label=\"([^\"]*)\"\]", dot)]  # fmt: skip
    return initial, accepting, edges


def _guard_holds(guard: str, true: set[str]) -> bool:
    import re

    python = re.sub(r"\b(p\d+)\b", lambda m: str(m.group(1) in true), guard)
    python = python.replace("~", " not ").replace("&", " and ").replace("|", " or ")
    return bool(eval(python.replace("true", "True")))  # noqa: S307


def test_the_compiler_agrees_with_ltlf2dfa_where_mona_is_installed():
    import shutil

    pytest.importorskip("ltlf2dfa")
    if shutil.which("mona") is None:
        pytest.skip("MONA is not installed (ltlf2dfa needs it); the semantics test above checks")
    rng = random.Random(11)
    names = {atom: f"p{i}" for i, atom in enumerate(ATOMS)}
    checked = 0
    while checked < 40:
        formula = _random_formula(rng, 3)
        text = str(formula)
        if "true" in text or "false" in text:
            continue  # the two tools spell the constants differently
        checked += 1
        for atom, name in names.items():
            text = text.replace(str(atom), name)
        initial, accepting, edges = _mona_dfa(text)
        ours = compile_formula(formula)
        for _ in range(20):
            trace = [
                frozenset(a for a in ATOMS if rng.random() < 0.5) for _ in range(rng.randint(1, 6))
            ]
            state = initial
            for letter in trace:
                true = {names[a] for a in letter}
                state = next(b for a, b, g in edges if a == state and _guard_holds(g, true))
            letters = [ours.letter(lambda atom, s=s: atom in s) for s in trace]
            assert ours.accepts(letters) == (state in accepting), (formula, trace)
