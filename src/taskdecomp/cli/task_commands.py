"""The task commands: ``task`` (choose), ``plan`` (on the TextWorld game), ``play`` (the
game as text) and ``verify`` (A1-A4, Theorem 1, the abstraction, the optimum)."""

from __future__ import annotations

import argparse
import sys

from taskdecomp.cli.common import (
    SEED,
    add_spec_argument,
    add_task_arguments,
    bounded_float,
    bounded_int,
    output_file,
    reads_of,
    spec_from,
    tasks_from,
    working,
)

__all__ = ["add_commands"]


def _cmd_task(args: argparse.Namespace) -> int:
    from taskdecomp.files import write_json
    from taskdecomp.scene import load_scene

    out = output_file(args.json, args.force, "--json", reads_of(SCENE=args.scene))
    scene = load_scene(args.scene)
    tasks = tasks_from(args, scene, menu=True)
    for number, task in enumerate(tasks, start=1):
        print(f"objective {number}: {task.mission}")
    if args.reading is not None and args.reading.spec_text is not None:
        print(f"spec: {args.reading.spec_text}")
    if out is not None:
        command = args.reading.to_dict() if args.reading is not None else None
        write_json(out, {"tasks": [vars(task) for task in tasks], "command": command},
                   overwrite=args.force)  # fmt: skip
        print(f"wrote {out}")
    return 0


def _cmd_plan(args: argparse.Namespace) -> int:
    from taskdecomp.files import write_atomically, write_json
    from taskdecomp.outputs import Outputs
    from taskdecomp.scene import load_scene
    from taskdecomp.scene.structure import require_structure
    from taskdecomp.task.model import TaskError

    outputs = Outputs(args.force, reads_of(SCENE=args.scene))
    out_json = outputs.file(args.json, "--json")
    out_plot = outputs.file(args.plot, "--plot")
    pddl = None
    if args.pddl:
        from taskdecomp.planner.pddl import PDDL_FILES  # loads TextWorld: only when asked

        pddl = outputs.files_in(args.pddl, PDDL_FILES, "--pddl")
    planner = "compare" if args.compare else args.planner
    if out_plot is not None and planner == "optimal":
        raise TaskError("--plot draws Q-learning's episodes: add --planner q-learning or --compare")
    out_rm = outputs.file(args.reward_machine, "--reward-machine")
    scene = load_scene(args.scene)
    spec = spec_from(args, scene)
    tasks = tasks_from(args, scene, every=True) if spec is None else list(spec.objectives)
    if spec is not None and pddl is not None and spec.reach is None:
        raise TaskError(
            "--pddl writes a final-state goal, and a task with time has none in PDDL; "
            "--reward-machine writes its plan's reward machine"
        )
    require_structure(scene)
    print(f"scene: {scene.name} ({scene.label})")
    if spec is not None:
        print(f"spec: {spec.text} (an automaton of {spec.automaton.states} states)")
    else:
        for task in tasks:
            print(f"task: {task.mission}")
    sys.stdout.flush()  # what was asked, before the planning (TextWorld, the search) starts
    with working("planning (the TextWorld game is compiled once, then cached)"):
        plan, cached = _plan(args, scene, tasks, spec, planner)
    if spec is not None:
        tasks = list(plan.tasks)
    repaired = ", repaired in the simulator" if plan.repairs else ""
    shortest = "the text game's shortest" if plan.repairs else "shortest"
    print(
        f"plan from {plan.source}{repaired}: {len(plan.commands)} commands ({shortest}: "
        f"{len(plan.shortest)}, A* over {plan.search.states_explored:,} states)"
    )
    for number, command in enumerate(plan.commands, start=1):
        print(f"  {number}. {command}")
    for note in plan.repairs:
        print(f"carried out in the simulator: {note}")
    print(f"sub-tasks: {len(plan.subtasks)}")
    for number, sub in enumerate(plan.subtasks, start=1):
        print(f"  {number}. {sub.text}  [{sub.rule}]")
    seconds = plan.seconds
    learning = plan.learning
    timing = (
        f"time: abstraction {seconds['abstraction']:.3f} s, A* {seconds['search']:.4f} s, "
        f"carried out in the simulator {seconds.get('carry_out', 0.0):.3f} s, "
        f"merge {seconds['merge']:.4f} s"
    )
    print(timing + (" (when planned; read from the plan cache now)" if cached else ""))
    if learning is not None:
        verdict = "optimal" if learning.length == len(plan.shortest) else "NOT optimal"
        found = (
            f"a plan of {learning.length} commands ({verdict})"
            if learning.plan is not None
            else "no plan"
        )
        stopped = " (stopped at the time budget)" if learning.out_of_time else ""
        print(
            f"Q-learning (Table A1, seed {args.seed}): {found} in {seconds['q_learning']:.2f} s, "
            f"{len(learning.moves)} episodes{stopped}, {sum(learning.won)} won"
        )
    if pddl is not None:
        from taskdecomp.planner.pddl import write_pddl

        domain, problem = write_pddl(scene, tasks, pddl, overwrite=args.force)
        print(f"wrote {domain} and {problem}")
    if out_rm is not None:
        from taskdecomp.reward.machine import RewardMachine

        text = RewardMachine.of(plan.subtasks).to_text()
        write_atomically(out_rm, lambda tmp: tmp.write_text(text, encoding="utf-8"), args.force)
        print(f"wrote {out_rm} (a reward machine of {len(plan.subtasks) + 3} states)")
    if out_json is not None:
        data = plan.to_dict()
        if getattr(args, "reading", None) is not None:
            data["command"] = args.reading.to_dict()
        write_json(out_json, data, overwrite=args.force)
        print(f"wrote {out_json}")
    if out_plot is not None:
        from taskdecomp.planner.plots import plot_learning

        write_atomically(out_plot, lambda tmp: plot_learning(plan, tmp), args.force)
        print(f"wrote {out_plot}")
    return 0


