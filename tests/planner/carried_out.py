"""A plan checked in TextWorld's own model, for the planner tests: :func:`carry_out`."""

from __future__ import annotations

from taskdecomp.planner import TextWorldModel
from taskdecomp.planner.stacks import Stacks


def carry_out(text_game, plan) -> bool:
    """Whether every command of ``plan`` is admissible in TextWorld's own model, takes from a
    holder's top only and sets nothing down in the way, and the plan ends in the goal."""
    model = TextWorldModel(text_game)
    stacks = Stacks(text_game.scene, [])
    facts, order = model.start, stacks.start
    for command in plan:
        if command not in {t.command for t in model.transitions(facts)}:
            return False
        if not stacks.allows(order, command) or model.sets_down_in_the_way(facts, command):
            return False
        facts, order = model.step(facts, command), stacks.after(order, command)
    return model.is_goal(facts)
