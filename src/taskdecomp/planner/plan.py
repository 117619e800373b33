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
from typing import TYPE_CHECKING

from taskdecomp import __version__
from taskdecomp.files import read_document
from taskdecomp.planner.qlearning import QLearningConfig
from taskdecomp.planner.search import DEFAULT_BUDGET, SearchResult, require_plan
from taskdecomp.planner.subtasks import PlanError, SubTask, check_subtasks, merge
from taskdecomp.scene.model import Scene
from taskdecomp.task.model import Task

if TYPE_CHECKING:  # TextWorld and the spec's parser load only when a plan is made
    from taskdecomp.ltl.task_spec import TaskSpec
    from taskdecomp.planner.qlearning import QLearningResult

__all__ = ["PLANNERS", "PLAN_FORMAT", "Plan", "load_plan", "make_plan", "planned_tasks"]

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
    #: what carrying the plan out in the simulator changed (:mod:`taskdecomp.planner.execute`)
    repairs: tuple[str, ...] = ()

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
            "repairs": list(self.repairs),
        }

    @classmethod
    def from_dict(
        cls,
        data: dict,
        scene: Scene,
        tasks: tuple[Task, ...],
        spec: TaskSpec | None = None,
    ) -> Plan:
        """The Plan of :meth:`to_dict`'s JSON of A*'s plan (the planner 'optimal') of these
        tasks (as :func:`planned_tasks` gives them) on this scene; its ``to_dict`` is the
        JSON again.

        Raises:
            PlanError: the JSON is not such a plan, or names what the scene lacks.
        """

        def commands(name: str) -> tuple[str, ...]:
            value = data.get(name)
            if not isinstance(value, list) or not all(isinstance(c, str) for c in value):
                raise PlanError(f"plan JSON: '{name}' is not a list of commands")
            return tuple(value)

        if data.get("format") != PLAN_FORMAT or data.get("planner") != "optimal":
            raise PlanError(f"plan JSON: not a {PLAN_FORMAT} plan of the optimal planner")
        asked = [
            {"object": t.object, "support": t.support, "room": t.room, "relation": t.relation}
            for t in tasks
        ]
        if data.get("scene") != scene.name or data.get("tasks") != asked:
            raise PlanError("plan JSON: a plan of another scene or other tasks")
        shortest, plan = commands("shortest_plan"), commands("plan")
        items, repairs = data.get("subtasks"), data.get("repairs", [])
        if not isinstance(repairs, list) or not all(isinstance(r, str) for r in repairs):
            raise PlanError("plan JSON: 'repairs' is not a list of notes")
        if (plan != shortest and not repairs) or not isinstance(items, list):
            raise PlanError("plan JSON: the plan is not the shortest one, or has no sub-tasks")
        subtasks = tuple(
            SubTask.from_dict(item, f"plan JSON: subtasks[{i}]") for i, item in enumerate(items)
        )
        check_subtasks(scene, subtasks, "plan JSON: sub-task")
        search, learned, seconds = data.get("search"), data.get("q_learning"), data.get("seconds")
        states = search.get("states_explored") if isinstance(search, dict) else None
        if not isinstance(states, int) or not isinstance(learned, dict):
            raise PlanError("plan JSON: no 'search.states_explored' or 'q_learning'")
        if not isinstance(seconds, dict) or not all(
            isinstance(v, int | float) for v in seconds.values()
        ):
            raise PlanError("plan JSON: 'seconds' is not a table of timings")
        config, seed = learned.get("config"), learned.get("seed")
        if config != QLearningConfig().as_dict() or not isinstance(seed, int):
            raise PlanError("plan JSON: Q-learning's settings are not the default ones")
        found = SearchResult(shortest, states, float(seconds.get("search", 0.0)))
        return cls(scene, tuple(tasks), plan, subtasks, shortest, found, None,
                   QLearningConfig(), seed, {k: float(v) for k, v in seconds.items()},
                   "optimal", spec, tuple(repairs))  # fmt: skip


#: the planners ``make_plan`` knows: A* on the grounded game (proven shortest; the default),
#: Table A1's Q-learning (its plan when it reaches the goal, else A*'s), and both compared
PLANNERS = ("optimal", "q-learning", "compare")


