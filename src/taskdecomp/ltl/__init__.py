"""Task specs with time: LTLf formulas over a scene's propositions and their automata."""

from taskdecomp.ltl.automaton import TaskAutomaton, compile_formula, holds_on
from taskdecomp.ltl.formula import Atom, Formula, SpecError, check_formula, parse_formula
from taskdecomp.ltl.task_spec import (
    TaskSpec,
    make_spec,
    resolve_task,
    scene_spec,
    spec_of_tasks,
)

__all__ = [
    "Atom",
    "Formula",
    "SpecError",
    "TaskAutomaton",
    "TaskSpec",
    "check_formula",
    "compile_formula",
    "holds_on",
    "make_spec",
    "parse_formula",
    "resolve_task",
    "scene_spec",
    "spec_of_tasks",
]
