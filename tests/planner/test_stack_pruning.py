"""The optimal planner's pruning with stacks: a thing on top of a goal's thing or a key is
taken off first (planner/prune.py), the planners agree with the unpruned breadth-first
search, and the plans they print can be carried out one stack top at a time."""

from __future__ import annotations

import pytest

from planner.carried_out import carry_out
from taskdecomp.abstraction.game import build_game
from taskdecomp.planner import TextWorldModel, make_plan, shortest_plan
from taskdecomp.planner.execute import CarryOutError
from taskdecomp.planner.grounded import GroundedGame, optimal_plan
from taskdecomp.planner.qlearning import QLearningConfig
from taskdecomp.planner.search import ImpossibleTaskError
from taskdecomp.scene import parse_scene
from taskdecomp.task import default_tasks

# the first case: the remote is listed after the book, so it lies on top of it
BOOK_UNDER_REMOTE = """
name: book under remote
map: |
  #######
  #@...B#
  #.S...#
  #######
rooms:
  living room: [1, 1]
objects:
  S: {name: sofa, kind: support, color: purple}
  B: {name: bookshelf, kind: support, color: blue}
  book: {kind: movable, on: sofa, color: red}
  remote: {kind: movable, on: sofa, color: green}
agent: {direction: east}
task: {object: book, support: bookshelf, room: living room}
"""

# the second case: the key of the storeroom lies in a wardrobe under a sweater
KEY_UNDER_SWEATER = """
name: key under sweater
map: |
  #######
  #@.W#.#
  #...D.#
  #..T#X#
  #######
rooms:
  hall: [1, 1]
  storeroom: [5, 1]
objects:
  D: {name: storeroom door, kind: door, state: locked, color: yellow}
  W: {name: wardrobe, kind: container, state: closed, color: blue}
  T: {name: table, kind: support, color: purple}
  key: {kind: key, in: wardrobe, color: yellow}
  sweater: {kind: movable, in: wardrobe, color: green}
  X: {name: box, kind: movable, color: red}
agent: {direction: east}
task: {object: box, support: table, room: hall}
"""

# a pen under the goal's thing (never needed), two things over it, and a second objective
# whose thing lies under the first objective's
TALL_STACK = """
name: tall stack
map: |
  ########
  #@.S.B.#
  #......#
  #....T.#
  ########
rooms:
  den: [1, 1]
objects:
  S: {name: sofa, kind: support, color: purple}
  B: {name: bookshelf, kind: support, color: blue}
  T: {name: table, kind: support, color: grey}
  pen: {kind: movable, on: sofa, color: yellow}
  book: {kind: movable, on: sofa, color: red}
  mug: {kind: movable, on: sofa, color: green}
  remote: {kind: movable, on: sofa, color: grey}
agent: {direction: east}
task:
  - {object: mug, support: table, room: den}
  - {object: book, support: bookshelf, room: den}
"""

# the key lies in the goal's box under a sock; the box is closed and behind nothing
KEY_IN_GOAL_BOX = """
name: key in goal box
map: |
  ########
  #@.C#..#
  #...D.Y#
  ########
rooms:
  hall: [1, 1]
  closet: [5, 1]
objects:
  D: {name: closet door, kind: door, state: locked, color: red}
  C: {name: box, kind: container, state: closed, color: blue}
  Y: {name: toy, kind: movable, color: green}
  key: {kind: key, in: box, color: red}
  sock: {kind: movable, in: box, color: grey}
agent: {direction: east}
task: {object: toy, support: box, room: hall}
"""

# found by test_sound_pruning.py: a room where nothing can be set down without blocking the
# way has no drop (scene.zones.zones_without_drop), so the things over the book go into the
# drawer, which no goal asks for them to be in
NO_ROOM_TO_DROP = """
name: no room to drop
map: |
  ####
  #AB#
  #@.#
  ####
rooms:
  hall: [1, 2]
objects:
  A: {name: sofa, kind: support, color: grey}
  B: {name: drawer, kind: container, state: closed}
  book: {kind: movable, on: sofa, color: purple}
  sweater: {kind: movable, on: sofa, color: green}
  remote: {kind: movable, on: sofa, color: red}
  mug: {kind: movable, on: sofa, color: green}
  sock: {kind: movable, on: sofa, color: red}
agent: {direction: east}
task:
  - {object: book, support: drawer, room: hall}
"""

