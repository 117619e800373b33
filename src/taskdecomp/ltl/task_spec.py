"""A task with time, checked against its scene: the formula, its automaton, its objectives.

Holds:
    TaskSpec -- the text, the formula, its DFA, the placements it asks for (for the TextWorld
        quest), and whether it is the paper's kind of task (a final state).
    make_spec -- text -> a checked TaskSpec; an unsatisfiable formula refused.
    spec_of_tasks -- today's tasks as the special case ``F(goal)``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from taskdecomp.ltl.automaton import TaskAutomaton, compile_formula
from taskdecomp.ltl.formula import (
    And,
    Atom,
    Formula,
    SpecError,
    Temporal,
    check_formula,
    parse_formula,
    signed_atoms,
)
from taskdecomp.scene.model import Scene
from taskdecomp.task.model import Task, TaskError, make_task

__all__ = ["TaskSpec", "make_spec", "resolve_task", "scene_spec", "spec_of_tasks"]


@dataclass(frozen=True)
class TaskSpec:
    """An LTLf task over a scene.

    Attributes:
        text: the formula as written back (canonical spacing), the mission.
        formula: its tree.
        automaton: its minimal DFA.
        objectives: the placements (``on``/``in`` atoms not under a negation) as Tasks, for
            the TextWorld quest and the parts of the pipeline that name a task.
        reach: when the spec is ``F`` of a conjunction of placements and one ``at``: those
            Tasks (the paper's final-state task), else None.
    """

    text: str
    formula: Formula = field(compare=False)
    automaton: TaskAutomaton = field(compare=False, repr=False)
    objectives: tuple[Task, ...] = field(compare=False)
    reach: tuple[Task, ...] | None = field(compare=False, default=None)

    @property
    def mission(self) -> str:
        return self.text

    @property
    def constrained(self) -> bool:
        """Whether some prefix can never be accepted (a constraint the shield keeps)."""
        return self.automaton.dead is not None


def make_spec(scene: Scene, text: str) -> TaskSpec:
    """Parse, check and compile a spec.

    Raises:
        SpecError: a syntax error, an unknown proposition or name (naming its column), or a
            formula no trace satisfies.
    """
    formula = parse_formula(text)
    check_formula(scene, formula, text)
    automaton = compile_formula(formula)
    if automaton.distance[0] is None:
        raise SpecError(
            f"{scene.label}: the spec {text!r} is unsatisfiable: no sequence of states "
            "satisfies it, whatever the scene"
        )
    return _spec(scene, formula, automaton)


def _spec(scene: Scene, formula: Formula, automaton: TaskAutomaton) -> TaskSpec:
    positive = [atom for atom, negated in signed_atoms(formula) if not negated]
    objectives = []
    for atom in positive:
        if atom.predicate in ("on", "in"):
            thing, holder = atom.args
            task = Task(thing, holder, _room(scene, holder), atom.predicate)
            if task not in objectives:
                objectives.append(task)
    return TaskSpec(str(formula), formula, automaton, tuple(objectives), _reach(scene, formula))


def _reach(scene: Scene, formula: Formula) -> tuple[Task, ...] | None:
    """The Tasks of ``F(on(o1, s1) & ... & at(room))`` (the room the last holder's), else
    None."""
    if not (isinstance(formula, Temporal) and formula.op == "F"):
        return None
    parts: list[Formula] = []
    stack = [formula.right]
    while stack:
        f = stack.pop()
        if isinstance(f, And):
            stack += [f.right, f.left]
        else:
            parts.append(f)
    if not all(isinstance(p, Atom) for p in parts):
        return None
    places = [p for p in parts if isinstance(p, Atom) and p.predicate in ("on", "in")]
    rooms = [p.args[0] for p in parts if isinstance(p, Atom) and p.predicate == "at"]
    if not places or len(rooms) != 1 or len(places) + 1 != len(parts):
        return None
    things = [p.args[0] for p in places]
    if len(set(things)) != len(things):
        return None
    try:
        tasks = [make_task(scene, p.args[0], p.args[1], _room(scene, p.args[1])) for p in places]
    except TaskError:  # a placement true at the start: not the paper's kind of task
        return None
    if tasks[-1].room != rooms[0]:
        return None
    return tuple(tasks)


def _room(scene: Scene, holder: str) -> str:
    return scene.room_of(scene.object(holder).cell) or ""


def spec_of_tasks(scene: Scene, tasks) -> TaskSpec:
    """``F(on(o, s) & ... & at(room))``: today's tasks (Definition 8) as a spec."""
    tasks = tuple(tasks)
    if not tasks:
        raise SpecError(f"{scene.label}: no task to write as a spec")
    parts = [f"{t.relation}({t.object}, {t.support})" for t in tasks]
    parts.append(f"at({tasks[-1].room})")
    return make_spec(scene, f"F({' & '.join(parts)})")


def resolve_task(scene: Scene, task, spec) -> tuple[Task, TaskSpec | None]:
    """(the Task, the TaskSpec or None) of a task (a Task, words, or None: the scene's) and a
    spec (a TaskSpec, a formula, or None). Words with order or constraints ("... without
    opening the fridge") become a spec; with a spec the Task is its last placement (the
    parts that name one task read it).

    Raises:
        TaskError / SpecError: words or a formula that do not fit the scene.
    """
    from taskdecomp.task.text import parse_command, task_of

    if spec is None and task is None and scene.spec is not None:
        spec = scene_spec(scene)
    if spec is None and task is None and len(scene.objectives) > 1:
        from taskdecomp.task.model import default_tasks

        spec = spec_of_tasks(scene, default_tasks(scene))  # all of them, one final state
    if isinstance(spec, str):
        spec = make_spec(scene, spec)
    if spec is None and isinstance(task, str):
        reading = parse_command(scene, task)
        if reading.spec_text is not None:
            spec, task = make_spec(scene, reading.spec_text), None
    if spec is not None and task is None:
        if not spec.objectives and scene.task is None:
            raise SpecError(
                f"{scene.label}: the spec '{spec.text}' places nothing (no on(...) or "
                "in(...)): this version trains and verifies tasks that place at least one thing"
            )
        task = spec.objectives[-1] if spec.objectives else None
    return task_of(scene, task), spec


def scene_spec(scene: Scene) -> TaskSpec | None:
    """The scene file's ``spec:``, checked (None when it has none).

    Raises:
        SpecError: naming the file, the line and the field.
    """
    if scene.spec is None:
        return None
    try:
        return make_spec(scene, scene.spec)
    except SpecError as error:
        message = str(error).removeprefix(f"{scene.label}: ")
        raise SpecError(f"{scene.label}: line {scene.spec_line}, field 'spec': {message}") from None
