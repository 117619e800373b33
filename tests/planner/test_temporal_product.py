"""The product planner's pruning and bound against an exhaustive search: on small random scenes
(stacks, keys in containers, locked and closed doors) and specs with order and constraints, the
pruned A* and an unpruned breadth-first search of the product agree on solvability and on the
shortest length, and A*'s plan is accepted when played on the unpruned game."""

from __future__ import annotations

from collections import deque

import pytest
from hypothesis import assume, event, given, settings
from hypothesis import strategies as st

from properties import QUICK, SLOW
from taskdecomp.abstraction.game import build_game
from taskdecomp.ltl import make_spec
from taskdecomp.ltl.formula import SpecError
from taskdecomp.planner.grounded import GroundedGame
from taskdecomp.planner.product import ProductRules, fact_letters
from taskdecomp.planner.temporal import TEMPORAL_SKIPPED, product_plan
from taskdecomp.scene import parse_scene

SUPPORTS = ("table", "shelf", "desk")
CONTAINERS = ("box", "drawer", "fridge")
THINGS = ("apple", "book", "cup")
KEY_COLORS = ("red", "green")


@st.composite
def scenes(draw):
    """YAML of 1-3 rooms of 3x3 in a row: furniture in the top corners, one thing on the
    floor at most per room (bottom middle), doors open, closed or locked (the key somewhere),
    things stacked on the holders in the order listed."""
    rooms = draw(st.integers(1, 3))
    width = 4 * rooms + 1
    grid = [["#"] * width for _ in range(5)]
    for i in range(rooms):
        for x in range(4 * i + 1, 4 * i + 4):
            for y in range(1, 4):
                grid[y][x] = "."
    grid[2][1] = "@"
    objects, letters = [], iter("ABCDEFGHIJKLMNOPQRSTUVWXYZ")
    holders: list[tuple[str, str]] = []  # (name, kind)
    cells = [(4 * i + dx, 1) for i in range(rooms) for dx in (1, 3)]
    for x, y in draw(st.lists(st.sampled_from(cells), min_size=2, max_size=3, unique=True)):
        letter = next(letters)
        grid[y][x] = letter
        if draw(st.booleans()):
            name = SUPPORTS[sum(k == "support" for _, k in holders)]
            objects.append(f"  {letter}: {{name: {name}, kind: support}}")
            holders.append((name, "support"))
        else:
            name = CONTAINERS[sum(k == "container" for _, k in holders)]
            state = draw(st.sampled_from(["open", "closed"]))
            objects.append(f"  {letter}: {{name: {name}, kind: container, state: {state}}}")
            holders.append((name, "container"))
    locks = []
    for i in range(rooms - 1):
        letter = next(letters)
        grid[2][4 * i + 4] = letter
        state = draw(st.sampled_from(["open", "closed", "locked", "locked"]))
        if state == "locked" and len(locks) < len(KEY_COLORS):
            color = KEY_COLORS[len(locks)]
            locks.append(color)
        else:
            state, color = ("closed" if state == "locked" else state), "yellow"
        objects.append(
            f"  {letter}: {{name: door {i + 1}, kind: door, state: {state}, color: {color}}}"
        )
    floors = [(4 * i + 2, 3) for i in range(rooms)]
    things = list(THINGS[: draw(st.integers(1, 3))])
    movables = [(t, "movable", "blue") for t in things] + [(f"{c} key", "key", c) for c in locks]
    start = {}
    for name, kind, color in movables:
        options = [h for h, _ in holders] + (["floor"] if floors else [])
        # the first holder half the time: stacks
        where = holders[0][0] if draw(st.booleans()) else draw(st.sampled_from(options))
        start[name] = where
        if where == "floor":
            x, y = floors.pop(draw(st.integers(0, len(floors) - 1)))
            letter = next(letters)
            grid[y][x] = letter
            objects.append(f"  {letter}: {{name: {name}, kind: {kind}, color: {color}}}")
        else:
            relation = "in" if dict(holders)[where] == "container" else "on"
            objects.append(f"  {name}: {{kind: {kind}, {relation}: {where}, color: {color}}}")
    text = "\n".join(
        ["name: random", "map: |", *(f"  {''.join(row)}" for row in grid), "rooms:"]
        + [f"  room {i + 1}: [{4 * i + 2}, 2]" for i in range(rooms)]
        + ["objects:", *objects, "agent: {direction: east}"]
    )
    return parse_scene(text + "\n"), start, holders, rooms


@st.composite
def cases(draw):
    """A scene and a spec over it: order, constraints, a closed thing, a choice, until."""
    scene, start, holders, rooms = draw(scenes())
    kinds = dict(holders)
    things = [t for t in start if not t.endswith(" key")]

    def placement(thing=None):
        thing = thing or draw(st.sampled_from(things))
        away = [h for h, _ in holders if h != start[thing]]  # mostly not true at the start
        holder = draw(st.sampled_from(away or [h for h, _ in holders]))
        return f"{'in' if kinds[holder] == 'container' else 'on'}({thing}, {holder})"

    room = f"room {draw(st.integers(1, rooms))}"
    other = f"room {draw(st.integers(1, rooms))}"
    opens = [h for h, k in holders if k == "container"] + [
        f"door {i + 1}" for i in range(rooms - 1)
    ]
    thing = draw(st.sampled_from(things))
    a, b = placement(), placement()
    y = draw(st.sampled_from(opens)) if opens else None
    forms = [
        f"F({a} & F({b} & at({room})))",
        f"F({a} & {b} & at({room}))",
        f"F({a} & at({room})) & G !at({other})",
        f"F({a}) & G !holding({thing})",
        f"F({a} | {b})",
        f"F({a} & F({placement(a[a.index('(') + 1 : a.index(',')])}))",
        f"F(holding({thing}) & F({b}))",
        f"F({a}) & F({b})",
    ]
    if y is not None:
        forms += [
            f"F({a}) & G !open({y})",
            f"F({a} & F({b})) & G(open({y}) -> G open({y}))",
            f"F({a} & closed({y}))",
            f"!open({y}) U {a}",
            f"F(open({y}) & F({a} & closed({y})))",
        ]
    text = draw(st.sampled_from(forms))
    try:
        spec = make_spec(scene, text)
    except SpecError:  # unsatisfiable whatever the scene (one thing in two places at once)
        assume(False)
    return scene, spec


