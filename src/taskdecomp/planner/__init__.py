"""The planner: Q-learning (Table A1) and an exact search on the TextWorld game, and the merge
of the plan into sub-tasks.

The names below are imported when first used (PEP 562), so importing one module of the
package (``planner.subtasks``, ``planner.cache``) loads neither TextWorld nor the search.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from taskdecomp.abstraction.commands import parse_game_command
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

#: name -> the module that defines it
_WHERE = {
    "parse_game_command": "taskdecomp.abstraction.commands",
    "TextWorldModel": "taskdecomp.planner.model",
    "Plan": "taskdecomp.planner.plan",
    "load_plan": "taskdecomp.planner.plan",
    "make_plan": "taskdecomp.planner.plan",
    "QLearningConfig": "taskdecomp.planner.qlearning",
    "QLearningResult": "taskdecomp.planner.qlearning",
    "q_learning": "taskdecomp.planner.qlearning",
    "ImpossibleTaskError": "taskdecomp.planner.search",
    "SearchBudgetError": "taskdecomp.planner.search",
    "SearchResult": "taskdecomp.planner.search",
    "shortest_plan": "taskdecomp.planner.search",
    "PlanError": "taskdecomp.planner.subtasks",
    "SubTask": "taskdecomp.planner.subtasks",
    "merge": "taskdecomp.planner.subtasks",
}


def __getattr__(name: str):
    if name in _WHERE:
        value = getattr(importlib.import_module(_WHERE[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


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
    "parse_game_command",
    "q_learning",
    "shortest_plan",
]
