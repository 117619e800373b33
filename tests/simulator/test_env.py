"""The MiniGrid env of a scene: Gymnasium's checks, object behaviour, encodings, a solution."""

from __future__ import annotations

import pickle

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import taskdecomp  # noqa: F401  (registers the ids)
from taskdecomp.scene import load_scene
from taskdecomp.simulator import HomeActions as A
from taskdecomp.simulator import SceneEnv, make_env
from taskdecomp.simulator.objects import CONTAINER_TYPE, SUPPORT_TYPE

IDS = sorted(
    i
    for i in gym.registry
    if i.startswith("taskdecomp/")
    and i.count("-") == 1
    and i not in ("taskdecomp/Scene-v0", "taskdecomp/SceneReward-v0")
)
EAST, SOUTH, WEST, NORTH = range(4)


def face(env: SceneEnv, direction: int) -> None:
    while env.agent_dir != direction:
        env.step(A.right)


def run(env: SceneEnv, *steps):
    """Steps are actions or ('face', direction); returns the last step's result."""
    result = None
    for step in steps:
        if isinstance(step, tuple):
            face(env, step[1])
        else:
            result = env.step(step)
    return result


def test_the_bundled_ids_are_registered():
    assert IDS == ["taskdecomp/Easy-v0", "taskdecomp/Hard-v0", "taskdecomp/Medium-v0"]


@pytest.mark.parametrize("env_id", IDS)
def test_check_env(env_id):
    env = gym.make(env_id)
    check_env(env.unwrapped, skip_render_check=True)
    assert env.action_space.n == 6
    assert env.unwrapped.max_steps == 1000


@pytest.mark.parametrize("env_id", IDS)
def test_same_seed_same_rollout(env_id):
    first, second = gym.make(env_id), gym.make(env_id)
    obs_a, _ = first.reset(seed=7)
    obs_b, _ = second.reset(seed=7)
    actions = np.random.default_rng(0).integers(0, 6, size=300)
    for action in actions:
        assert np.array_equal(obs_a["image"], obs_b["image"])
        assert obs_a["direction"] == obs_b["direction"]
        obs_a, r_a, term_a, trunc_a, _ = first.step(action)
        obs_b, r_b, term_b, trunc_b, _ = second.step(action)
        assert (r_a, term_a, trunc_a) == (r_b, term_b, trunc_b)
        if term_a or trunc_a:
            obs_a, _ = first.reset()
            obs_b, _ = second.reset()


def test_random_direction_comes_from_np_random():
    env = make_env("medium")
    directions = {env.reset(seed=seed)[0]["direction"] for seed in range(20)}
    assert directions == {0, 1, 2, 3}


def test_pickled_env_continues_identically():
    env = gym.make("taskdecomp/Hard-v0")
    env.reset(seed=3)
    env.step(A.forward)
    clone = pickle.loads(pickle.dumps(env))
    for action in (A.left, A.forward, A.pickup, A.toggle):
        assert np.array_equal(env.step(action)[0]["image"], clone.step(action)[0]["image"])
    assert env.unwrapped.dfa_state() == clone.unwrapped.dfa_state()


def test_sync_vector_env():
    envs = gym.vector.SyncVectorEnv([lambda: gym.make("taskdecomp/Medium-v0") for _ in range(3)])
    obs, _ = envs.reset(seed=[1, 2, 3])
    assert obs["image"].shape == (3, 7, 7, 3)
    obs, rewards, *_ = envs.step(np.array([2, 0, 5]))
    assert rewards.shape == (3,)
    envs.close()


def test_scene_id_takes_a_users_file(tmp_path):
    text = load_scene("easy").source.read_text().replace("direction: random", "direction: west")
    path = tmp_path / "mine.yaml"
    path.write_text(text)
    env = gym.make("taskdecomp/Scene-v0", scene=str(path))
    obs, _ = env.reset(seed=0)
    assert obs["direction"] == WEST


def medium_at_fridge() -> SceneEnv:
    """Medium with the door opened and the agent in front of the fridge, facing it."""
    env = make_env("medium")
    env.reset(seed=0)
    run(env, ("face", SOUTH), A.forward, A.forward, ("face", EAST), A.forward, A.toggle)
    assert env.dfa_state().object("door").status == "open"
    run(env, A.forward, A.forward, ("face", NORTH), A.forward)
    assert env.agent_pos == (4, 2)
    return env


def test_fridge_opens_closes_and_gives_the_apple_only_when_open():
    env = medium_at_fridge()
    env.step(A.pickup)  # closed: nothing happens
    assert env.carrying is None
    env.step(A.toggle)
    assert env.dfa_state().object("fridge").status == "open"
    env.step(A.toggle)
    assert env.dfa_state().object("fridge").status == "closed"
    env.step(A.toggle)
    env.step(A.pickup)
    state = env.dfa_state()
    assert state.carrying == "apple"
    assert state.object("apple").carried and state.object("apple").holder is None
    assert state.object("apple").cell == (4, 2)
    env.step(A.forward)  # a fridge is never walkable
    assert env.agent_pos == (4, 2)
    env.step(A.drop)  # back inside
    assert env.dfa_state().object("apple").holder == "fridge"
    assert env.carrying is None


def test_fridge_and_table_encodings():
    env = medium_at_fridge()
    fridge, table = env.objects["fridge"], env.objects["table"]
    assert fridge.encode() == (CONTAINER_TYPE, 2, 1)  # blue, closed
    env.step(A.toggle)
    assert fridge.encode() == (CONTAINER_TYPE, 2, 2 + 0)  # open, a red item on top
    # the view straight ahead of the agent (row 5 of column 3 in MiniGrid's egocentric view)
    assert tuple(env.gen_obs()["image"][3, 5]) == (CONTAINER_TYPE, 2, 2)
    env.step(A.pickup)
    assert fridge.encode() == (CONTAINER_TYPE, 2, 0)  # open and empty
    assert table.encode() == (SUPPORT_TYPE, 3, 0)  # purple, empty
    table.items.append(env.carrying)
    assert table.encode() == (SUPPORT_TYPE, 3, 1 + 0)


