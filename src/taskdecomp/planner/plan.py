"""The planner end to end: scene + tasks -> TextWorld game -> exact search -> Q-learning ->
plan sigma -> sub-tasks sigma'.

Holds:
    Plan -- what the planner found, with lengths, optimality and timings; its JSON is what
        the reward side reads.
    make_plan -- the pipeline; an impossible task fails in the search, before Q-learning.
    load_plan -- read a plan JSON back (sub-tasks checked against the scene).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

from taskdecomp import __version__
from taskdecomp.abstraction.game import build_game
from taskdecomp.files import read_document
from taskdecomp.planner.model import TextWorldModel
from taskdecomp.planner.qlearning import QLearningConfig, QLearningResult, q_learning
from taskdecomp.planner.search import DEFAULT_BUDGET, SearchResult, require_plan
from taskdecomp.planner.subtasks import PlanError, SubTask, check_subtasks, merge
from taskdecomp.scene.model import Scene
from taskdecomp.spec.task_spec import TaskSpec
from taskdecomp.task.model import Task

__all__ = ["PLANNERS", "PLAN_FORMAT", "Plan", "load_plan", "make_plan"]

PLAN_FORMAT = "taskdecomp-plan/1"


@dataclass
class Plan:
    """sigma (the commands) and sigma' (the sub-tasks) of one scene and task list.

    ``commands`` is A*'s proven-shortest plan, or with the planner 'q-learning' Q-learning's
    greedy plan when it reaches the goal; ``optimal`` says whether the plan used is as short
    as A*'s (a Q-learning plan may not be).
    """

    scene: Scene
    tasks: tuple[Task, ...]
    commands: tuple[str, ...]
    subtasks: tuple[SubTask, ...]
    shortest: tuple[str, ...]
    search: SearchResult
    learning: QLearningResult | None
    config: QLearningConfig
    seed: int
    seconds: dict[str, float] = field(default_factory=dict)
    planner: str = "optimal"
    #: the task with time it plans, when it was given as one
    spec: TaskSpec | None = None

    @property
    def source(self) -> str:
        if self.planner == "q-learning" and self.learned_plan_found:
            return "q-learning"
        return "optimal search"

    @property
    def learned_plan_found(self) -> bool:
        return self.learning is not None and self.learning.plan is not None

    @property
    def optimal(self) -> bool:
        return len(self.commands) == len(self.shortest)

    def to_dict(self) -> dict:
        learning = self.learning
        return {
            "format": PLAN_FORMAT,
            "taskdecomp": __version__,
            "scene": self.scene.name,
            "scene_file": str(self.scene.source) if self.scene.source else None,
            "tasks": [
                {"object": t.object, "support": t.support, "room": t.room, "relation": t.relation}
                for t in self.tasks
            ],
            "spec": self.spec.text if self.spec is not None else None,
            "plan": list(self.commands),
            "plan_source": self.source,
            "planner": self.planner,
            "subtasks": [s.to_dict() for s in self.subtasks],
            "shortest_plan": list(self.shortest),
            "lengths": {
                "q_learning": learning.length if learning else None,
                "shortest": len(self.shortest),
                "subtasks": len(self.subtasks),
            },
            "optimal": self.optimal,
            "search": {"states_explored": self.search.states_explored},
            "q_learning": {
                "seed": self.seed,
                "config": self.config.as_dict(),
                "episodes_won": sum(learning.won) if learning else 0,
                "out_of_time": learning.out_of_time if learning else False,
                "states_visited": learning.states_visited if learning else 0,
                "moves": learning.moves if learning else [],
                "exploration": [round(e, 6) for e in learning.exploration] if learning else [],
            },
            "seconds": {k: round(v, 4) for k, v in self.seconds.items()},
        }


#: the planners ``make_plan`` knows: A* on the grounded game (proven shortest; the default),
#: Table A1's Q-learning (its plan when it reaches the goal, else A*'s), and both compared
PLANNERS = ("optimal", "q-learning", "compare")
#: Q-learning's wall-clock budget unless told (Table A1's episodes take 0.2-0.3 s on the
#: bundled scenes and minutes on a large house)
Q_LEARNING_SECONDS = 120.0


def make_plan(
    scene: Scene,
    tasks: tuple[Task, ...] | list[Task],
    seed: int = 1,
    config: QLearningConfig | None = None,
    budget: int = DEFAULT_BUDGET,
    learn: bool | None = None,
    planner: str = "optimal",
    q_seconds: float | None = Q_LEARNING_SECONDS,
    spec: TaskSpec | None = None,
) -> Plan:
    """Plan the tasks together: A* on the grounded game always (the optimum), and
    Q-learning too with ``planner`` 'q-learning' (whose plan is used when it reaches the
    goal) or 'compare' (A*'s plan is used, Q-learning's reported beside it).

    Raises:
        ImpossibleTaskError: no command sequence reaches the goal (before any Q-learning).
        SearchBudgetError: the search ran past ``budget`` states.
        PlanError: an unknown planner, or Q-learning asked for a task with time.

    With ``spec``: a final-state spec (``F`` of placements and a room) is planned as its
    tasks, exactly as above; any other spec by A* in the product of the game and its
    automaton (:func:`~taskdecomp.planner.temporal.product_plan`), ``tasks`` ignored.
    """
    from taskdecomp.planner.grounded import GroundedGame, optimal_plan

    if planner not in PLANNERS:
        raise PlanError(f"unknown planner '{planner}'; choose one of: {', '.join(PLANNERS)}")
    if learn is not None:  # the older switch: learn=False is the optimal planner alone
        planner = "q-learning" if learn else "optimal"
    if spec is not None and spec.reach is not None:
        tasks = spec.reach
    temporal = spec is not None and spec.reach is None
    if spec is not None and temporal and planner != "optimal":
        raise PlanError(
            f"{scene.label}: Q-learning plans final-state tasks; the task with time "
            f"'{spec.text}' is planned by the optimal planner (leave out --planner)"
        )
    tasks = tuple(spec.objectives) if temporal and spec is not None else tuple(tasks)
    config = config or QLearningConfig()
    seconds = {}
    started = time.perf_counter()
    text_game = build_game(scene, tasks)
    if temporal and spec is not None:
        from taskdecomp.planner.temporal import product_plan

        seconds["abstraction"] = time.perf_counter() - started
        search = product_plan(text_game, spec, budget)
    else:
        grounded = GroundedGame(text_game)
        seconds["abstraction"] = time.perf_counter() - started
        search = optimal_plan(grounded, budget)
    seconds["search"] = search.seconds
    shortest = require_plan(search, scene.label)
    learning = None
    if planner != "optimal":
        learning = q_learning(TextWorldModel(text_game), config, seed, q_seconds)
        seconds["q_learning"] = learning.seconds
    learned = learning.plan if planner == "q-learning" and learning is not None else None
    commands = learned if learned is not None else shortest
    started = time.perf_counter()
    subtasks = merge(scene, commands)
    seconds["merge"] = time.perf_counter() - started
    return Plan(scene, tasks, commands, subtasks, shortest, search, learning, config, seed,
                seconds, planner, spec)  # fmt: skip


def load_plan(path: str | Path, scene: Scene | None = None) -> tuple[SubTask, ...]:
    """The sub-tasks of a plan JSON written by ``taskdecomp plan --json``.

    Raises:
        PlanError: the file is not a plan, or names objects the scene lacks.
    """
    path = Path(path)
    data = read_document(path, PLAN_FORMAT, PlanError, "plan", "write it with `plan --json`")
    subtasks = tuple(
        SubTask.from_dict(item, f"{path}: subtasks[{i}]")
        for i, item in enumerate(data.get("subtasks", []))
    )
    if not subtasks:
        raise PlanError(f"{path}: the plan has no sub-tasks; write it with `plan --json`")
    if scene is not None:
        check_subtasks(scene, subtasks, f"{path}: sub-task")
    return subtasks
