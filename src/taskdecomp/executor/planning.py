"""Plans of the executor: the command read and planned on the scene, re-plans from the
simulator's state, and verify's optimum of each sub-task.

Holds:
    Command -- a command read on a scene: the words as understood, the Task, the TaskSpec.
    read -- words -> Command, or the reader's error (the thing not in the home, the task
        already done).
    first_plan -- the plan of the command on the scene as its file says (the plan cache's,
        as ``taskdecomp plan`` makes it), or ImpossibleTaskError naming why not.
    plan_now -- the plan from a SceneEnv's current state: its scene rebuilt as it is now
        (:func:`taskdecomp.executor.world.scene_now`), the thing in hand told to the search.
    Optimum -- verify's shortest solution from a state under the shield, cut per sub-task.
    optimum_now -- that solution from a SceneEnv's current state for a sub-task list.
"""

from __future__ import annotations

from dataclasses import dataclass

from taskdecomp.ltl import TaskSpec, make_spec
from taskdecomp.planner.search import DEFAULT_BUDGET, require_plan
from taskdecomp.planner.subtasks import SubTask, merge
from taskdecomp.scene.model import Scene
from taskdecomp.simulator.env import SceneEnv
from taskdecomp.task import Task
from taskdecomp.verify import SceneDFA, Solution, solve

__all__ = ["Command", "Optimum", "first_plan", "optimum_now", "plan_now", "read"]


@dataclass(frozen=True)
class Command:
    text: str
    understood: str
    task: Task
    spec: TaskSpec | None
    tasks: tuple[Task, ...]


def read(scene: Scene, text: str) -> Command:
    """The command in words read on ``scene`` (TaskError / CommandError with the reason)."""
    from taskdecomp.task import parse_command

    reading = parse_command(scene, text)
    spec = make_spec(scene, reading.spec_text) if reading.spec_text else None
    task = spec.objectives[-1] if spec is not None and spec.objectives else reading.tasks[-1]
    return Command(text, reading.understood, task, spec, tuple(reading.tasks))


def first_plan(scene: Scene, command: Command) -> tuple[tuple[str, ...], tuple[SubTask, ...]]:
    """(commands, sub-tasks) of the command on the scene as its file says.

    Raises:
        ImpossibleTaskError / SearchBudgetError: no plan, and why.
    """
    from taskdecomp.planner.cache import optimal_plan_cached
    from taskdecomp.scene.structure import require_structure

    require_structure(scene)
    plan, _ = optimal_plan_cached(scene, command.tasks, spec=command.spec)
    return plan.commands, plan.subtasks


def _in_hand(grounded, thing: str) -> None:
    """The search's start with ``thing`` in the agent's hand rather than on the floor."""
    named = grounded.text_game.name_of
    start = grounded.start
    for index, fact in enumerate(grounded.facts):
        args = [named(arg.name) for arg in fact.arguments]
        if fact.name == "at" and args[0] == thing or fact.name == "handsfree":
            start &= ~(1 << index)
        elif fact.name == "in" and args == [thing, "I"]:
            start |= 1 << index
    grounded.start = start


def plan_now(
    env: SceneEnv, command: Command, budget: int = DEFAULT_BUDGET
) -> tuple[tuple[str, ...], tuple[SubTask, ...]]:
    """(commands, sub-tasks) from the env's state now.

    A final-state task is searched by A* on the grounded game of the scene as it is now,
    the thing in hand (if any) put in the start's inventory. A task with time is planned on
    that scene by the product search, the thing in hand planned as lying at the agent's
    feet and its first take left out (the nearest the scene file's form can say).

    Raises:
        ImpossibleTaskError / SearchBudgetError: no plan from here, and why.
    """
    from taskdecomp.abstraction.game import build_game
    from taskdecomp.executor.world import scene_now
    from taskdecomp.planner.grounded import GroundedGame, optimal_plan
    from taskdecomp.planner.plan import make_plan, planned_tasks

    scene, carried = scene_now(env)
    spec = command.spec
    if spec is not None and spec.reach is None:
        plan = make_plan(scene, command.tasks, spec=spec, budget=budget, check=False)
        subtasks = list(plan.subtasks)
        if carried is not None:
            taken = next((i for i, s in enumerate(subtasks) if s.verb == "take"
                          and s.object == carried), None)  # fmt: skip
            if taken is not None:
                del subtasks[taken]
        return plan.commands, tuple(subtasks)
    tasks = planned_tasks(command.tasks, spec)
    grounded = GroundedGame(build_game(scene, tasks))
    if carried is not None:
        _in_hand(grounded, carried)
    commands = require_plan(optimal_plan(grounded, budget), scene.label)
    return commands, merge(scene, commands)


@dataclass(frozen=True)
class Optimum:
    """verify's shortest solution from a state: its length, and the actions each sub-task
    takes in it (the last part, after the last sub-task, the walk to the goal's room)."""

    length: int
    parts: tuple[int, ...]
    #: the walk after the last sub-task (0 when the last sub-task ends in the goal)
    tail: int


def optimum_now(
    env: SceneEnv, dfa: SceneDFA, subtasks: tuple[SubTask, ...], budget: int
) -> Optimum | str:
    """verify's optimum from the env's state with these sub-tasks in order (the shield on),
    or the reason there is none (verify's)."""
    result = solve(dfa, dfa.from_env(env), subtasks or None, budget)
    if not isinstance(result, Solution):
        return result.reason
    ends = result.completions if subtasks else ()
    parts = tuple(b - a for a, b in zip((0, *ends)[: len(ends)], ends, strict=True))
    return Optimum(result.length, parts, result.length - (ends[-1] if ends else 0))
