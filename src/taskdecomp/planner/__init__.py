"""The planner: Q-learning (Table A1) and an exact search on the TextWorld game, and the merge
of the plan into sub-tasks."""

from taskdecomp.abstraction.commands import parse_command
from taskdecomp.planner.model import TextWorldModel
from taskdecomp.planner.plan import Plan, load_plan, make_plan
from taskdecomp.planner.qlearning import QLearningConfig, QLearningResult, q_learning
from taskdecomp.planner.search import (
    ImpossibleTaskError,
    SearchBudgetError,
    SearchResult,
    shortest_plan,
)
from taskdecomp.planner.subtasks import PlanError, SubTask, merge

__all__ = [
    "ImpossibleTaskError",
    "Plan",
    "PlanError",
    "QLearningConfig",
    "QLearningResult",
    "SearchBudgetError",
    "SearchResult",
    "SubTask",
    "TextWorldModel",
    "load_plan",
    "make_plan",
    "merge",
    "parse_command",
    "q_learning",
    "shortest_plan",
]