def _plan(args: argparse.Namespace, scene, tasks, spec, planner: str):
    """The plan and whether it came from the plan cache: A*'s alone is kept there (with the
    Q-learning seed its JSON records); Q-learning, which runs to a time budget, runs again."""
    if planner == "optimal":
        from taskdecomp.planner.cache import optimal_plan_cached

        return optimal_plan_cached(scene, tasks, seed=args.seed, budget=args.budget, spec=spec)
    from taskdecomp.planner import QLearningConfig, make_plan

    plan = make_plan(scene, tasks, seed=args.seed, config=QLearningConfig(), budget=args.budget,
                     planner=planner, q_seconds=args.q_seconds, spec=spec)  # fmt: skip
    return plan, False


def _cmd_play(args: argparse.Namespace) -> int:
    from taskdecomp.abstraction.play import play
    from taskdecomp.scene import load_scene

    scene = load_scene(args.scene)
    tasks = tasks_from(args, scene)
    if hasattr(sys.stdin, "reconfigure"):  # bytes that are not UTF-8 read as U+FFFD, refused
        sys.stdin.reconfigure(errors="replace")
    return play(scene, tasks)


def _cmd_verify(args: argparse.Namespace) -> int:
    from taskdecomp.planner import load_plan, make_plan
    from taskdecomp.planner.execute import CarryOutError
    from taskdecomp.planner.search import ImpossibleTaskError
    from taskdecomp.scene import load_scene
    from taskdecomp.task.model import TaskError
    from taskdecomp.verify import verify

    out = output_file(args.json, args.force, "--json", reads_of(SCENE=args.scene, plan=args.plan))
    scene = load_scene(args.scene)
    if _structure_fails(scene):
        return 1
    spec = spec_from(args, scene)
    if spec is not None:
        return _verify_spec(args, scene, spec, out)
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
            with working("planning (the TextWorld game is compiled once, then cached)"):
                plan = make_plan(scene, tasks)
        except ImpossibleTaskError as error:
            print(f"FAIL  plan: {error}")
            return 1
        except CarryOutError as error:  # the checks below say why, on the text game's plan
            print(f"FAIL  plan: {error}")
            plan = make_plan(scene, tasks, check=False)
        subtasks, commands = plan.subtasks, plan.commands
    with working("verifying (A1-A4, Theorem 1's search, the abstraction)"):
        report = verify(scene, task, subtasks, commands, budget=args.budget)
    return _report(report, out, args.force)


def _structure_fails(scene) -> bool:
    """Whether furniture cuts a room in two or off (plan refuses such a home): then the
    checks that say where are printed, and no search is run (on such a home the plan's
    search would explore every state it can reach before it found none)."""
    from taskdecomp.scene.structure import StructureError, require_structure
    from taskdecomp.verify.checks import check_a2_a3, check_a4

    try:
        require_structure(scene)  # the check plan makes
        return False
    except StructureError:
        pass
    print(f"scene: {scene.name} ({scene.label})")
    for check in (check_a2_a3(scene), check_a4(scene)):
        print(check.line())
    print(
        "FAIL  plan: not planned: furniture cuts a room in two or blocks its only way in "
        "(above); move it on the map"
    )
    return True


