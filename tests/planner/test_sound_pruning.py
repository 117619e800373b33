"""The planners' "impossible" and "shortest" against an exhaustive search, on random scenes.

Hypothesis writes small homes as scene files (1-3 rooms in a row; doors open, closed or locked,
a lock's key on the floor, on a support or in a container, sometimes behind its own door (the
loader refuses a lock with no key); now and then a spare key that opens nothing; supports and
containers, open or closed; things on the floor and stacks of up to five on the holders, in
the order listed; rooms too small to set anything down; 1-3 objectives), loads them with the
scene loader, and checks:

- the optimal planner (A* on the pruned grounded game, planner/prune.py) against a plain
  breadth-first search of the unpruned grounded game with 'close' and the stacks: the same
  solvability and the same shortest length, and A*'s plan replayed on the unpruned game,
  one stack top at a time, reaches the goal;
- the unpruned grounded game against TextWorld's own model (``shortest_plan``), and A*'s plan
  carried out in that model, on fewer scenes;
- ``make_plan`` with Q-learning, on fewer still: it calls exactly the impossible tasks
  impossible, and what it prints can be carried out;
- verify's goal-alone search on the simulator's DFA against its plain breadth-first search
  (the same optimum or the same "no solution"; the lower bound it prints when "not proven"
  at most the optimum), and no task the simulator can do called impossible by the planner.

The quick run checks a few hundred scenes, the same ones each run; ``-m slow`` thousands of
new ones (tests/properties.py's ``QUICK`` and ``SLOW``). A counterexample becomes an explicit
case in test_stack_pruning.py.
"""

from __future__ import annotations

from collections import deque

import pytest
from hypothesis import assume, event, given, note, settings
from hypothesis import strategies as st

from planner.carried_out import carry_out
from properties import QUICK, SLOW
from taskdecomp.abstraction.game import build_game
from taskdecomp.ltl import spec_of_tasks
from taskdecomp.planner import TextWorldModel, make_plan, shortest_plan
from taskdecomp.planner.execute import CarryOutError
from taskdecomp.planner.grounded import SKIPPED_VERBS, GroundedGame, optimal_plan
from taskdecomp.planner.qlearning import QLearningConfig
from taskdecomp.planner.search import ImpossibleTaskError
from taskdecomp.scene import parse_scene
from taskdecomp.task import default_tasks
from taskdecomp.verify.dfa import SceneDFA
from taskdecomp.verify.search import SearchFailure, Solution, _breadth_first, solve

COLORS = ("red", "green", "blue", "purple", "yellow", "grey")
ROOMS = ("hall", "living room", "study")
SUPPORTS = ("sofa", "shelf", "table", "desk")
CONTAINERS = ("fridge", "drawer", "wardrobe", "basket")
THINGS = ("book", "remote", "sweater", "mug", "sock")
#: the reference search stops here; a scene past it is counted, not checked
LIMIT = 20_000


