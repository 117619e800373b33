"""The optimal planner: A* on the grounded game against the breadth-first search, PDDL export,
the house generator, and the planner's flags."""

from __future__ import annotations

from pathlib import Path

import pytest

from taskdecomp.abstraction.game import build_game
from taskdecomp.cli import main
from taskdecomp.planner import TextWorldModel, make_plan, shortest_plan
from taskdecomp.planner.grounded import GroundedGame, optimal_plan
from taskdecomp.planner.search import SearchBudgetError
from taskdecomp.scene import load_scene, parse_scene
from taskdecomp.scene.generate import GenerateError, generate_house, row_of_rooms
from taskdecomp.task import TaskError, default_task, default_tasks, make_task

SCENES = [load_scene(n) for n in ("easy", "medium", "hard")]
SCENES += [parse_scene(row_of_rooms(k)) for k in (2, 4, 6)]
SCENES += [parse_scene(generate_house(4, 3, 1, seed)) for seed in (1, 2, 3)]
SCENES += [parse_scene(generate_house(3, 2, 1, 4, objectives=2))]


@pytest.mark.parametrize("scene", SCENES, ids=lambda s: s.name)
def test_a_star_finds_a_plan_as_short_as_breadth_first_and_textworld_accepts_it(scene):
    game = build_game(scene, default_tasks(scene))
    result = optimal_plan(GroundedGame(game))
    model = TextWorldModel(game)
    assert result.plan is not None and len(result.plan) == shortest_plan(model).length
    facts = model.start
    for command in result.plan:
        facts = model.step(facts, command)  # KeyError if TextWorld does not admit it
    assert model.is_goal(facts)


def test_the_optimal_planner_is_the_default_and_q_learning_a_flag_away():
    hard = load_scene("hard")
    optimal = make_plan(hard, [default_task(hard)])
    paper = make_plan(hard, [default_task(hard)], planner="q-learning")
    assert optimal.learning is None and "drop key" in optimal.commands
    assert "put key on table" in paper.commands and len(paper.commands) == len(optimal.commands)
    assert paper.source == "q-learning" and optimal.source == "optimal search"


def test_a_search_past_its_budget_says_so_with_the_flag():
    scene = load_scene("hard")  # A* needs a few dozen states
    with pytest.raises(SearchBudgetError, match=r"stopped after 5 states.*\(--budget\)"):
        make_plan(scene, [default_task(scene)], budget=5)


def test_the_pddl_files_parse_and_name_the_game(tmp_path):
    from pddl import parse_domain, parse_problem

    from taskdecomp.planner.pddl import write_pddl

    hard = load_scene("hard")
    domain, problem = write_pddl(hard, [default_task(hard)], tmp_path)
    parsed = parse_domain(domain)
    names = {action.name for action in parsed.actions}
    assert {"take-c", "put", "unlock-d", "go-east", "drop"} <= names and "close-d" not in names
    goal = str(parse_problem(problem).goal)
    assert "on" in goal and "o-0" in goal and "= apple" in problem.read_text()


def test_generated_houses_are_the_same_for_a_seed_and_valid(tmp_path):
    assert generate_house(6, 4, 2, 7) == generate_house(6, 4, 2, 7) != generate_house(6, 4, 2, 8)
    for rooms, movables, locked in ((1, 2, 0), (2, 3, 1), (9, 6, 3), (16, 6, 6), (32, 6, 4)):
        scene = parse_scene(generate_house(rooms, movables, locked, 5))
        assert len(scene.rooms) == rooms
        assert sum(d.state == "locked" for d in scene.door_objects) == locked


def test_a_small_generated_house_passes_verify():
    from taskdecomp.verify import verify

    scene = parse_scene(generate_house(2, 2, 1, 3))
    task = default_task(scene)
    plan = make_plan(scene, [task])
    report = verify(scene, task, plan.subtasks, plan.commands)
    assert report.passed, [c.line() for c in report.checks if not c.passed]


@pytest.mark.parametrize(
    "kwargs, says",
    [
        ({"rooms": 0}, "rooms must be 1 to 64, got 0"),
        ({"rooms": 3, "locked": 3}, "locked must be 0 to 2 for 3 room(s)"),
        ({"rooms": 9, "locked": 7}, "one colour per lock"),
        ({"rooms": 2, "movables": 0}, "movables must be 1 to 16"),
        ({"rooms": 2, "movables": 2, "objectives": 3}, "objectives must be 1 to 2"),
        ({"rooms": 1, "movables": 5}, "no room left for"),
    ],
)
def test_an_impossible_house_says_why(kwargs, says):
    with pytest.raises(GenerateError) as caught:
        generate_house(**kwargs)
    assert says in str(caught.value)


def test_a_scene_with_several_objectives_is_planned_and_verified_together(tmp_path, capsys):
    path = tmp_path / "house.yaml"
    assert main(["generate", "--rooms", "3", "--movables", "2", "--objectives", "2", "--seed", "4",
                 "--out", str(path)]) == 0  # fmt: skip
    assert main(["generate", "--rooms", "3", "--out", str(path)]) == 2  # exists
    scene = load_scene(path)
    assert len(default_tasks(scene)) == 2
    with pytest.raises(TaskError, match="the scene's task has 2 objectives"):
        default_task(scene)
    capsys.readouterr()
    assert main(["plan", str(path)]) == 0
    # the objectives together are one final state: a spec of both placements
    spec = capsys.readouterr().out.split("spec: ")[1].split(" (an automaton")[0]
    assert spec.count("on(") + spec.count("in(") == 2 and spec.startswith("F(")
    assert main(["verify", str(path), "--budget", "20000"]) == 0
    out = capsys.readouterr().out
    assert "PASS  Theorem 1" in out and "goal alone: not proven within 20,000 states" in out


def test_q_learning_has_a_time_budget_and_says_when_it_ran_out(capsys):
    assert main(["plan", "hard", "--compare", "--q-seconds", "0.05"]) == 0
    out = capsys.readouterr().out
    assert "plan from optimal search: 9 commands" in out and "stopped at the time budget" in out
    assert main(["plan", "hard", "--planner", "q-learning"]) == 0
    assert "plan from q-learning: 9 commands" in capsys.readouterr().out


LANGUAGE = Path(__file__).parents[1] / "data" / "language"


@pytest.mark.parametrize(
    "file, goals",
    [
        ("cottage.yaml", [("book", "desk"), ("green mug", "shelf")]),
        ("cottage.yaml", [("yellow mug", "drawer")]),
        ("flat.yaml", [("milk", "coffee table"), ("red ball", "dining table")]),
        ("flat.yaml", [("blue ball", "fridge")]),
    ],
)
def test_the_pruned_search_keeps_a_shortest_plan_with_distractors_and_holders(file, goals):
    # distractors to take, containers to open and holders to park on that A* leaves out:
    # breadth-first search over every command still finds nothing shorter
    scene = load_scene(LANGUAGE / file)
    tasks = [make_task(scene, o, s, scene.room_of(scene.object(s).cell)) for o, s in goals]
    game = build_game(scene, tasks)
    grounded = GroundedGame(game)
    assert grounded.pruned  # the scene has something to prune
    result = optimal_plan(grounded)
    assert result.plan is not None
    assert len(result.plan) == shortest_plan(TextWorldModel(game)).length
