"""The resolved problem of a run: what it trains on, built once and read by every consumer.

Holds:
    Problem -- the scene, the task, the plan's commands and sub-tasks, the shield, and
        verify's optimum per start direction (with the sub-tasks when the shield is on, of
        the goal alone when it is off); its JSON is a run folder's ``problem.json``.
    resolve -- a TrainConfig -> its Problem: the scene loaded once, the plan from the plan
        cache, one search per start direction, refused with verify's reason when no policy
        could succeed.
    read_problem -- a run folder's ``problem.json`` back, checked against its scene.
    problem_from_dict -- the same from its JSON, read already.
    problem_of_run -- a run folder's problem: its problem.json, or its config resolved now
        (a run from before runs recorded one).
    ProblemError -- a problem with no solution, or a problem.json that does not read.

The trainer, the greedy checks, the evaluation and the report all take a Problem, so one run
loads its scene, plans and searches once.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

from taskdecomp.errors import TaskdecompError
from taskdecomp.files import read_document
from taskdecomp.ltl import TaskSpec
from taskdecomp.planner.subtasks import SubTask
from taskdecomp.scene import DIRECTIONS, Scene, load_scene
from taskdecomp.scene.loader import scene_text
from taskdecomp.task import Task

__all__ = [
    "PROBLEM_FORMAT",
    "Problem",
    "ProblemError",
    "problem_from_dict",
    "problem_of_run",
    "read_problem",
    "resolve",
]

PROBLEM_FORMAT = "taskdecomp-problem/1"


class ProblemError(TaskdecompError):
    """A run's task that no policy can complete, or a problem.json that does not read."""


@dataclass(frozen=True)
class Problem:
    """One run's task, resolved.

    Attributes:
        scene: the loaded scene.
        scene_ref: the scene as the config names it (a bundled name or a path).
        scene_sha256: the hash of the scene file's text.
        task: the objective.
        commands: the plan sigma (TextWorld commands).
        subtasks: sigma', the sub-tasks the reward follows.
        shield: whether the shield is on.
        optimal: whether the plan is as short as A*'s (a Q-learning plan may not be).
        planner: 'optimal' (A*) or 'q-learning' (Table A1's), what made the plan.
        optimum: start direction -> verify's shortest solution in actions (None: none).
    """

    scene: Scene
    scene_ref: str
    scene_sha256: str
    task: Task
    commands: tuple[str, ...]
    subtasks: tuple[SubTask, ...]
    shield: bool
    optimum: dict[int, int | None]
    optimal: bool = True
    planner: str = "optimal"
    #: what the resolving could not prove (a search past its budget), for the user to read
    notes: tuple[str, ...] = ()
    #: the task with time, when the run has one (``task`` is then its last placement)
    spec: TaskSpec | None = None

    def reward_env(self, **kwargs):
        """The reward env of this problem (:func:`taskdecomp.reward.make_reward_env` over its
        scene, task, spec and sub-tasks; ``kwargs`` the reward, the add-ons and the scene
        env's settings): what a run's envs are made of. A problem of many tasks (the
        any-command runs' pool) gives an env that draws one of them each episode."""
        from taskdecomp.reward import make_reward_env

        return make_reward_env(
            self.scene, task=self.task, spec=self.spec, subtasks=self.subtasks, **kwargs
        )

    def write(self, run_dir: str | Path) -> None:
        """A run folder's record of what the run trains on: ``problem.json``."""
        from taskdecomp.files import write_json

        write_json(Path(run_dir) / "problem.json", self.to_dict())

    def to_dict(self) -> dict:
        return {
            "format": PROBLEM_FORMAT,
            "scene": self.scene_ref,
            "scene_name": self.scene.name,
            "scene_sha256": self.scene_sha256,
            "task": {
                "object": self.task.object,
                "support": self.task.support,
                "room": self.task.room,
                "relation": self.task.relation,
                "mission": self.task.mission,
            },
            **({"spec": self.spec.text} if self.spec is not None else {}),
            "plan": list(self.commands),
            "subtasks": [sub.to_dict() for sub in self.subtasks],
            "shield": self.shield,
            "planner": self.planner,
            "plan_optimal": self.optimal,
            "optimum_by_direction": {str(k): v for k, v in sorted(self.optimum.items())},
        }