CASES = [BOOK_UNDER_REMOTE, KEY_UNDER_SWEATER, TALL_STACK, KEY_IN_GOAL_BOX, NO_ROOM_TO_DROP]


@pytest.mark.parametrize("text", CASES, ids=lambda t: t.split("\n")[1][6:])
def test_a_thing_on_top_is_taken_off_and_the_plan_is_as_short_as_breadth_first(text):
    scene = parse_scene(text)
    game = build_game(scene, default_tasks(scene))
    result = optimal_plan(GroundedGame(game))
    exact = shortest_plan(TextWorldModel(game))
    assert exact.plan is not None and result.plan is not None, result.reason
    assert len(result.plan) == len(exact.plan)
    assert carry_out(game, result.plan)
    # TextWorld alone (no stacks) would take from under the top: the stacks cost commands
    assert len(exact.plan) > shortest_plan(TextWorldModel(game), stacks=False).length


def test_the_pruning_takes_a_thing_off_its_stack_only_and_nothing_under_the_goals():
    scene = parse_scene(TALL_STACK)
    grounded = GroundedGame(build_game(scene, default_tasks(scene)))
    pruned = {a.command for a in grounded.pruned}
    kept = {a.command for a in grounded.actions} - pruned
    assert {"take remote from sofa", "take mug from sofa", "take book from sofa"} <= kept
    assert "take pen from sofa" in pruned  # under the goals' things: never needed
    assert "take remote" in pruned and "put remote on table" in pruned  # dropped, left there
    assert "take mug" in kept  # a goal's thing may be dropped and taken again


def test_q_learning_no_longer_refuses_and_reads_its_plan_off_the_stacks():
    # the refusal came from the optimal search make_plan runs first; the plan it prints is
    # one the stacks allow (Q-learning's own when it finds one, else the optimal search's)
    scene = parse_scene(BOOK_UNDER_REMOTE)
    plan = make_plan(scene, default_tasks(scene), planner="q-learning")
    game = build_game(scene, default_tasks(scene))
    assert carry_out(game, plan.commands) and carry_out(game, plan.shortest)
    assert plan.commands[0] == "take remote from sofa"
    assert plan.learning is not None and plan.learning.plan in (None, plan.commands)


def test_a_key_out_of_reach_is_still_impossible_for_both_planners():
    # the wardrobe with the key moved behind the door the key unlocks
    text = KEY_UNDER_SWEATER.replace("#@.W#.#", "#@..#W#").replace("#..T#X#", "#.XT#.#")
    scene = parse_scene(
        text.replace("support: table, room: hall", "support: wardrobe, room: storeroom")
    )
    game = build_game(scene, default_tasks(scene))
    assert shortest_plan(TextWorldModel(game)).plan is None
    assert optimal_plan(GroundedGame(game)).plan is None
    config = QLearningConfig(max_epochs=1, max_episodes=5)
    for planner in ("optimal", "q-learning"):
        with pytest.raises(ImpossibleTaskError, match="never unlocked"):
            make_plan(scene, default_tasks(scene), planner=planner, config=config)


# found by test_sound_pruning.py: briefly trained, Q-learning's greedy plan closed the open
# door on the way ('take book', 'close grey door', 'insert book into fridge'), which the
# grounded game the plan is checked on has no command for: make_plan refused a solvable task
CLOSES_A_DOOR = """
name: closes a door
map: |
  ########
  #BCE#..#
  #@..A..#
  ########
rooms:
  hall: [1, 2]
  living room: [5, 2]
objects:
  A: {name: grey door, kind: door, state: open, color: grey}
  B: {name: fridge, kind: container, state: open}
  C: {name: book, kind: movable, color: red}
  E: {name: red key, kind: key, color: red}
agent: {direction: east}
task:
  - {object: book, support: fridge, room: hall}
"""


def test_q_learnings_greedy_plan_closes_nothing():
    scene = parse_scene(CLOSES_A_DOOR)
    config = QLearningConfig(max_epochs=1, max_episodes=40, max_steps=100)
    plan = make_plan(scene, default_tasks(scene), planner="q-learning", config=config)
    assert not any(c.startswith("close ") for c in plan.commands)
    assert carry_out(build_game(scene, default_tasks(scene)), plan.commands)


