"""verify: the DFA model against the real env, the checks on good and broken scenes."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from taskdecomp.abstraction.game import build_game
from taskdecomp.cli import main
from taskdecomp.planner import SubTask, make_plan
from taskdecomp.planner.grounded import GroundedGame, optimal_plan
from taskdecomp.planner.search import ImpossibleTaskError
from taskdecomp.planner.subtasks import merge
from taskdecomp.scene import load_scene, parse_scene
from taskdecomp.scene.structure import StructureError, require_structure
from taskdecomp.simulator import make_env
from taskdecomp.task import default_task, make_task
from taskdecomp.verify import SceneDFA, Solution, solve, verify

SCENES = ["easy", "medium", "hard"]
DATA = Path(__file__).parents[1] / "data"


@pytest.mark.parametrize("name", SCENES)
def test_the_dfa_model_agrees_with_the_env_step_by_step(name):
    scene = load_scene(name)
    for seed in range(3):
        env = make_env(scene)
        env.reset(seed=seed)
        dfa = SceneDFA(scene, env.task)
        state = dfa.from_env(env)
        # biased to manipulation so that doors, the fridge and carrying all change
        actions = np.random.default_rng(seed).choice(6, size=1500, p=[0.2, 0.2, 0.3, 0.1, 0.1, 0.1])
        for action in actions:
            _, _, terminated, _, _ = env.step(action)
            state = dfa.step(state, int(action))
            assert state == dfa.from_env(env)
            assert dfa.is_goal(state) == env.goal_reached()
            if terminated:
                break


def report_of(name: str):
    scene = load_scene(name)
    plan = make_plan(scene, [default_task(scene)])
    return verify(scene, default_task(scene), plan.subtasks, plan.commands)


@pytest.mark.parametrize("name", SCENES)
def test_verify_passes_on_the_bundled_scenes(name):
    report = report_of(name)
    assert report.passed, [c.line() for c in report.checks if not c.passed]
    assert len(report.optimum) == 4  # a random start direction: every one is checked


def test_the_medium_optimum_is_19_to_21_and_reproducible():
    first, second = report_of("medium"), report_of("medium")
    lengths = {d: ours.length for d, (ours, _) in first.optimum.items()}
    assert sorted(lengths.values()) == [19, 20, 20, 21]
    assert first.to_dict() == second.to_dict()
    # the decomposition costs medium nothing: the goal alone needs as many actions
    assert all(ours.length == free.length for ours, free in first.optimum.values())


def test_hard_shows_the_cost_of_the_decomposition():
    # Q-learning's plan (Table A1, the paper's) puts the key on the table where dropping it
    # on the floor would do: its sub-tasks cost 4 actions from every start (33-35 against
    # the goal alone's 29-31); the optimal planner drops the key and costs nothing
    scene = load_scene("hard")
    plan = make_plan(scene, [default_task(scene)], planner="q-learning")
    report = verify(scene, default_task(scene), plan.subtasks, plan.commands)
    ours = sorted(o.length for o, _ in report.optimum.values())
    free = sorted(f.length for _, f in report.optimum.values())
    assert (ours[0], ours[-1], free[0], free[-1]) == (33, 35, 29, 31)
    for ours_solution, free_solution in report.optimum.values():
        assert free_solution.length < ours_solution.length
    optimal = report_of("hard")
    assert all(o.length == f.length for o, f in optimal.optimum.values())


def test_the_returns_follow_algorithm_1():
    report = report_of("medium")
    ours, _ = report.optimum["south"]
    returns = report.returns(ours)
    k = ours.completions
    factor = [1 - 0.9 * step / 1000 for step in k]
    dense = 2.5 * factor[0] + 10 / 3 * factor[1] + 5 * factor[2] + 100 * factor[3]
    assert returns["dense"] == pytest.approx(dense)
    assert returns["sparse"] == pytest.approx(100 * (1 - 0.9 * ours.length / 1000))


def test_seed_code_fault_hard_without_putting_the_key_down_is_caught():
    scene = load_scene("hard")
    subtasks = (
        SubTask("take", "key"),
        SubTask("open", "door", key="key"),
        SubTask("open", "fridge"),
        SubTask("take", "apple", "fridge"),
        SubTask("put", "apple", "table"),
    )
    report = verify(scene, default_task(scene), subtasks)
    theorem = report.checks[-1]
    assert not theorem.passed and not report.passed
    assert "sub-task 4 of 5, 'take apple from fridge', is never completed" in theorem.detail


SPLIT_ROOM = """\
map: |
  #######
  #@AT..#
  #######
