"""The TextWorld game of a scene as PDDL, for any classical planner.

Holds:
    domain_text -- the knowledge base's rules the planner takes (all but close, lock, look,
        inventory, examine, eat), as STRIPS actions with TextWorld's types.
    problem_text -- the game's objects, facts and goal.
    write_pddl -- both into a folder as domain.pddl and problem.pddl (written whole or not).

A rule's precondition marked ``$`` in TextWorld's files holds before and after it, so it is a
precondition and not a delete; every other precondition is deleted, and the postconditions
that were not preconditions are added. Names become PDDL names: ``go/east`` -> ``go-east``,
``r'`` -> ``?r2``; the player and the inventory are the constants ``P`` and ``I``.
"""

from __future__ import annotations

import functools
from pathlib import Path

from taskdecomp.abstraction.game import build_game
from taskdecomp.files import write_atomically
from taskdecomp.planner.grounded import SKIPPED_VERBS
from taskdecomp.scene.model import Scene
from taskdecomp.task.model import Task

__all__ = ["PDDL_FILES", "domain_text", "problem_text", "write_pddl"]

CONSTANTS = ("P", "I")


def _name(text: str) -> str:
    return text.replace("/", "-").replace("'", "2").replace("_", "-").lower()


def _type(name: str) -> str:
    return f"t-{name.lower()}"


def _variable(name: str) -> str:
    return name if name in CONSTANTS else "?" + _name(name)


def _atom(proposition) -> str:
    """A Predicate (over placeholders) or a Proposition (over variables) as a PDDL atom."""
    terms = (
        getattr(proposition, "parameters", None) or getattr(proposition, "arguments", None) or ()
    )
    args = " ".join(_variable(a.name) for a in terms)
    return f"({_name(proposition.name)}{' ' + args if args else ''})"


def domain_text(game) -> str:
    kb = game.kb
    types = kb.types
    lines = [
        "(define (domain taskdecomp)",
        "  (:requirements :strips :typing :disjunctive-preconditions)",
        "  (:types",
    ]
    for name in types.types:
        parents = [p for p in types.get_ancestors(name) if p != name]
        lines.append(f"    {_type(name)} - {_type(parents[0]) if parents else 'entity'}")
    lines.append("    entity")  # last, so it is of PDDL's root type object
    lines.append("  )")
    lines.append(f"  (:constants {' '.join(f'{c} - {_type(c)}' for c in CONSTANTS)})")
    arities: dict[str, int] = {}
    for signature in kb.logic.predicates:
        arities[_name(signature.name)] = len(signature.types)
    lines.append("  (:predicates")
    for name, arity in sorted(arities.items()):
        params = " ".join(f"?a{i} - entity" for i in range(arity))
        lines.append(f"    ({name}{' ' + params if params else ''})")
    lines.append("  )")
    for rule in sorted(kb.rules.values(), key=lambda r: r.name):
        if rule.name.split("/")[0] in SKIPPED_VERBS:
            continue
        params = " ".join(
            f"?{_name(p.name)} - {_type(p.type)}"
            for p in rule.placeholders
            if p.name not in CONSTANTS
        )
        pre, post = list(rule.preconditions), list(rule.postconditions)
        effects = [_atom(p) for p in post if p not in pre]
        effects += [f"(not {_atom(p)})" for p in pre if p not in post]
        lines += [
            f"  (:action {_name(rule.name)}",
            f"    :parameters ({params})",
            f"    :precondition (and {' '.join(_atom(p) for p in pre)})",
            f"    :effect (and {' '.join(effects)}))",
        ]
    lines.append(")")
    return "\n".join(lines) + "\n"


def problem_text(game, name: str) -> str:
    variables = sorted(
        (v for v in game.world.state.variables if v.name not in CONSTANTS), key=lambda v: v.name
    )
    facts = sorted(game.world.state.facts, key=str)
    events = [event.condition.preconditions for event in game.quests[0].win_events]
    goal = [f for f in events[0] if all(f in other for other in events[1:])]
    # the goal room cut into zones: in any of them
    anywhere = [f for event in events for f in event if f not in goal]
    lines = [
        f"; {name}",
        "; "
        + ", ".join(
            f"{_name(k)} = {game.infos[k].name}" for k in sorted(game.infos) if game.infos[k].name
        ),
        "(define (problem taskdecomp-task)",
        "  (:domain taskdecomp)",
        "  (:objects " + " ".join(f"{_name(v.name)} - {_type(v.type)}" for v in variables) + ")",
        "  (:init " + " ".join(_atom(f).replace("?", "") for f in facts) + ")",
        "  (:goal (and "
        + " ".join(_atom(f).replace("?", "") for f in goal)
        + (
            " (or " + " ".join(_atom(f).replace("?", "") for f in anywhere) + ")"
            if anywhere
            else ""
        )
        + "))",
        ")",
    ]
    return "\n".join(lines) + "\n"


#: the files write_pddl writes in its folder
PDDL_FILES = ("domain.pddl", "problem.pddl")


def _write_text(path: Path, text: str) -> None:
    path.write_text(text)


def write_pddl(scene: Scene, tasks, folder: Path, overwrite: bool = True) -> tuple[Path, Path]:
    """domain.pddl and problem.pddl of the scene's game for ``tasks`` in ``folder`` (without
    ``overwrite``, neither replaces an existing file)."""
    game = build_game(scene, tuple(tasks)).game
    tasks_text = "; ".join(t.mission for t in tasks if isinstance(t, Task))
    domain, problem = (Path(folder) / name for name in PDDL_FILES)
    texts = domain_text(game), problem_text(game, f"{scene.label}, {tasks_text}")
    for path, text in zip((domain, problem), texts, strict=True):
        write_atomically(path, functools.partial(_write_text, text=text), overwrite)
    return domain, problem
