"""The task commands: ``task`` (choose), ``plan`` (on the TextWorld game), ``play`` (the
game as text) and ``verify`` (A1-A4, Theorem 1, the abstraction, the optimum)."""

from __future__ import annotations

import argparse

from taskdecomp.cli.common import (
    SEED,
    add_task_arguments,
    bounded_int,
    output_file,
    tasks_from,
)
from taskdecomp.files import write_atomically, write_json
from taskdecomp.scene import load_scene
from taskdecomp.scene.structure import require_structure
from taskdecomp.task.model import TaskError

__all__ = ["add_commands"]


def _cmd_task(args: argparse.Namespace) -> int:
    out = output_file(args.json, args.force, "--json")
    scene = load_scene(args.scene)
    tasks = tasks_from(args, scene, menu=True)
    for number, task in enumerate(tasks, start=1):
        print(f"objective {number}: {task.mission}")
    if out is not None:
        write_json(out, [vars(task) for task in tasks])
        print(f"wrote {out}")
    return 0


def _cmd_plan(args: argparse.Namespace) -> int:
    from taskdecomp.planner import QLearningConfig, make_plan

    out_json = output_file(args.json, args.force, "--json")
    out_plot = output_file(args.plot, args.force, "--plot")
    scene = load_scene(args.scene)
    tasks = tasks_from(args, scene)
    require_structure(scene)
    plan = make_plan(scene, tasks, seed=args.seed, config=QLearningConfig(), budget=args.budget)
    print(f"scene: {scene.name} ({scene.label})")
    for task in tasks:
        print(f"task: {task.mission}")
    verdict = "optimal" if plan.optimal else "NOT optimal"
    learning = plan.learning
    assert learning is not None  # plan runs Q-learning
    learned = learning.length if learning.plan is not None else "no plan"
    print(
        f"plan from {plan.source}: {len(plan.commands)} commands "
        f"(Q-learning {learned}, exact search {len(plan.shortest)}: {verdict})"
    )
    for number, command in enumerate(plan.commands, start=1):
        print(f"  {number}. {command}")
    print(f"sub-tasks: {len(plan.subtasks)}")
    for number, sub in enumerate(plan.subtasks, start=1):
        print(f"  {number}. {sub.text}  [{sub.rule}]")
    seconds = plan.seconds
    print(
        f"time: abstraction {seconds['abstraction']:.3f} s, exact search "
        f"{seconds['search']:.3f} s ({plan.search.states_explored} states), Q-learning "
        f"{seconds['q_learning']:.3f} s ({len(learning.moves)} episodes, "
        f"{sum(learning.won)} won), merge {seconds['merge']:.4f} s"
    )
    if out_json is not None:
        write_json(out_json, plan.to_dict())
        print(f"wrote {out_json}")
    if out_plot is not None:
        from taskdecomp.planner.plots import plot_learning

        write_atomically(out_plot, lambda tmp: plot_learning(plan, tmp))
        print(f"wrote {out_plot}")
    return 0


def _cmd_play(args: argparse.Namespace) -> int:
    from taskdecomp.abstraction.play import play

    scene = load_scene(args.scene)
    return play(scene, tasks_from(args, scene))


def _cmd_verify(args: argparse.Namespace) -> int:
    from taskdecomp.planner import load_plan, make_plan
    from taskdecomp.planner.search import ImpossibleTaskError
    from taskdecomp.verify import verify

    out = output_file(args.json, args.force, "--json")
    scene = load_scene(args.scene)
    tasks = tasks_from(args, scene)
    if len(tasks) != 1:
        raise TaskError("verify checks one objective at a time; give one task")
    (task,) = tasks
    print(f"scene: {scene.name} ({scene.label})")
    print(f"task: {task.mission}")
    commands = None
    if args.plan:
        subtasks = load_plan(args.plan, scene)
    else:
        try:
            plan = make_plan(scene, tasks)
        except ImpossibleTaskError as error:
            print(f"FAIL  plan: {error}")
            return 1
        subtasks, commands = plan.subtasks, plan.commands
    print("sub-tasks: " + "; ".join(s.text for s in subtasks))
    report = verify(scene, task, subtasks, commands, budget=args.budget)
    for check in report.checks:
        print(check.line())
    for direction, (ours, free) in report.optimum.items():
        if ours is None:
            continue
        returns = report.returns(ours)
        goal_only = f"{free.length} actions" if free else "none"
        print(
            f"  facing {direction:<5}: {ours.length} actions with the sub-tasks "
            f"(dense return {returns['dense']:.2f}, sparse {returns['sparse']:.2f}); "
            f"goal alone: {goal_only}"
        )
    if out is not None:
        write_json(out, report.to_dict())
        print(f"wrote {out}")
    return 0 if report.passed else 1


def add_commands(commands) -> None:
    task = commands.add_parser("task", help="choose a task from a menu, flags or free text")
    add_task_arguments(task)
    task.add_argument("--json", metavar="PATH", help="also write the tasks as JSON")
    task.add_argument("--force", action="store_true", help="replace an existing --json file")
    task.set_defaults(run=_cmd_task)

    plan = commands.add_parser("plan", help="plan a task on the TextWorld game of the scene")
    add_task_arguments(plan)
    plan.add_argument("--seed", type=SEED, default=1, help="seed of Q-learning (default 1)")
    plan.add_argument("--json", metavar="PATH", help="write the plan and sub-tasks as JSON")
    plan.add_argument("--plot", metavar="PNG", help="save Q-learning's moves and exploration")
    plan.add_argument("--budget", type=bounded_int(1, 10**9), default=1_000_000,
                      help="exact search's states (default 1,000,000)")  # fmt: skip
    plan.add_argument("--force", action="store_true", help="replace existing output files")
    plan.set_defaults(run=_cmd_plan)

    play = commands.add_parser("play", help="play the TextWorld game of a scene as text")
    add_task_arguments(play)
    play.set_defaults(run=_cmd_play)

    verify = commands.add_parser("verify", help="check A1-A4, Theorem 1 and the abstraction")
    add_task_arguments(verify)
    verify.add_argument("--plan", metavar="JSON", help="check these sub-tasks (plan --json)")
    verify.add_argument("--json", metavar="PATH", help="write the report as JSON")
    verify.add_argument("--budget", type=bounded_int(1, 10**9), default=2_000_000,
                        help="states per search (default 2,000,000)")  # fmt: skip
    verify.add_argument("--force", action="store_true", help="replace an existing --json file")
    verify.set_defaults(run=_cmd_verify)