@st.composite
def homes(draw) -> str:
    """A scene file: rooms of 2-3 x 2-3 cells in a row, the doors in the bottom row between
    them, furniture and floor things in the top row (so no way is blocked), the agent in the
    bottom row."""
    n = draw(st.integers(1, 3))
    widths = [draw(st.integers(2, 3)) for _ in range(n)]
    height = draw(st.integers(2, 3))
    starts = [1 + sum(w + 1 for w in widths[:i]) for i in range(n)]
    grid = [["#"] * (sum(widths) + n + 1) for _ in range(height + 2)]
    for x0, w in zip(starts, widths, strict=True):
        for x in range(x0, x0 + w):
            for y in range(1, height + 1):
                grid[y][x] = "."
    letters = iter("ABCEFGHJKLMNOPQRSTUVWXYZ")
    free = {i: [(x, 1) for x in range(starts[i], starts[i] + widths[i])] for i in range(n)}
    lines: list[str] = []
    colors = list(draw(st.permutations(COLORS)))
    locks: list[tuple[str, int]] = []  # (colour, the door's index)
    for i in range(n - 1):
        state = draw(st.sampled_from(["open", "closed", "locked", "locked"]))
        color = colors.pop()
        letter = next(letters)
        grid[height][starts[i] + widths[i]] = letter
        lines.append(
            f"  {letter}: {{name: {color} door, kind: door, state: {state}, color: {color}}}"
        )
        if state == "locked":
            locks.append((color, i))
    holders: list[tuple[str, str, int]] = []  # (name, kind, room)
    for k in range(draw(st.integers(1, min(4, sum(widths))))):
        rooms = [i for i in range(n) if free[i]]
        room = draw(st.sampled_from(rooms))
        x, y = free[room].pop(draw(st.integers(0, len(free[room]) - 1)))
        letter = next(letters)
        grid[y][x] = letter
        if draw(st.booleans()):
            name = SUPPORTS[k]
            lines.append(f"  {letter}: {{name: {name}, kind: support, color: grey}}")
            holders.append((name, "support", room))
        else:
            name, state = CONTAINERS[k], draw(st.sampled_from(["open", "closed"]))
            lines.append(f"  {letter}: {{name: {name}, kind: container, state: {state}}}")
            holders.append((name, "container", room))
    keys = [(f"{color} key", "key", color) for color, _ in locks]
    if len(keys) < 2 and draw(st.integers(0, 3)) == 0:  # a spare key that opens nothing
        keys.append((f"{colors[0]} key", "key", colors[0]))
    things = [(t, "movable", draw(st.sampled_from(COLORS))) for t in THINGS]
    things = things[: draw(st.integers(1, max(1, 5 - len(keys))))]
    movables = draw(st.permutations(things + keys))  # the order listed: a stack's bottom first
    start: dict[str, tuple[str, int]] = {}  # thing -> (holder or '', room)
    for name, kind, color in movables:
        floor = [i for i in range(n) if free[i]]
        stacked = holders[0] if draw(st.booleans()) else draw(st.sampled_from(holders))
        if floor and draw(st.integers(0, 2)) == 0:
            room = draw(st.sampled_from(floor))
            x, y = free[room].pop(draw(st.integers(0, len(free[room]) - 1)))
            letter = next(letters)
            grid[y][x] = letter
            lines.append(f"  {letter}: {{name: {name}, kind: {kind}, color: {color}}}")
            start[name] = ("", room)
        else:
            holder, holder_kind, room = stacked
            relation = "in" if holder_kind == "container" else "on"
            lines.append(f"  {name}: {{kind: {kind}, {relation}: {holder}, color: {color}}}")
            start[name] = (holder, room)
    objectives = []
    things = draw(st.permutations(list(start)))
    for thing in things[: draw(st.integers(1, min(3, len(things))))]:
        goals = [h for h in holders if h[0] != start[thing][0]]
        if goals:
            holder, _, room = draw(st.sampled_from(goals))
            objectives.append(f"  - {{object: {thing}, support: {holder}, room: {ROOMS[room]}}}")
    agent_room = draw(st.integers(0, n - 1))
    x = draw(st.integers(starts[agent_room], starts[agent_room] + widths[agent_room] - 1))
    grid[height][x] = "@"
    text = "\n".join(
        ["name: random home", "map: |", *(f"  {''.join(row)}" for row in grid), "rooms:"]
        + [f"  {ROOMS[i]}: [{starts[i]}, {height}]" for i in range(n)]
        + ["objects:", *lines, "agent: {direction: east}", "task:", *objectives]
    )
    assume(objectives)  # none when every thing starts on the only holder
    return text + "\n"


def load(text: str):
    note(text)
    scene = parse_scene(text)
    return scene, build_game(scene, default_tasks(scene))


def exhaustive(text_game) -> tuple[int | None, int, GroundedGame]:
    """The fewest commands to the goal (None: no sequence reaches it, -1: past ``LIMIT``
    states), the states seen, and the game searched: breadth-first over every grounded verb
    the planners could use, 'close' included, nothing pruned, a holder taken from at its top
    only; the goal as TextWorld tests it."""
    grounded = GroundedGame(text_game, skipped=SKIPPED_VERBS - {"close"}, prune=False)
    stacks = grounded.stacks
    root = (grounded.start, stacks.start)
    if reached(grounded, root[0]):
        return 0, 1, grounded
    depth, frontier = {root: 0}, deque([root])
    while frontier:
        node = frontier.popleft()
        state, order = node
        for action in grounded.successors(state):
            if not stacks.allows(order, action.command):
                continue
            child = (grounded.apply(state, action), stacks.after(order, action.command))
            if child in depth:
                continue
            depth[child] = depth[node] + 1
            if reached(grounded, child[0]):
                return depth[child], len(depth), grounded
            if len(depth) > LIMIT:
                return -1, len(depth), grounded
            frontier.append(child)
    return None, len(depth), grounded


def reached(grounded: GroundedGame, state: int) -> bool:
    """Whether TextWorld's own model calls ``state`` a win (asked only where the facts every
    winning event needs hold)."""
    if state & grounded.goal != grounded.goal:
        return False
    model = TextWorldModel(grounded.text_game)
    return model.is_goal(frozenset(f for i, f in enumerate(grounded.facts) if state >> i & 1))


def replay(grounded: GroundedGame, plan) -> bool:
    """Whether ``plan`` applies command by command to the unpruned game, taking from a
    holder's top only, and ends in the goal."""
    state, order = grounded.start, grounded.stacks.start
    for command in plan:
        actions = [a for a in grounded.successors(state) if a.command == command]
        if len(actions) != 1 or not grounded.stacks.allows(order, command):
            return False
        state, order = grounded.apply(state, actions[0]), grounded.stacks.after(order, command)
    return reached(grounded, state)