rooms: {hall: [1, 1]}
objects:
  A: {name: apple, kind: movable}
  T: {name: table, kind: support}
"""


def test_a_room_cut_in_two_by_a_support_fails_a2_a3():
    scene = parse_scene(SPLIT_ROOM)
    task = make_task(scene, "apple", "table", "hall")
    report = verify(scene, task, (SubTask("take", "apple"), SubTask("put", "apple", "table")))
    (check,) = [c for c in report.checks if c.name.startswith("A2")]
    assert not check.passed and "fall apart into 2 parts" in check.detail
    assert not report.passed


def test_a_table_in_front_of_the_only_door_fails_a4_and_the_theorem():
    text = load_scene("medium").source.read_text().replace("#..D.#\n  #.T#.#", "#.TD.#\n  #..#.#")
    scene = parse_scene(text)
    # the blocked door is no exit of the text game: the kitchen is out of reach for both
    assert [d.name for d in scene.blocked_doors] == ["door"]
    with pytest.raises(ImpossibleTaskError, match="the player never reaches: kitchen"):
        make_plan(scene, [default_task(scene)], learn=False)
    with pytest.raises(StructureError, match="the kitchen cannot be entered: door 'door'"):
        require_structure(scene)
    medium = load_scene("medium")  # the sub-tasks of the door as it was drawn
    commands = optimal_plan(GroundedGame(build_game(medium, [default_task(medium)]))).plan
    report = verify(scene, default_task(scene), merge(medium, commands))
    failed = {c.name: c.detail for c in report.checks if not c.passed}
    assert "cannot be entered" in failed["A4 doors join rooms"]
    assert "holds the table" in failed["A4 doors join rooms"]
    assert "'open door', is never completed" in failed["Theorem 1 sub-tasks leave a solution"]


def test_a_bed_against_one_of_two_doors_plan_and_verify_agree_it_is_done_by_the_other(capsys):
    # plan refused it (A4: the bed in front of the bedroom door) while verify's search
    # found 15-17 actions; the rooms are joined through the back door, as A4 asks
    home = DATA / "homes" / "bed_before_door.yaml"
    scene = load_scene(home)
    assert [d.name for d in scene.blocked_doors] == ["bedroom door"]
    assert main(["plan", str(home)]) == 0
    printed = capsys.readouterr().out
    assert "open back door" in printed and "bedroom door" not in printed
    assert main(["verify", str(home)]) == 0
    printed = capsys.readouterr().out
    assert "PASS  A4 doors join rooms" in printed and "not used: door 'bedroom door'" in printed
    assert "PASS  abstraction faithful" in printed
    # with the back door walled up, the bedroom is entered by no door: both refuse
    walled = parse_scene(home.read_text().replace("#....E..#", "#....#..#").replace(
        "  E: {name: back door, kind: door}\n", ""))  # fmt: skip
    with pytest.raises(StructureError, match="the bedroom cannot be entered"):
        require_structure(walled)
    task = default_task(walled)
    report = verify(walled, task, (SubTask("take", "pillow", "bed"),))
    assert not {c.name: c for c in report.checks}["A4 doors join rooms"].passed


def test_verify_on_a_home_plan_refuses_shows_the_checks_and_searches_nothing(tmp_path, capsys):
    # once: verify searched every state the plan could reach (over 120 s on a 14-room home)
    # where plan refused at once; now it prints A2/A3 and A4 and stops, exit 1
    text = load_scene("medium").source.read_text().replace("#..D.#\n  #.T#.#", "#.TD.#\n  #..#.#")
    home = tmp_path / "blocked.yaml"
    home.write_text(text)
    assert main(["verify", str(home)]) == 1
    printed = capsys.readouterr().out
    assert "FAIL  A4 doors join rooms: the kitchen cannot be entered" in printed
    assert "PASS  A2/A3" in printed and "FAIL  plan: not planned" in printed
    assert "Theorem 1" not in printed


def test_the_verify_command_searches_within_the_default_budget():
    from taskdecomp.cli import build_parser
    from taskdecomp.verify.search import DEFAULT_STATE_BUDGET

    assert build_parser().parse_args(["verify", "medium"]).budget == DEFAULT_STATE_BUDGET


def test_the_search_budget_says_when_it_runs_out():
    scene = load_scene("medium")
    dfa = SceneDFA(scene, default_task(scene))
    result = solve(dfa, dfa.start_states()[0], None, budget=5)
    assert not isinstance(result, Solution) and result.exhausted_budget
    assert result.reason == "not proven within 5 states (raise the budget, --budget)"


def test_a_known_solution_ends_the_search_only_when_nothing_shorter_is_left():
    from taskdecomp.scene.generate import generate_house

    for scene, optimum in ((load_scene("hard"), 29),
                           (parse_scene(generate_house(2, 3, 1, 1, 2)), 40)):  # fmt: skip
        from taskdecomp.ltl import spec_of_tasks

        tasks = [make_task(scene, **o) for o in scene.objectives]
        spec = spec_of_tasks(scene, tasks) if len(tasks) > 1 else None
        task = tasks[-1]
        dfa = SceneDFA(scene, task, spec)
        start = dfa.start_states()[0]
        plan = make_plan(scene, [task] if spec is None else [], spec=spec)
        ours = solve(dfa, start, plan.subtasks)
        alone = solve(dfa, start, None, known=ours)
        assert isinstance(alone, Solution) and alone.length == optimum <= ours.length
        assert alone.states_explored <= solve(dfa, start, None).states_explored


@pytest.mark.parametrize("budget", [5, 40, 100])
def test_a_search_past_its_budget_bounds_the_optimum_from_below(budget):
    scene = load_scene("hard")
    dfa = SceneDFA(scene, default_task(scene))
    start = dfa.start_states()[0]
    optimum = solve(dfa, start, None).length
    cut = solve(dfa, start, None, budget=budget)
    assert not isinstance(cut, Solution) and cut.lower is not None
    assert 0 < cut.lower <= optimum


def test_verify_reports_the_bounds_of_a_goal_alone_optimum_it_could_not_prove(tmp_path, capsys):
    from taskdecomp.scene.generate import generate_house

    # two objectives in two rooms: the sub-tasks' order costs 4 actions over the goal alone's
    scene = tmp_path / "house.yaml"
    scene.write_text(generate_house(rooms=2, movables=3, locked=1, seed=1, objectives=2))
    assert main(["verify", str(scene), "--budget", "2000"]) == 0
    printed = capsys.readouterr().out
    # Theorem 1 is proven within 2,000 states; the goal alone is not, and is bounded by it
    assert "goal alone: not proven within 2,000 states" in printed
    assert "goal alone: not searched: facing east was not proven" in printed
    found = re.search(r": (\d+) actions with the sub-tasks.*at least (\d+) actions, at most (\d+)",
                      printed)  # fmt: skip
    assert found is not None, printed
    with_subtasks, lower, upper = map(int, found.groups())
    assert lower <= 40 < upper == with_subtasks  # 40: the optimum, with a larger budget


def test_verify_command_exit_status_and_json(tmp_path, capsys):
    out = tmp_path / "verify.json"
    assert main(["verify", "medium", "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    assert printed.count("PASS") == 5 and "facing south: 19 actions" in printed
    assert json.loads(out.read_text())["passed"] is True
    locked = DATA / "key_locked_in_kitchen.yaml"
    assert main(["verify", str(locked), "--object", "apple", "--support", "table"]) == 1
    assert "door 'door' is never unlocked" in capsys.readouterr().out


def test_verify_a_given_plan_file(tmp_path, capsys):
    plan = tmp_path / "plan.json"
    assert main(["plan", "hard", "--json", str(plan)]) == 0
    data = json.loads(plan.read_text())
    data["subtasks"] = [
        s for s in data["subtasks"] if not s["text"].startswith(("drop key", "put key"))
    ]
    plan.write_text(json.dumps(data))
    capsys.readouterr()
    assert main(["verify", "hard", "--plan", str(plan)]) == 1
    assert "is never completed" in capsys.readouterr().out


def test_the_exact_search_plan_of_hard_is_realisable_too():
    """The search's plan puts the key down between unlocking and opening: its merged
    sub-tasks must still leave a MiniGrid solution (they did not, before the merge kept the
    unlock's place)."""
    from taskdecomp.abstraction.game import build_game
    from taskdecomp.planner import TextWorldModel, merge, shortest_plan

    scene = load_scene("hard")
    commands = shortest_plan(TextWorldModel(build_game(scene, [default_task(scene)]))).plan
    assert commands.index("drop key") < commands.index("open door")
    report = verify(scene, default_task(scene), merge(scene, commands), commands)
    assert report.passed, [c.line() for c in report.checks if not c.passed]


def _houses_for_the_bound():
    from taskdecomp.scene.generate import generate_house

    yield load_scene("hard")  # a locked door, its key on the floor, the apple in the fridge
    for seed in (1, 2, 5):
        yield parse_scene(generate_house(rooms=2, movables=2, locked=1, seed=seed))


@pytest.mark.slow
@pytest.mark.parametrize("scene", list(_houses_for_the_bound()), ids=lambda s: s.name)
def test_the_goal_alone_search_finds_the_plain_breadth_first_optimum(scene):
    # the A* bound (keys before locked doors, closed containers, the walk on from a holder)
    # must never overestimate, and the walks between manipulations must be the shortest:
    # the search's length is the plain search's, and its actions reach the goal
    from taskdecomp.verify.search import _breadth_first

    dfa = SceneDFA(scene, default_task(scene))
    for start in dfa.start_states():
        found = solve(dfa, start, None, 400_000)
        plain = _breadth_first(dfa, start, None, 400_000)
        assert isinstance(plain, Solution) and isinstance(found, Solution), plain
        assert found.length == plain.length
        assert found.states_explored < plain.states_explored
        assert dfa.is_goal(_replay(dfa, start, found.actions))


@pytest.mark.slow
def test_the_search_of_two_objectives_behind_a_locked_door_finds_the_plain_optimum():
    # the carrying intervals with a key to fetch first (its door between a thing and its
    # support) must not overestimate either
    from taskdecomp.ltl import spec_of_tasks
    from taskdecomp.scene.generate import generate_house
    from taskdecomp.verify.search import _breadth_first

    scene = parse_scene(generate_house(rooms=2, movables=2, locked=1, seed=1, objectives=2))
    tasks = [make_task(scene, **o) for o in scene.objectives]
    dfa = SceneDFA(scene, tasks[-1], spec_of_tasks(scene, tasks))
    start = dfa.start_states()[0]
    found = solve(dfa, start, None)
    plain = _breadth_first(dfa, start, None, 2_000_000)
    assert isinstance(plain, Solution) and isinstance(found, Solution), plain
    assert found.length == plain.length and dfa.is_goal(_replay(dfa, start, found.actions))


def _replay(dfa, state, actions):
    for action in actions:
        after = dfa.step(state, action)
        assert after != state, f"{action.name} changes nothing"
        state = after
    return state
