"""Tasks with time end to end: the product planner, the env's automaton and constraint
shield, and verify's product search, on the bundled scenes."""

from __future__ import annotations

import pytest

from taskdecomp.abstraction.game import build_game
from taskdecomp.ltl import make_spec, spec_of_tasks
from taskdecomp.planner.plan import make_plan
from taskdecomp.planner.search import ImpossibleTaskError
from taskdecomp.planner.temporal import product_plan
from taskdecomp.reward.wrapper import SubTaskReward
from taskdecomp.scene import load_scene
from taskdecomp.simulator.env import HomeActions, SceneEnv
from taskdecomp.task import default_task
from taskdecomp.verify import SceneDFA, Solution, solve
from taskdecomp.verify.search import returns_of

ORDERED = "F(on(key, table) & F(on(apple, table) & at(living room)))"
KEEP_DOOR_OPEN = "F(on(apple, table) & at(living room)) & G(open(door) -> G open(door))"


@pytest.mark.parametrize("name", ["easy", "medium", "hard"])
def test_the_final_state_spec_plans_as_the_task_and_the_product_agrees(name):
    scene = load_scene(name)
    task = default_task(scene)
    spec = spec_of_tasks(scene, [task])
    plain = make_plan(scene, [task])
    through_spec = make_plan(scene, [], spec=spec)
    assert through_spec.commands == plain.commands
    assert through_spec.subtasks == plain.subtasks
    # the product search, forced, finds a plan of the same length (A* on another graph)
    forced = product_plan(build_game(scene, [task]), spec)
    assert forced.length == len(plain.commands)


def test_the_order_changes_the_plan():
    scene = load_scene("hard")
    plain = make_plan(scene, [default_task(scene)])
    assert "drop key" in plain.commands
    ordered = make_plan(scene, [], spec=make_spec(scene, ORDERED))
    assert "drop key" not in ordered.commands
    keys, apples = (
        ordered.commands.index("put key on table"),
        ordered.commands.index("put apple on table"),
    )
    assert keys < apples and len(ordered.commands) == len(plain.commands)


def test_an_unsatisfiable_spec_is_refused_before_training_with_the_reason():
    scene = load_scene("medium")
    spec = make_spec(scene, "F(on(apple, table) & at(living room)) & G !open(fridge)")
    with pytest.raises(ImpossibleTaskError, match="no sequence of commands satisfies"):
        make_plan(scene, [], spec=spec)


def test_a_spec_that_needs_a_close_gets_a_close_subtask():
    scene = load_scene("medium")
    plan = make_plan(scene, [], spec=make_spec(scene, "F(on(apple, table) & closed(fridge))"))
    assert "close fridge" in [s.text for s in plan.subtasks]


def _play(env, actions):
    total, info = 0.0, {}
    for action in actions:
        _, reward, terminated, _, info = env.step(action)
        total += reward
        if terminated:
            break
    return total, info


@pytest.mark.parametrize(("name", "text"), [("hard", ORDERED), ("medium", KEEP_DOOR_OPEN)])
def test_verify_solution_earns_its_returns_in_the_env(name, text):
    scene = load_scene(name)
    spec = make_spec(scene, text)
    plan = make_plan(scene, [], spec=spec)
    dfa = SceneDFA(scene, spec.objectives[-1], spec)
    start = dfa.start_states()[0]
    ours = solve(dfa, start, plan.subtasks)
    alone = solve(dfa, start, None)
    assert isinstance(ours, Solution) and isinstance(alone, Solution)
    assert alone.length <= ours.length
    for shield in (True, False):
        env = SubTaskReward(SceneEnv(scene, spec=spec), plan.subtasks, "dense", shield=shield)
        env.reset(seed=0)
        env.unwrapped.agent_dir = start.direction
        total, info = _play(env, ours.actions)
        assert info["success"]
        expected = returns_of(ours.completions, len(plan.subtasks), ours.length, 1000)["dense"]
        assert total == pytest.approx(expected)


def _closing_the_door(env: SceneEnv) -> list[HomeActions]:
    """Open the medium scene's door (facing it from the start cell's row) and close it."""
    env.agent_pos, env.agent_dir = (2, 3), 0  # west of the door, facing east
    return [HomeActions.toggle, HomeActions.toggle]