def check_optimal_planner(text: str) -> None:
    _, game = load(text)
    best, seen, unpruned = exhaustive(game)
    if best == -1:
        event("past the reference search's limit")
        return
    result = optimal_plan(GroundedGame(game))
    assert not result.exhausted_budget
    assert result.length == best, (result.plan, result.reason, best, seen)
    if result.plan is None:
        event("impossible")
        return
    assert replay(unpruned, result.plan), result.plan
    event(f"solvable in {best // 5 * 5}-{best // 5 * 5 + 4} commands")
    goals = {task.object for task in default_tasks(game.scene)}
    moved = {c.split(" from ")[0][5:] for c in result.plan if c.startswith("take ")}
    if moved - goals - {o.name for o in game.scene.keys}:
        event("a thing taken off the top of a stack and set aside")
    if any(c.startswith("drop ") for c in result.plan):
        event("a thing dropped on the way")


@settings(QUICK, max_examples=300)
@given(homes())
def test_a_star_on_the_pruned_game_agrees_with_exhaustive_search(text):
    check_optimal_planner(text)


@pytest.mark.slow
@settings(SLOW, max_examples=2_500)
@given(homes())
def test_a_star_on_the_pruned_game_agrees_with_exhaustive_search_on_thousands(text):
    check_optimal_planner(text)


def check_grounding(text: str) -> None:
    _, game = load(text)
    best, _, _ = exhaustive(game)
    textworld = shortest_plan(TextWorldModel(game), budget=3_000)
    if best == -1 or textworld.exhausted_budget:
        event("past the limit of a search")
        return
    assert textworld.length == best, (textworld.plan, textworld.reason, best)
    result = optimal_plan(GroundedGame(game))
    if result.plan is not None:
        assert carry_out(game, result.plan), result.plan


@settings(QUICK, max_examples=40)
@given(homes())
def test_the_unpruned_grounded_game_is_textworlds_own(text):
    check_grounding(text)


@pytest.mark.slow
@settings(SLOW, max_examples=150)
@given(homes())
def test_the_unpruned_grounded_game_is_textworlds_own_on_hundreds(text):
    check_grounding(text)


def check_q_learning(text: str) -> None:
    scene, game = load(text)
    best, _, _ = exhaustive(game)
    if best == -1:
        return
    config = QLearningConfig(max_epochs=1, max_episodes=40, max_steps=100)
    tasks = default_tasks(scene)
    if best is None:
        with pytest.raises(ImpossibleTaskError):
            make_plan(scene, tasks, planner="q-learning", config=config, q_seconds=2.0)
        event("impossible")
        return
    try:
        plan = make_plan(scene, tasks, planner="q-learning", config=config, q_seconds=2.0)
    except CarryOutError:
        # no claim of the planners: the plan's check in the simulator (planner/execute.py)
        # refuses a plan it cannot carry out or repair; one such refusal of a task the
        # simulator can do is kept in test_stack_pruning.py (NO_FREE_CELL_LEFT)
        event("refused by the plan's check in the simulator")
        return
    assert len(plan.shortest) == best
    assert carry_out(game, plan.commands) and carry_out(game, plan.shortest)
    event("q-learning's own plan" if plan.source == "q-learning" else "the optimal plan")


@settings(QUICK, max_examples=8)
@given(homes())
def test_q_learning_refuses_only_the_impossible_and_prints_what_can_be_carried_out(text):
    check_q_learning(text)


@pytest.mark.slow
@settings(SLOW, max_examples=50)
@given(homes())
def test_q_learning_refuses_only_the_impossible_on_fifty(text):
    check_q_learning(text)


def check_verify(text: str) -> None:
    """verify's goal-alone search (A* with its bound) against its plain breadth-first search
    on the simulator's DFA, its "not proven" lower bound against the optimum, and the
    planner's "impossible" against the simulator's."""
    scene, game = load(text)
    tasks = default_tasks(scene)
    spec = spec_of_tasks(scene, tasks) if len(tasks) > 1 else None
    dfa = SceneDFA(scene, tasks[-1], spec)
    start = dfa.start_states()[0]
    plain = _breadth_first(dfa, start, None, 30_000)
    if isinstance(plain, SearchFailure) and plain.exhausted_budget:
        event("past the limit of the simulator's search")
        return
    found = solve(dfa, start, None, 30_000)
    if isinstance(plain, SearchFailure):
        assert isinstance(found, SearchFailure) and not found.exhausted_budget, found
        best, _, _ = exhaustive(game)
        assert best is None, f"the planner plans {best} commands the simulator cannot do"
        event("impossible in the simulator")
        return
    assert isinstance(found, Solution) and found.length == plain.length, found
    cut = solve(dfa, start, None, 20)
    if isinstance(cut, SearchFailure):
        assert cut.lower is not None and cut.lower <= plain.length, (cut, plain.length)
        event("not proven within 20 states, bounded below")
    best, _, _ = exhaustive(game)
    assert best is not None, "the planner calls impossible what the simulator does"
    event("solvable in the simulator")


@settings(QUICK, max_examples=20)
@given(homes())
def test_verify_and_the_planner_agree_with_the_simulators_exhaustive_search(text):
    check_verify(text)


@pytest.mark.slow
@settings(SLOW, max_examples=100)
@given(homes())
def test_verify_and_the_planner_agree_with_the_simulators_exhaustive_search_on_a_hundred(text):
    check_verify(text)
