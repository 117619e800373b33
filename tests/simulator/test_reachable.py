"""Which cells count as reachable, caller by caller: the rule for doors and for things on the
floor that each of the route observation, the walk to a target, the keep-paths shield and
the navigation potential relies on."""

from __future__ import annotations

import pytest

from taskdecomp.planner import SubTask
from taskdecomp.reward import core_of, make_reward_env
from taskdecomp.simulator import HomeActions as A
from taskdecomp.simulator.navigation import actions_to_face, distances_to_face, path_to_face
from two_rooms import DOOR, PEAR, SHELF, two_rooms

EAST, SOUTH = 0, 1
STATES = ["open", "closed", "locked"]
TAKE_APPLE = (SubTask("take", "apple"), SubTask("put", "apple", "table"))
KEY_FIRST = (SubTask("take", "key"), SubTask("drop", "key"), *TAKE_APPLE)


def _scene(state: str):
    """The house of tests/two_rooms.py, the agent facing the table, a pear on the kitchen's
    floor at (8, 3)."""
    return two_rooms(state, pear=True, facing="south")


def _env(state: str, subtasks, **addons):
    env = make_reward_env(_scene(state), reward="dense", subtasks=subtasks, **addons)
    obs, _ = env.reset(seed=0)
    return env, obs


@pytest.mark.parametrize("state", STATES)
def test_the_walk_to_a_target_crosses_open_doors_only_and_no_thing(state):
    env, _ = _env(state, TAKE_APPLE)
    scene_env = core_of(env).scene_env
    path = path_to_face(scene_env, SHELF)
    assert (path is not None) == (state == "open")
    # into the pear's cell: it stands in the way whatever the door
    scene_env.objects["door"].is_open = True
    assert path_to_face(scene_env, PEAR, into=True) is None
    assert path_to_face(scene_env, (7, 3), into=True) is not None


@pytest.mark.parametrize("state", STATES)
def test_the_route_leads_through_open_doors_only(state):
    env, obs = _env(state, TAKE_APPLE, observe_route=True)
    # behind a closed or a locked door the shelf is out of reach: no move shown
    assert obs["route"][:4].any() == (state == "open")
    scene_env = core_of(env).scene_env
    scene_env.objects["door"].is_open = True
    obs, *_ = env.step(A.toggle)  # facing the table: nothing opens, the route is redrawn
    assert obs["route"][:4].any()


@pytest.mark.parametrize("state", STATES)
def test_keep_paths_counts_a_door_of_any_state_as_a_way(state):
    env, _ = _env(state, KEY_FIRST, keep_paths=True)
    scene_env = core_of(env).scene_env
    assert env.step(A.pickup)[4]["subtasks_done"] == 1  # the key, from the table below
    scene_env.agent_pos, scene_env.agent_dir = (5, 1), SOUTH  # ahead: (5, 2), before the door
    *_, info = env.step(A.drop)
    assert scene_env.carrying is not None and info["subtasks_done"] == 1  # blocked


@pytest.mark.parametrize("state", STATES)
def test_the_navigation_fields_cross_doors_of_any_state_and_pass_over_things(state):
    scene = _scene(state)
    field = distances_to_face(scene, SHELF)
    assert field == distances_to_face(_scene("open"), SHELF)  # the door's state never counts
    assert DOOR in field and PEAR in field and scene.agent_cell in field
    assert (2, 2) not in field and SHELF not in field  # the table and the target block
    assert field[(9, 3)] == field[(10, 2)] == 0
    assert field[scene.agent_cell] == 9  # (2, 1) to (10, 2) or (9, 3), through the door
    poses = actions_to_face(scene, SHELF)
    assert poses == actions_to_face(_scene("open"), SHELF)
    assert poses[(PEAR, EAST)] == 1 and poses[(PEAR, SOUTH)] == 2  # a turn, on to (9, 3)