def test_scripted_medium_solution_puts_the_apple_on_the_table():
    env = medium_at_fridge()
    run(env, A.toggle, A.pickup, ("face", SOUTH), A.forward, ("face", WEST), A.forward, A.forward)
    assert env.dfa_state().agent_room == "living room"
    _, reward, terminated, truncated, _ = run(env, ("face", SOUTH), A.drop)
    state = env.dfa_state()
    assert state.object("apple").holder == "table" and state.carrying is None
    assert terminated and not truncated
    assert reward == pytest.approx(1 - 0.9 * env.step_count / 1000)


def test_table_takes_back_what_is_put_on_it():
    env = make_env("easy")
    env.reset(seed=0)
    run(env, ("face", EAST), A.forward, A.pickup)
    assert env.carrying is not None and env.carrying.name == "apple"
    run(env, ("face", SOUTH), A.forward, ("face", WEST), A.forward)
    assert env.agent_pos == (1, 2)
    # table at (1, 3): face south from (1, 2)
    _, _, terminated, *_ = run(env, ("face", SOUTH), A.drop)
    assert terminated and env.dfa_state().object("apple").holder == "table"


def test_locked_door_opens_only_with_its_key():
    env = make_env("hard")
    env.reset(seed=0)
    # to (3, 4), facing the locked door at (4, 4)
    run(env, ("face", SOUTH), A.forward, A.forward, A.forward, ("face", EAST), A.forward, A.forward)
    assert env.agent_pos == (3, 4)
    env.step(A.toggle)
    env.step(A.forward)
    assert env.dfa_state().object("door").status == "locked" and env.agent_pos == (3, 4)
    # fetch the key at (3, 1) from (3, 2)
    run(env, ("face", NORTH), A.forward, A.forward, A.pickup)
    assert env.dfa_state().carrying == "key"
    run(env, ("face", SOUTH), A.forward, A.forward, ("face", EAST), A.toggle)
    assert env.dfa_state().object("door").status == "open"
    assert env.grid.get(4, 4).encode() == (4, 4, 0)  # stock door: yellow, open


def test_drop_on_the_floor_and_the_state_follows():
    env = make_env("hard")
    env.reset(seed=0)
    run(env, ("face", EAST), A.forward, A.pickup)
    assert env.dfa_state().object("key").carried
    run(env, ("face", SOUTH), A.drop)
    key = env.dfa_state().object("key")
    assert key.cell == (2, 2) and key.room == "living room" and not key.carried


def test_unknown_action_is_refused():
    env = make_env("easy")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="0..5"):
        env.step(6)


def test_render_shows_the_objects():
    env = make_env("medium", render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    tile = frame.shape[0] // 6
    fridge = frame[tile * 1 : tile * 2, tile * 4 : tile * 5]
    table = frame[tile * 4 : tile * 5, tile * 2 : tile * 3]
    assert (fridge[..., 2] > 200).mean() > 0.3  # mostly blue
    assert (table.reshape(-1, 3) == (112, 39, 195)).all(axis=1).mean() > 0.05  # purple
    assert "F" in env.pprint_grid() and "T" in env.pprint_grid()


@pytest.mark.parametrize("scene_name", ["easy", "medium", "hard"])
def test_distances_to_face_are_shortest_walks_through_open_doors(scene_name):
    from taskdecomp.simulator.navigation import distances_to_face, path_to_face

    scene = load_scene(scene_name)
    env = make_env(scene_name)
    env.reset(seed=0)
    grid = env.unwrapped
    for obj in scene.objects:
        if obj.holder is not None:
            continue
        field = distances_to_face(scene, obj.cell)
        for (x, y), distance in field.items():
            assert (x, y) not in scene.walls and (x, y) != obj.cell
            around = [field.get(c) for c in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1))]
            if distance == 0:
                assert abs(x - obj.cell[0]) + abs(y - obj.cell[1]) == 1
            else:  # breadth-first: one step closer from some neighbour, none two closer
                assert min(d for d in around if d is not None) == distance - 1
        # with every door open, MiniGrid's own shortest walk moves forward at least as often
        for door in scene.objects_of_kind("door"):
            grid.objects[door.name].is_open = True
        grid.agent_pos = scene.agent_cell
        actions = path_to_face(grid, obj.cell)
        if actions is not None and scene.agent_cell in field:
            forwards = sum(a == A.forward for a in actions)
            assert forwards >= field[scene.agent_cell]


def test_the_task_may_be_given_in_words():
    from taskdecomp.task import Task, TaskError

    env = gym.make("taskdecomp/Hard-v0", task="please put the key into the fridge")
    assert env.unwrapped.task == Task("key", "fridge", "kitchen", "in")
    obs, _ = env.reset(seed=0)
    assert obs["mission"] == "put the key in the fridge in the kitchen"
    both = gym.make(
        "taskdecomp/Hard-v0", task="put the key in the fridge and the apple on the table"
    )
    assert (
        both.unwrapped.task_spec.text == "F(in(key, fridge) & on(apple, table) & at(living room))"
    )
    with pytest.raises(TaskError, match="'tabel' \\(did you mean 'table'\\?\\)"):
        gym.make("taskdecomp/Hard-v0", task="put the key on the tabel")