def _verify_spec(args: argparse.Namespace, scene, spec, out) -> int:
    from taskdecomp.planner import load_plan, make_plan
    from taskdecomp.planner.execute import CarryOutError
    from taskdecomp.planner.search import ImpossibleTaskError
    from taskdecomp.task import task_of
    from taskdecomp.verify import verify

    print(f"scene: {scene.name} ({scene.label})")
    print(f"spec: {spec.text}")
    task = task_of(scene, spec.objectives[-1] if spec.objectives else None)
    commands = None
    if args.plan:
        subtasks = load_plan(args.plan, scene)
    else:
        try:
            plan = make_plan(scene, [], spec=spec, budget=min(args.budget, 10**6))
        except ImpossibleTaskError as error:
            print(f"FAIL  plan: {error}")
            return 1
        except CarryOutError as error:  # the checks below say why, on the text game's plan
            print(f"FAIL  plan: {error}")
            plan = make_plan(scene, [], spec=spec, budget=min(args.budget, 10**6), check=False)
        subtasks, commands = plan.subtasks, plan.commands
    return _report(
        verify(scene, task, subtasks, commands, budget=args.budget, spec=spec), out, args.force
    )


def _report(report, out, force: bool) -> int:
    from taskdecomp.files import write_json

    print("sub-tasks: " + "; ".join(s.text for s in report.subtasks))
    for check in report.checks:
        print(check.line())
    for direction, (ours, _) in report.optimum.items():
        if ours is None:
            continue
        returns = report.returns(ours)
        goal_only = report.goal_alone(direction)
        print(
            f"  facing {direction:<5}: {ours.length} actions with the sub-tasks "
            f"(dense return {returns['dense']:.2f}, sparse {returns['sparse']:.2f}); "
            f"goal alone: {goal_only}"
        )
    if out is not None:
        write_json(out, report.to_dict(), overwrite=force)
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
    add_spec_argument(plan)
    plan.add_argument("--seed", type=SEED, default=1, help="seed of Q-learning (default 1)")
    plan.add_argument("--json", metavar="PATH", help="write the plan and sub-tasks as JSON")
    plan.add_argument("--plot", metavar="PNG", help="save Q-learning's moves and exploration")
    plan.add_argument("--planner", choices=("optimal", "q-learning"), default="optimal",
                      help="optimal: A*, proven shortest (default); q-learning: Table A1's, "
                      "its plan when it reaches the goal")  # fmt: skip
    plan.add_argument(
        "--compare",
        action="store_true",
        help="run Q-learning beside A* and report both (A*'s plan is used)",
    )
    plan.add_argument("--q-seconds", type=bounded_float(0, 86_400), default=120.0,
                      help="Q-learning's wall-clock budget in seconds (default 120)")  # fmt: skip
    plan.add_argument(
        "--pddl", metavar="DIR", help="also write the game as PDDL (domain.pddl, problem.pddl)"
    )
    plan.add_argument("--budget", type=bounded_int(1, 10**9), default=1_000_000,
                      help="exact search's states (default 1,000,000)")  # fmt: skip
    plan.add_argument(
        "--reward-machine",
        metavar="PATH",
        help="write the plan's reward machine (Toro Icarte's text format)",
    )
    plan.add_argument("--force", action="store_true", help="replace existing output files")
    plan.set_defaults(run=_cmd_plan)

    play = commands.add_parser("play", help="play the TextWorld game of a scene as text")
    add_task_arguments(play)
    play.set_defaults(run=_cmd_play)

    verify = commands.add_parser("verify", help="check A1-A4, Theorem 1 and the abstraction")
    add_task_arguments(verify)
    add_spec_argument(verify)
    verify.add_argument("--plan", metavar="JSON", help="check these sub-tasks (plan --json)")
    verify.add_argument("--json", metavar="PATH", help="write the report as JSON")
    # verify.search.DEFAULT_STATE_BUDGET (not imported: the CLI imports its layers lazily)
    verify.add_argument("--budget", type=bounded_int(1, 10**9), default=200_000,
                        help="states per search (default 200,000)")  # fmt: skip
    verify.add_argument("--force", action="store_true", help="replace an existing --json file")
    verify.set_defaults(run=_cmd_verify)