def test_a_violation_ends_the_episode_without_the_shield_and_is_blocked_with_it():
    scene = load_scene("medium")
    spec = make_spec(scene, KEEP_DOOR_OPEN)
    subtasks = make_plan(scene, [], spec=spec).subtasks
    bare = SceneEnv(scene, spec=spec)
    bare.reset(seed=0)
    actions = _closing_the_door(bare)
    _, reward, terminated, _, _ = bare.step(actions[0])
    assert not terminated and bare.object_view("door").status == "open"
    _, reward, terminated, _, _ = bare.step(actions[1])
    assert terminated and reward == 0.0 and bare.violated() and not bare.goal_reached()
    # with the shield: the sub-task 'open door' is done, and closing it again is undone
    env = SubTaskReward(SceneEnv(scene, spec=spec), subtasks, "dense", shield=True)
    env.reset(seed=0)
    _closing_the_door(env.unwrapped)
    env.step(HomeActions.toggle)
    _, _, terminated, _, info = env.step(HomeActions.toggle)
    assert not terminated and info["subtasks_done"] == 1
    assert env.unwrapped.object_view("door").status == "open"


def test_the_constraint_shield_blocks_a_move_into_a_forbidden_room():
    scene = load_scene("medium")
    spec = make_spec(scene, "F(open(door) & F closed(door)) & G !at(kitchen)")
    plan = make_plan(scene, [], spec=spec)
    assert [s.text for s in plan.subtasks] == ["open door", "close door"]
    moves = [HomeActions.toggle, HomeActions.forward, HomeActions.forward]
    for shield in (True, False):
        env = SubTaskReward(SceneEnv(scene, spec=spec), plan.subtasks, "dense", shield=shield)
        env.reset(seed=0)
        _closing_the_door(env.unwrapped)
        results = [env.step(action) for action in moves]
        inner = env.unwrapped
        if shield:  # the second forward would enter the kitchen: undone, the episode goes on
            assert tuple(inner.agent_pos) == (3, 3) and not inner.violated()
            assert not any(r[2] for r in results)
        else:
            assert tuple(inner.agent_pos) == (4, 3) and inner.violated()
            assert results[-1][2] and results[-1][1] == 0.0


def test_an_env_with_a_spec_pickles_and_goes_on_identically():
    import pickle

    env = SceneEnv(load_scene("hard"), spec=ORDERED)
    env.reset(seed=3)
    copy = pickle.loads(pickle.dumps(env))
    for action in [2, 2, 1, 2, 3, 0, 2]:
        assert env.step(action)[1:4] == copy.step(action)[1:4]
    assert copy.spec_state == env.spec_state and copy._letter() == env._letter()


@pytest.mark.parametrize("name", ["easy", "medium", "hard"])
def test_the_final_state_spec_pays_what_the_task_pays(name):
    import numpy as np

    scene = load_scene(name)
    task = default_task(scene)
    spec = spec_of_tasks(scene, [task])
    subtasks = make_plan(scene, [task]).subtasks
    rng = np.random.default_rng(1)
    for reward in ("dense", "sparse"):
        for episode in range(4):
            plain = SubTaskReward(SceneEnv(scene, task, max_steps=300), subtasks, reward)
            timed = SubTaskReward(SceneEnv(scene, spec=spec, max_steps=300), subtasks, reward)
            plain.reset(seed=episode)
            timed.reset(seed=episode)
            for action in rng.integers(0, 6, size=300):
                a, b = plain.step(action), timed.step(action)
                assert a[1:4] == b[1:4]
                if a[2] or a[3]:
                    break


@pytest.mark.parametrize(
    "text",
    ["F(in(pear, fridge) & on(apple, table) & at(living room))",
     "F(on(apple, table) & in(pear, fridge) & at(kitchen))"],
)  # fmt: skip
def test_the_goal_alone_of_several_objectives_is_the_breadth_first_optimum(text):
    from pathlib import Path

    from taskdecomp.verify.search import _breadth_first

    scene = load_scene(Path(__file__).parents[1] / "data" / "medium_with_pear.yaml")
    spec = make_spec(scene, text)
    assert spec.reach is not None and len(spec.reach) == 2
    dfa = SceneDFA(scene, spec.objectives[-1], spec)
    for start in dfa.start_states():
        found = solve(dfa, start, None)
        plain = _breadth_first(dfa, start, None, 3_000_000)
        assert isinstance(found, Solution) and isinstance(plain, Solution)
        assert found.length == plain.length
        assert found.states_explored < plain.states_explored  # the bound prunes


def test_a_plan_takes_from_the_top_of_a_holder_as_minigrid_does():
    from pathlib import Path

    scene = load_scene(Path(__file__).parents[1] / "data" / "medium_with_pear.yaml")
    spec = make_spec(scene, "F(in(pear, fridge) & on(apple, table) & at(living room))")
    plan = make_plan(scene, [], spec=spec)
    # the pear cannot go into the fridge before the apple comes out: it would lie on top
    assert plan.commands.index("take apple from fridge") < plan.commands.index(
        "insert pear into fridge"
    )
    dfa = SceneDFA(scene, spec.objectives[-1], spec)
    assert isinstance(solve(dfa, dfa.start_states()[0], plan.subtasks), Solution)