def planned_tasks(tasks, spec: TaskSpec | None = None) -> tuple[Task, ...]:
    """The tasks a plan is made of: the spec's placements when it is a final-state task,
    its objectives when it is a task with time, else ``tasks``."""
    if spec is not None and spec.reach is not None:
        return tuple(spec.reach)
    if spec is not None:
        return tuple(spec.objectives)
    return tuple(tasks)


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
    check: bool = True,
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

    The plan is carried out in the simulator before it is returned
    (:func:`~taskdecomp.planner.execute.carry_out`: CarryOutError if the robot cannot);
    ``check=False`` returns the text game's plan unchecked (verify reports on it).
    """
    from taskdecomp.planner.execute import carry_out
    from taskdecomp.planner.grounded import GroundedGame, optimal_plan
    from taskdecomp.planner.homes import quest_game

    if planner not in PLANNERS:
        raise PlanError(f"unknown planner '{planner}'; choose one of: {', '.join(PLANNERS)}")
    if learn is not None:  # the older switch: learn=False is the optimal planner alone
        planner = "q-learning" if learn else "optimal"
    temporal = spec is not None and spec.reach is None
    if spec is not None and temporal and planner != "optimal":
        raise PlanError(
            f"{scene.label}: Q-learning plans final-state tasks; the task with time "
            f"'{spec.text}' is planned by the optimal planner (leave out --planner)"
        )
    tasks = planned_tasks(tasks, spec)
    config = config or QLearningConfig()
    seconds = {}
    started = time.perf_counter()
    if temporal and spec is not None:
        from taskdecomp.abstraction.game import build_game
        from taskdecomp.planner.temporal import product_plan

        text_game = build_game(scene, tasks)
        seconds["abstraction"] = time.perf_counter() - started
        search = product_plan(text_game, spec, budget)
    else:
        # the home kept in the cache when it was planned before (no TextWorld loaded)
        grounded = quest_game(scene, tasks)
        seconds["abstraction"] = time.perf_counter() - started
        search = optimal_plan(grounded, budget)
    seconds["search"] = search.seconds
    shortest = require_plan(search, scene.label)
    learning = None
    if planner != "optimal":
        from taskdecomp.planner.model import TextWorldModel
        from taskdecomp.planner.qlearning import q_learning

        learning = q_learning(TextWorldModel(grounded.text_game.full()), config, seed, q_seconds)
        seconds["q_learning"] = learning.seconds
    learned = learning.plan if planner == "q-learning" and learning is not None else None
    commands = learned if learned is not None else shortest
    started = time.perf_counter()
    if temporal:
        from taskdecomp.planner.temporal import TEMPORAL_SKIPPED

        grounded = GroundedGame(text_game, skipped=TEMPORAL_SKIPPED, prune=False)
    repairs: tuple[str, ...] = ()
    if check:
        commands, repairs = carry_out(scene, tasks, spec, commands, grounded)
    seconds["carry_out"] = time.perf_counter() - started
    started = time.perf_counter()
    subtasks = merge(scene, commands)
    seconds["merge"] = time.perf_counter() - started
    return Plan(scene, tasks, commands, subtasks, shortest, search, learning, config, seed,
                seconds, planner, spec, repairs)  # fmt: skip


def load_plan(path: str | Path, scene: Scene | None = None) -> tuple[SubTask, ...]:
    """The sub-tasks of a plan JSON written by ``taskdecomp plan --json``.

    Raises:
        PlanError: the file is not a plan, or names objects the scene lacks.
    """
    path = Path(path)
    data = read_document(path, PLAN_FORMAT, PlanError, "plan", "write it with `plan --json`")
    items = data.get("subtasks", [])
    if not isinstance(items, list):
        raise PlanError(
            f"{path}: field 'subtasks' must be a list of sub-tasks (a sub-task is {{verb, "
            f"object[, target, key]}}), got {'null' if items is None else type(items).__name__}"
            "; write it with `plan --json`"
        )
    subtasks = tuple(
        SubTask.from_dict(item, f"{path}: subtasks[{i}]") for i, item in enumerate(items)
    )
    if not subtasks:
        raise PlanError(f"{path}: the plan has no sub-tasks; write it with `plan --json`")
    if scene is not None:
        check_subtasks(scene, subtasks, f"{path}: sub-task")
    return subtasks