# found by test_sound_pruning.py: the pruning's "a drop does as well" holds in the text game,
# which does not count the floor's cells, but three things set down fill this floor: the
# simulator's check of the plan refused it ("needed more than 8 repairs"); putting them in
# the open drawer before the book is as short and can be carried out
FLOOR_FILLS_UP = """
name: floor fills up
map: |
  ####
  #AB#
  #..#
  #@.#
  ####
rooms:
  hall: [1, 3]
objects:
  A: {name: sofa, kind: support, color: grey}
  B: {name: drawer, kind: container, state: open}
  book: {kind: movable, on: sofa, color: red}
  remote: {kind: movable, on: sofa, color: red}
  sweater: {kind: movable, on: sofa, color: red}
  mug: {kind: movable, on: sofa, color: red}
agent: {direction: east}
task:
  - {object: book, support: drawer, room: hall}
"""


def test_a_floor_that_fills_up_still_has_a_plan_of_the_same_length():
    scene = parse_scene(FLOOR_FILLS_UP)
    game = build_game(scene, default_tasks(scene))
    result = optimal_plan(GroundedGame(game))
    into_the_drawer = tuple(
        command
        for thing in ("mug", "sweater", "remote", "book")
        for command in (f"take {thing} from sofa", f"insert {thing} into drawer")
    )
    assert carry_out(game, into_the_drawer) and result.length == len(into_the_drawer)


def test_a_floor_that_fills_up_is_planned_and_carried_out():
    # the plan's check in the simulator turns the drop with no free cell left into an insert
    scene = parse_scene(FLOOR_FILLS_UP)
    for planner in ("optimal", "q-learning"):
        plan = make_plan(scene, default_tasks(scene), planner=planner)
        assert len(plan.commands) == 8 and plan.optimal


# found by test_sound_pruning.py: three objectives, five things stacked on the sofa; the
# simulator reaches the goal (verify's search: 53 actions), but the optimal plan drops the mug
# where no free cell is left and none of the plan check's repairs carries it out
NO_FREE_CELL_LEFT = """
name: no free cell left
map: |
  ###########
  #CE.#F.#..#
  #@..A..B..#
  ###########
rooms:
  hall: [1, 2]
  living room: [5, 2]
  study: [8, 2]
objects:
  A: {name: grey door, kind: door, state: locked, color: grey}
  B: {name: yellow door, kind: door, state: open, color: yellow}
  C: {name: sofa, kind: support, color: grey}
  E: {name: shelf, kind: support, color: grey}
  F: {name: wardrobe, kind: container, state: open}
  book: {kind: movable, on: sofa, color: red}
  grey key: {kind: key, on: sofa, color: grey}
  mug: {kind: movable, on: sofa, color: red}
  sweater: {kind: movable, on: sofa, color: red}
  remote: {kind: movable, on: sofa, color: red}
agent: {direction: east}
task:
  - {object: book, support: shelf, room: hall}
  - {object: mug, support: wardrobe, room: living room}
  - {object: sweater, support: shelf, room: hall}
"""


def test_the_text_game_plans_a_task_whose_floor_runs_out():
    scene = parse_scene(NO_FREE_CELL_LEFT)
    game = build_game(scene, default_tasks(scene))
    result = optimal_plan(GroundedGame(game))
    assert result.plan is not None and carry_out(game, result.plan)
    assert len(result.plan) == shortest_plan(TextWorldModel(game)).length


def test_a_task_whose_floor_runs_out_is_refused_with_the_reason():
    # the text game sets any number of things down in the hall; the robot has four floor
    # cells there, fewer where a thing leaves the sofa, the shelf and the door reachable: a
    # known limit, refused with the command, the cause and the fix rather than printed
    scene = parse_scene(NO_FREE_CELL_LEFT)
    with pytest.raises(CarryOutError) as refused:
        make_plan(scene, default_tasks(scene))
    message = str(refused.value)
    assert "command 6 'drop mug'" in message and "no free cell to drop it on" in message
    assert "too little free floor" in message and "Move what stands" not in message
