"""The reward wrapper on the real scene envs: rules, rewards, shield, resets, ids."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import taskdecomp  # noqa: F401  (registers the ids)
from taskdecomp.curriculum.plan_starts import PlanStarts
from taskdecomp.observations.plan import ObserveSubtask, ObserveTarget
from taskdecomp.planner import SubTask
from taskdecomp.reward import (
    ADDONS,
    NAVIGATION_WEIGHT,
    AddOn,
    IdlePenalty,
    KeepPaths,
    NavigationShaping,
    RewardError,
    SubTaskReward,
    apply_addons,
    core_of,
    make_reward_env,
    potential,
    subtask_reward,
    time_factor,
)
from taskdecomp.reward.navigation import target_cell
from taskdecomp.simulator import HomeActions as A
from taskdecomp.simulator import make_env
from taskdecomp.verify import SceneDFA, Solution, returns_of, solve

REWARD_IDS = sorted(i for i in gym.registry if i.startswith("taskdecomp/") and i.count("-") == 2)
EAST, SOUTH, WEST, NORTH = range(4)
EASY = (SubTask("take", "apple"), SubTask("put", "apple", "table"))


def wrapped(reward: str, shield: bool | None = None, scene: str = "easy", **kwargs):
    subtasks = EASY if scene == "easy" else None
    return make_reward_env(scene, reward=reward, shield=shield, subtasks=subtasks, **kwargs)


def face(env, direction):
    while env.unwrapped.agent_dir != direction:
        env.step(A.right)


def test_the_reward_ids_are_registered():
    assert len(REWARD_IDS) == 9 and "taskdecomp/Medium-Dense-v0" in REWARD_IDS


@pytest.mark.parametrize("env_id", REWARD_IDS)
def test_check_env_and_same_seed(env_id):
    env = gym.make(env_id)
    check_env(env.unwrapped, skip_render_check=True)
    first, second = gym.make(env_id), gym.make(env_id)
    obs_a, _ = first.reset(seed=5)
    obs_b, _ = second.reset(seed=5)
    for action in np.random.default_rng(1).integers(0, 6, size=200):
        a, b = first.step(action), second.step(action)
        assert np.array_equal(a[0]["image"], b[0]["image"]) and a[1:4] == b[1:4]
        assert a[4]["subtask_index"] == b[4]["subtask_index"]
        if a[2] or a[3]:
            first.reset(), second.reset()


@pytest.mark.filterwarnings("ignore:.*is different from the unwrapped version")
def test_check_env_on_the_wrapper_itself():
    check_env(wrapped("dense", observe_subtask=True), skip_render_check=True)


def test_algorithm_1_rewards_by_hand():
    assert [subtask_reward(t, 4) for t in (1, 2, 3, 4)] == [2.5, 10 / 3, 5.0, 100.0]
    assert time_factor(0, 1000) == 1.0 and time_factor(1000, 1000) == pytest.approx(0.1)
    assert potential(0, 4) == 0 and potential(2, 4) == pytest.approx(2.5 + 10 / 3)
    assert potential(4, 4) == potential(3, 4)  # the last sub-task's 100 is the goal reward


def solve_easy(env):
    """East to the apple, take it, round to the table, put it. Returns (step_count, reward,
    terminated, info) of each step."""
    env.reset(seed=0)
    results = []

    def act(*actions):
        for action in actions:
            _, reward, terminated, _, info = env.step(action)
            results.append((env.unwrapped.step_count, reward, terminated, info))

    face(env, EAST)
    act(A.forward, A.pickup)
    face(env, SOUTH)
    act(A.forward)
    face(env, WEST)
    act(A.forward)
    face(env, SOUTH)
    act(A.drop)
    return results


def test_dense_pays_each_sub_task_in_order_and_100_at_the_goal():
    results = solve_easy(wrapped("dense"))
    (_, first, *_), (taken_at, take, _, info), *middle, (put_at, put, done, last) = results
    assert first == 0 and all(r == 0 for _, r, *_ in middle)
    assert take == pytest.approx(5.0 * time_factor(taken_at, 1000))  # 10 / (2 - 1 + 1)
    assert info["subtask"] == "put apple on table" and info["subtasks_done"] == 1
    assert put == pytest.approx(100 * time_factor(put_at, 1000))
    assert done and last["success"] and last["subtasks_done"] == 2


def test_sparse_pays_nothing_before_the_goal():
    env = wrapped("sparse")
    results = solve_easy(env)
    assert all(reward == 0 for _, reward, *_ in results[:-1])
    put_at, put, done, _ = results[-1]
    assert done and put == pytest.approx(100 * time_factor(put_at, 1000))
    assert env.shield is False


def test_shield_blocks_out_of_order_manipulation():
    env = wrapped("dense", scene="medium")
    env.reset(seed=0)
    base = env.unwrapped
    # walk to the door's west cell (2, 3) facing east: open door is the first sub-task, but
    # first try a toggle elsewhere and a pickup and drop that complete nothing
    face(env, SOUTH)
    env.step(A.forward)
    env.step(A.forward)
    face(env, EAST)
    env.step(A.forward)
    assert tuple(base.agent_pos) == (2, 3)
    face(env, SOUTH)  # the table at (2, 4)
    before = base.dfa_state()
    for action in (A.pickup, A.drop, A.toggle):
        env.step(action)
        assert base.dfa_state() == before
    face(env, EAST)
    _, reward, _, _, info = env.step(A.toggle)
    assert base.dfa_state().object("door").status == "open"
    assert info["subtask_index"] == 1 and reward > 0
    env.step(A.toggle)  # closing the door now is out of order: blocked
    assert base.dfa_state().object("door").status == "open"


@pytest.mark.parametrize("scene", ["medium", "hard"])
def test_a_blocked_step_returns_the_observation_of_the_kept_state(scene):
    env = wrapped("dense", scene=scene)
    env.reset(seed=2)
    before = env.unwrapped.step_count
    for number, action in enumerate(np.random.default_rng(2).integers(0, 6, size=800), 1):
        obs, _, terminated, truncated, _ = env.step(action)
        assert np.array_equal(obs["image"], env.unwrapped.gen_obs()["image"])
        assert env.unwrapped.step_count == before + number  # a blocked step still counts
        if terminated or truncated:
            break


def test_without_shield_it_acts_as_stock_minigrid():
    shielded = wrapped("dense", shield=False, scene="medium")
    bare = make_env("medium")
    shielded.reset(seed=3)
    bare.reset(seed=3)
    for action in np.random.default_rng(7).integers(0, 6, size=400):
        obs_a, *_ = shielded.step(action)
        obs_b, *_ = bare.step(action)
        assert np.array_equal(obs_a["image"], obs_b["image"])
        assert shielded.unwrapped.dfa_state() == bare.dfa_state()


def test_shield_undoes_a_pickup_from_the_floor_and_a_drop():
    env = wrapped("dense", scene="hard")  # sub-tasks: take key, open door, ...
    env.reset(seed=0)
    face(env, EAST)
    env.step(A.forward)
    env.step(A.pickup)  # take key: the current sub-task
    assert env.unwrapped.carrying is not None
    face(env, SOUTH)
    env.step(A.drop)  # out of order: blocked, the key stays in hand
    state = env.unwrapped.dfa_state()
    assert state.carrying == "key" and state.object("key").carried


def test_progress_restarts_after_a_truncated_episode():
    env = wrapped("dense", max_steps=5)
    env.reset(seed=0)
    face(env, EAST)
    env.step(A.forward)
    _, _, _, _, info = env.step(A.pickup)
    assert info["subtasks_done"] == 1
    truncated = False
    while not truncated:
        *_, truncated, info = env.step(A.left)
    _, info = env.reset(seed=0)
    assert info["subtasks_done"] == 0 and info["subtask"] == "take apple"


def test_observe_subtask_adds_the_index():
    env = wrapped("dense", observe_subtask=True)
    obs, _ = env.reset(seed=0)
    assert obs["subtask"] == 0 and env.observation_space["subtask"].n == 3
    face(env, EAST)
    env.step(A.forward)
    obs, *_ = env.step(A.pickup)
    assert obs["subtask"] == 1


@pytest.mark.filterwarnings("ignore:.*is different from the unwrapped version")
def test_observe_target_points_at_the_current_target_in_the_agents_frame():
    env = wrapped("dense", observe_target=True)
    check_env(env, skip_render_check=True)
    obs, _ = env.reset(seed=0)
    scene_env = core_of(env).scene_env
    size = max(scene_env.width, scene_env.height)
    apple = tuple(int(v) for v in scene_env.objects["apple"].cur_pos)
    x, y = (int(v) for v in scene_env.agent_pos)
    face(env, EAST)  # facing east: ahead is +x, to the right +y (MiniGrid's y grows down)
    obs, *_ = env.step(A.right)
    obs, *_ = env.step(A.left)
    assert np.allclose(obs["target"], [(apple[0] - x) / size, (apple[1] - y) / size, 1.0])
    obs, *_ = env.step(A.right)  # facing south: ahead +y, right -x
    assert np.allclose(obs["target"], [(apple[1] - y) / size, -(apple[0] - x) / size, 1.0])
    face(env, EAST)
    env.step(A.forward)
    obs, *_ = env.step(A.pickup)  # the apple in hand: the next target is the table
    table = tuple(int(v) for v in scene_env.objects["table"].cur_pos)
    x, y = (int(v) for v in scene_env.agent_pos)
    assert obs["target"][2] == 1.0 and np.allclose(
        obs["target"][:2], [(table[0] - x) / size, (table[1] - y) / size]
    )


def discounted_shaping(env, gamma: float, seed: int, steps: int):
    """Random actions until the episode ends or ``steps`` pass: the discounted sum of
    ``info["shaping"]``, gamma^T, whether it terminated, and the last info."""
    rng = np.random.default_rng(seed)
    total, discount, terminated, info = 0.0, 1.0, False, {}
    for _ in range(steps):
        _, _, terminated, truncated, info = env.step(rng.integers(0, 6))
        total += discount * info["shaping"]
        discount *= gamma
        if terminated or truncated:
            break
    return total, discount, terminated, info


def test_potential_shaping_sums_to_discounted_potential_differences():
    gamma = 0.9
    for seed in range(5):
        env = wrapped("potential", gamma=gamma, scene="medium", shield=True)
        env.reset(seed=seed)
        total, discount, terminated, info = discounted_shaping(env, gamma, seed, 600)
        final = 0.0 if terminated else potential(info["subtasks_done"], info["subtasks_total"])
        # sum_t gamma^t (gamma Phi(s_t+1) - Phi(s_t)) = gamma^T Phi(s_T) - Phi(s_0), Phi(s_0) = 0
        assert total == pytest.approx(discount * final)


def test_navigation_shaping_telescopes_and_points_the_way():
    gamma = 0.95
    for seed in range(4):
        env = wrapped("dense", gamma=gamma, scene="hard", navigation=True)
        env.reset(seed=seed)
        start = env.potential()
        assert -NAVIGATION_WEIGHT <= start < 0  # the first target is out of reach
        total, discount, terminated, _ = discounted_shaping(env, gamma, seed, 400)
        final = 0.0 if terminated else env.potential()
        assert total == pytest.approx(discount * final - start)


def test_navigation_shaping_rewards_walking_toward_the_target():
    env = wrapped("dense", scene="medium", navigation=True, gamma=1.0)
    env.reset(seed=0)
    face(env, SOUTH)  # from (1, 1) towards the door at (3, 3), the first sub-task's target
    _, reward, *_ = env.step(A.forward)
    assert reward > 0 and env.potential() > -NAVIGATION_WEIGHT
    face(env, NORTH)
    _, reward, *_ = env.step(A.forward)
    assert reward < 0
    _, reward, *_ = env.step(A.left)  # turning does not change the distance
    assert reward == 0.0
    plain = wrapped("dense", scene="medium")
    plain.reset(seed=0)
    assert "shaping" not in plain.step(A.forward)[4] and plain is core_of(plain)


def test_navigation_targets_follow_the_object_to_take():
    env = wrapped("dense", scene="hard", navigation=True)
    env.reset(seed=0)
    scene_env = env.unwrapped
    key = next(sub for sub in env.get_wrapper_attr("subtasks") if sub.verb == "take")
    assert target_cell(scene_env, key) == tuple(scene_env.objects[key.object].cur_pos)
    # the key moved (as a drop puts it down): the target moves with it
    world = scene_env.objects[key.object]
    old = tuple(world.cur_pos)
    scene_env.grid.set(*old, None)
    scene_env.put_obj(world, old[0], old[1] + 1)
    assert target_cell(scene_env, key) == (old[0], old[1] + 1)


def test_the_optimum_replayed_through_the_wrapper_earns_its_return():
    env = make_reward_env("medium", reward="dense")
    scene, task = env.unwrapped.scene, env.unwrapped.task
    dfa = SceneDFA(scene, task)
    for start in dfa.start_states():
        solution = solve(dfa, start, env.subtasks)
        assert isinstance(solution, Solution)
        env.reset(seed=0)
        env.unwrapped.agent_dir = start.direction
        total = 0.0
        for action in solution.actions:
            _, reward, terminated, *_ = env.step(action)
            total += reward
        assert terminated
        expected = returns_of(solution.completions, 4, solution.length, 1000)["dense"]
        assert total == pytest.approx(expected)


@pytest.mark.parametrize("scene", ["medium", "hard"])
@pytest.mark.parametrize("shield", [True, False])
def test_idle_is_a_step_that_changes_nothing_and_costs_the_penalty(scene, shield):
    plain = wrapped("dense", shield=shield, scene=scene, navigation=True)
    penalised = wrapped("dense", shield=shield, scene=scene, navigation=True, idle_penalty=0.5)
    assert "idle" not in plain.reset(seed=4)[1]  # looked for only when it costs
    penalised.reset(seed=4)
    kinds = set()
    for action in np.random.default_rng(4).integers(0, 6, size=600):
        before = (penalised.unwrapped.dfa_state(), int(penalised.unwrapped.agent_dir))
        _, reward, terminated, truncated, _ = plain.step(action)
        _, penalised_reward, *_, info = penalised.step(action)
        after = (penalised.unwrapped.dfa_state(), int(penalised.unwrapped.agent_dir))
        assert plain.unwrapped.dfa_state() == after[0]  # the penalty changes no dynamics
        assert info["idle"] == (before == after)
        assert penalised_reward == pytest.approx(reward - 0.5 * info["idle"])
        kinds.add((int(action), info["idle"]))
        if terminated or truncated:
            break
    # walls were bumped, manipulations wasted, and both happened to take effect too
    assert {(A.forward, True), (A.forward, False), (A.pickup, True), (A.toggle, True)} <= kinds


def test_the_optimum_takes_no_idle_step():
    env = make_reward_env("hard", reward="dense", idle_penalty=1.0)
    dfa = SceneDFA(env.unwrapped.scene, env.unwrapped.task)
    start = next(iter(dfa.start_states()))
    solution = solve(dfa, start, env.get_wrapper_attr("subtasks"))
    env.reset(seed=0)
    env.unwrapped.agent_dir = start.direction
    idle = [env.step(action)[4]["idle"] for action in solution.actions]
    assert not any(idle) and len(idle) == solution.length


def test_bad_arguments_are_refused():
    with pytest.raises(RewardError, match="choose one of: sparse, dense, potential"):
        wrapped("shaped")
    with pytest.raises(RewardError, match="'sofa' is not an object of"):
        SubTaskReward(make_env("easy"), [SubTask("put", "apple", "sofa")])
    with pytest.raises(RewardError, match="empty"):
        SubTaskReward(make_env("easy"), [])
    with pytest.raises(RewardError, match="idle_penalty must be at least 0"):
        wrapped("dense", idle_penalty=-1)
    with pytest.raises(RewardError, match="navigation must be true or false, got 'no'"):
        wrapped("dense", navigation="no")
    with pytest.raises(RewardError, match="unknown reward add-on"):
        apply_addons(wrapped("dense"), {"curiosity": 1})
    with pytest.raises(RewardError, match="wraps a taskdecomp SceneEnv"):
        SubTaskReward(gym.make("MiniGrid-Empty-5x5-v0"), list(EASY))


def test_add_ons_stack_by_kind_over_one_core_and_each_can_be_asked_for_alone():
    env = wrapped("dense", scene="medium", navigation=True, idle_penalty=0.1, observe_subtask=True,
                  keep_paths=True)  # fmt: skip
    stack, inner = [], env
    while not isinstance(inner, SubTaskReward):
        stack.append(type(inner))
        inner = inner.env
    # outermost first: the observation, the shaping terms as registered (the research
    # variant's after the preset's), the shield's rule innermost
    assert stack == [ObserveSubtask, IdlePenalty, NavigationShaping, KeepPaths]
    assert core_of(env) is inner
    assert [name for name, a in ADDONS.items() if not a.research] == [
        "keep_paths", "navigation", "observe_subtask", "observe_kind", "observe_route",
        "route_drops",
        "observe_identity",
    ]  # fmt: skip
    assert [name for name, a in ADDONS.items() if a.research] == [
        "idle_penalty", "observe_target", "plan_starts",
    ]  # fmt: skip
    assert isinstance(wrapped("dense", scene="medium", observe_target=True), ObserveTarget)
    assert isinstance(wrapped("dense", scene="medium", idle_penalty=0.1), IdlePenalty)
    assert isinstance(wrapped("dense", scene="medium", navigation=False), SubTaskReward)


def test_gym_make_records_the_add_ons_in_the_env_spec():
    env = gym.make("taskdecomp/Medium-Dense-v0", navigation=True, idle_penalty=0.2)
    assert env.spec.kwargs["navigation"] is True and env.spec.kwargs["idle_penalty"] == 0.2
    assert env.get_wrapper_attr("penalty") == 0.2


def test_a_registered_add_on_is_applied_by_name(monkeypatch):
    class Doubled(gym.RewardWrapper):
        def reward(self, reward):
            return 2 * reward

    addon = AddOn("doubled", False, lambda n, v: v, lambda v: "-x2", lambda e, v: Doubled(e),
                  "shaping")  # fmt: skip
    monkeypatch.setitem(ADDONS, "doubled", addon)
    env = wrapped("dense", scene="medium", doubled=True)
    assert isinstance(env, Doubled) and isinstance(env.env, SubTaskReward)


@pytest.mark.parametrize("scene", ["medium", "hard"])
def test_plan_starts_begin_an_episode_with_the_first_sub_tasks_done(scene):
    env = wrapped("dense", scene=scene, plan_starts=1.0)
    core = core_of(env)
    starts = set()
    for seed in range(12):
        obs, info = env.reset(seed=seed)
        k = info["plan_start"]
        assert 1 <= k < len(core.subtasks) and core.done == k
        assert core.scene_env.step_count == 0  # the clock starts now
        starts.add(k)
        *_, info = env.step(A.left)
        assert info["plan_start"] == k
    assert len(starts) > 1  # drawn, not fixed
    again = wrapped("dense", scene=scene, plan_starts=1.0)
    assert [again.reset(seed=s)[1]["plan_start"] for s in range(6)] == [
        env.reset(seed=s)[1]["plan_start"] for s in range(6)
    ]
    off = wrapped("dense", scene=scene, plan_starts=0.5)
    assert {off.reset(seed=s)[1]["plan_start"] for s in range(20)} >= {0}
    assert not isinstance(wrapped("dense", scene=scene), PlanStarts)


def test_an_episode_started_along_the_plan_still_ends_at_the_goal():
    from taskdecomp.problem import resolve
    from taskdecomp.train.config import TrainConfig
    from taskdecomp.verify import SceneDFA, solve

    env = wrapped("dense", scene="medium", plan_starts=1.0)
    core = core_of(env)
    _, info = env.reset(seed=3)
    scene_env = core.scene_env
    dfa = SceneDFA(scene_env.scene, scene_env.task)
    rest = core.subtasks[core.done :]
    solution = solve(dfa, dfa.from_env(scene_env), rest)
    assert resolve(TrainConfig(preset="paper", scene="medium")).subtasks[core.done :] == rest
    for action in solution.actions:
        _, reward, terminated, *_ = env.step(action)
    assert terminated and reward > 90  # the goal's 100, times the time factor from 0