def _sha256(scene_ref: str) -> str:
    return hashlib.sha256(scene_text(scene_ref).encode()).hexdigest()


def resolve(config) -> Problem:
    """The Problem of a TrainConfig (sub-tasks by its planner, Q-learning with seed 1; cached).

    Raises:
        ProblemError: verify's search finds no solution from some start direction (with the
            sub-tasks when the shield is on, of the goal alone when it is off).
    """
    from taskdecomp.planner.cache import cached_plan
    from taskdecomp.scene.structure import require_structure
    from taskdecomp.verify import SceneDFA, Solution, solve

    scene, task, spec = config.scene_task_spec()
    require_structure(scene)
    plan = cached_plan(scene, (task,), planner=config.planner, spec=spec)
    subtasks = tuple(SubTask.from_dict(item) for item in plan["subtasks"])
    dfa = SceneDFA(scene, task, spec)
    optimum: dict[int, int | None] = {}
    notes = []
    for start in dfa.start_states():
        result = solve(dfa, start, subtasks if config.shield_on else None, config.verify_budget)
        if isinstance(result, Solution):
            optimum[start.direction] = result.length
        elif result.exhausted_budget and not config.strict_verify:
            optimum[start.direction] = None  # trained anyway; checks skip the ratio there
            reason = result.reason.split(" (raise")[0]  # train's flag is --verify-budget
            notes.append(f"facing {DIRECTIONS[start.direction]}: {reason}")
        else:
            raise ProblemError(f"{config.label}: verify finds no solution: {result.reason}")
    return Problem(
        scene=scene,
        scene_ref=config.scene,
        scene_sha256=_sha256(config.scene),
        task=task,
        commands=tuple(plan["plan"]),
        subtasks=subtasks,
        shield=config.shield_on,
        optimum=optimum,
        optimal=bool(plan["optimal"]),
        planner=config.planner,
        notes=tuple(
            f"verify: {note}; training anyway, without the optimum there "
            "(--strict-verify refuses, --verify-budget searches further)"
            for note in notes
        ),
        spec=spec,
    )


def read_problem(path: str | Path) -> Problem:
    """A ``problem.json`` written by a run, its scene loaded and its names checked.

    Raises:
        ProblemError: the file is not a problem, or its scene changed since the run.
    """
    path = Path(path)
    return problem_from_dict(read_document(path, PROBLEM_FORMAT, ProblemError, "problem"), path)


def problem_from_dict(
    data: dict, where: str | Path = "problem", scenes: dict[str, Scene] | None = None
) -> Problem:
    """A Problem from its JSON (``Problem.to_dict``), its scene loaded and its names checked
    (``where`` names it in a message; ``scenes``: the scenes loaded already, by reference,
    shared by the problems read with it).

    Raises:
        ProblemError: a field missing or malformed, or the scene changed since.
    """
    from taskdecomp.ltl import make_spec
    from taskdecomp.task import make_task

    path = where
    try:
        scene_ref = str(data["scene"])
        if _sha256(scene_ref) != data["scene_sha256"]:
            raise ProblemError(
                f"{path}: the scene '{scene_ref}' changed since this run; its problem.json "
                "describes the old one"
            )
        scenes = {} if scenes is None else scenes
        scene = scenes.get(scene_ref) or scenes.setdefault(scene_ref, load_scene(scene_ref))
        t = data["task"]
        task = make_task(scene, t["object"], t["support"], t["room"])
        subtasks = tuple(
            SubTask.from_dict(item, f"{path}: subtasks[{i}]")
            for i, item in enumerate(data["subtasks"])
        )
        optimum = {int(k): v for k, v in data["optimum_by_direction"].items()}
        spec = make_spec(scene, data["spec"]) if data.get("spec") is not None else None
        return Problem(
            scene, scene_ref, data["scene_sha256"], task, tuple(data["plan"]), subtasks,
            bool(data["shield"]), optimum, bool(data.get("plan_optimal", True)),
            str(data.get("planner", "q-learning")), spec=spec,
        )  # fmt: skip
    except (KeyError, TypeError, ValueError, AttributeError) as error:
        raise ProblemError(f"{path}: missing or malformed field ({error})") from error


def problem_of_run(run_dir: str | Path, config) -> Problem:
    path = Path(run_dir) / "problem.json"
    return read_problem(path) if path.is_file() else resolve(config)