def _letters(grounded: GroundedGame, atoms) -> list[int]:
    """Per atom, the facts that make it true, written out anew from the atoms' meaning."""
    name = grounded.text_game.name_of
    named = [(f.name, *(name(a.name) for a in f.arguments)) for f in grounded.facts]
    meaning = {
        "on": lambda args: [("on", *args)],
        "in": lambda args: [("in", *args)],
        "open": lambda args: [("open", args[0])],
        "closed": lambda args: [("closed", args[0]), ("locked", args[0])],
        "holding": lambda args: [("in", args[0], "I")],
        "at": lambda args: [("at", "P", args[0])],
    }
    return [
        sum(1 << i for i, fact in enumerate(named) if fact in meaning[atom.predicate](atom.args))
        for atom in atoms
    ]


def exhaustive(text_game, spec) -> int | None:
    """The fewest commands whose trace the automaton accepts (0: the start does), or None:
    breadth-first over every product state, every grounded verb, nothing pruned."""
    grounded = GroundedGame(text_game, skipped=TEMPORAL_SKIPPED, prune=False)
    automaton, stacks = spec.automaton, grounded.stacks
    masks = _letters(grounded, automaton.atoms)

    def letter(state):
        return sum(1 << i for i, mask in enumerate(masks) if state & mask)

    first = automaton.start(letter(grounded.start))
    if first in automaton.accepting:
        return 0
    root = (grounded.start, first, stacks.start)
    depth, frontier = {root: 0}, deque([root])
    while frontier:
        node = frontier.popleft()
        state, q, order = node
        if q == automaton.dead:
            continue
        for action in grounded.successors(state):
            if not stacks.allows(order, action.command):
                continue
            after = grounded.apply(state, action)
            child = (after, automaton.step(q, letter(after)), stacks.after(order, action.command))
            if child[1] in automaton.accepting:
                return depth[node] + 1
            if child not in depth:
                depth[child] = depth[node] + 1
                frontier.append(child)
    return None


def accepted(text_game, spec, plan) -> bool:
    """Whether ``plan`` applies, command by command, to the unpruned game (tops of stacks
    only) and its trace is accepted without breaking the spec on the way."""
    grounded = GroundedGame(text_game, skipped=TEMPORAL_SKIPPED, prune=False)
    automaton, stacks = spec.automaton, grounded.stacks
    masks = _letters(grounded, automaton.atoms)
    state, order = grounded.start, stacks.start
    q = automaton.start(sum(1 << i for i, m in enumerate(masks) if state & m))
    for command in plan:
        actions = [a for a in grounded.successors(state) if a.command == command]
        if len(actions) != 1 or not stacks.allows(order, command):
            return False
        state, order = grounded.apply(state, actions[0]), stacks.after(order, command)
        q = automaton.step(q, sum(1 << i for i, m in enumerate(masks) if state & m))
        if q == automaton.dead:
            return False
    return q in automaton.accepting


def bounds_along(text_game, spec, plan) -> list[int]:
    """The product planner's bound in each state of ``plan``'s trace."""
    grounded = GroundedGame(text_game, skipped=TEMPORAL_SKIPPED, prune=False)
    automaton, rules = spec.automaton, ProductRules(grounded, spec.automaton)
    masks = fact_letters(grounded, automaton.atoms)
    state = grounded.start
    q = automaton.start(sum(1 << i for i, m in enumerate(masks) if state & m))
    out = [rules.bound(state, q)]
    for command in plan:
        state = grounded.apply(
            state, next(a for a in grounded.successors(state) if a.command == command)
        )
        q = automaton.step(q, sum(1 << i for i, m in enumerate(masks) if state & m))
        out.append(rules.bound(state, q))
    return out


def _agree(scene, spec) -> None:
    text_game = build_game(scene, spec.objectives)
    found = product_plan(text_game, spec)
    truth = exhaustive(text_game, spec)
    event("solvable" if truth else "holds at the start" if truth == 0 else "impossible")
    holders = [o.holder for o in scene.objects if o.holder]
    event(f"stacked: {len(set(holders)) < len(holders)}")
    event(f"locked: {any(d.state == 'locked' for d in scene.door_objects)}")
    if truth == 0:
        assert found.plan is None and "holds at the start" in (found.reason or "")
        return
    assert found.length == truth, (spec.text, found.plan, found.reason)
    if found.plan is not None:
        assert accepted(text_game, spec, found.plan), (spec.text, found.plan)
        # the bound never exceeds what is left of the plan: a shortest plan's rest is shortest
        for done, bound in enumerate(bounds_along(text_game, spec, found.plan)):
            assert bound <= len(found.plan) - done, (spec.text, found.plan, done)


@settings(QUICK, max_examples=60)
@given(cases())
def test_the_pruned_product_agrees_with_the_exhaustive_search(case):
    _agree(*case)


@pytest.mark.slow
@settings(SLOW, max_examples=600)
@given(cases())
def test_the_pruned_product_agrees_with_the_exhaustive_search_on_many_scenes(case):
    _agree(*case)
