"""The planner end to end: scene + tasks -> TextWorld game -> exact search -> Q-learning ->
plan sigma -> sub-tasks sigma'.

Holds:
    Plan -- what the planner found, with lengths, optimality and timings; its JSON is what
        the reward side reads.
    make_plan -- the pipeline; an impossible task fails in the search, before Q-learning.
    load_plan -- read a plan JSON back (sub-tasks checked against the scene).
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path

from taskdecomp import __version__
from taskdecomp.abstraction.game import build_game
from taskdecomp.planner.model import TextWorldModel
from taskdecomp.planner.qlearning import QLearningConfig, QLearningResult, q_learning
from taskdecomp.planner.search import DEFAULT_BUDGET, SearchResult, require_plan, shortest_plan
from taskdecomp.planner.subtasks import PlanError, SubTask, check_subtasks, merge
from taskdecomp.scene.model import Scene
from taskdecomp.task.model import Task

__all__ = ["PLAN_FORMAT", "Plan", "load_plan", "make_plan"]

PLAN_FORMAT = "taskdecomp-plan/1"


@dataclass
class Plan:
    """sigma (the commands) and sigma' (the sub-tasks) of one scene and task list.

    ``commands`` is Q-learning's greedy plan when it reaches the goal, else the exact
    search's; ``optimal`` says whether Q-learning's plan was as short as the search's.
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

    @property
    def source(self) -> str:
        return "q-learning" if self.learned_plan_found else "exact search"

    @property
    def learned_plan_found(self) -> bool:
        return self.learning is not None and self.learning.plan is not None

    @property
    def optimal(self) -> bool:
        plan = self.learning.plan if self.learning is not None else None
        return plan is not None and len(plan) == len(self.shortest)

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
            "plan": list(self.commands),
            "plan_source": self.source,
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
                "states_visited": learning.states_visited if learning else 0,
                "moves": learning.moves if learning else [],
                "exploration": [round(e, 6) for e in learning.exploration] if learning else [],
            },
            "seconds": {k: round(v, 4) for k, v in self.seconds.items()},
        }


def make_plan(
    scene: Scene,
    tasks: tuple[Task, ...] | list[Task],
    seed: int = 1,
    config: QLearningConfig | None = None,
    budget: int = DEFAULT_BUDGET,
    learn: bool = True,
) -> Plan:
    """Plan the tasks together.

    Raises:
        ImpossibleTaskError: no command sequence reaches the goal (before any Q-learning).
        SearchBudgetError: the exact search ran past ``budget`` states.
        AbstractionError: the scene has what TextWorld cannot express.
    """
    tasks = tuple(tasks)
    config = config or QLearningConfig()
    seconds = {}
    started = time.perf_counter()
    model = TextWorldModel(build_game(scene, tasks))
    seconds["abstraction"] = time.perf_counter() - started
    search = shortest_plan(model, budget)
    seconds["search"] = search.seconds
    shortest = require_plan(search, scene.label)
    learning = q_learning(model, config, seed) if learn else None
    if learning is not None:
        seconds["q_learning"] = learning.seconds
    commands = learning.plan if learning and learning.plan is not None else shortest
    started = time.perf_counter()
    subtasks = merge(scene, commands)
    seconds["merge"] = time.perf_counter() - started
    return Plan(scene, tasks, commands, subtasks, shortest, search, learning, config, seed, seconds)


def load_plan(path: str | Path, scene: Scene | None = None) -> tuple[SubTask, ...]:
    """The sub-tasks of a plan JSON written by ``taskdecomp plan --json``.

    Raises:
        PlanError: the file is not a plan, or names objects the scene lacks.
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as error:
        raise PlanError(f"{path}: not a readable plan JSON ({error})") from error
    if not isinstance(data, dict) or data.get("format") != PLAN_FORMAT:
        raise PlanError(
            f"{path}: field 'format' must be '{PLAN_FORMAT}'; write it with `plan --json`"
        )
    subtasks = tuple(
        SubTask.from_dict(item, f"{path}: subtasks[{i}]")
        for i, item in enumerate(data.get("subtasks", []))
    )
    if not subtasks:
        raise PlanError(f"{path}: the plan has no sub-tasks; write it with `plan --json`")
    if scene is not None:
        check_subtasks(scene, subtasks, f"{path}: sub-task")
    return subtasks
