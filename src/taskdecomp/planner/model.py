"""The TextWorld game as a DFA (Definition 7), on TextWorld's own logic engine.

Holds:
    TextWorldModel -- states (sets of true facts), admissible commands and transitions of a
        TextGame, computed exactly as TextWorld's logic-only env computes them
        (``State.all_applicable_actions`` over the game's knowledge base), memoised by state.
    Transition -- one admissible command and the state it leads to.
    is_navigation, EXCLUDED_VERBS -- how commands are classified.

The planner asks this model rather than stepping ``textworld.start(game.json)`` because the
env also recomputes the winning policy after every command, which costs far more than the
transition itself; ``tests/planner`` checks that both give the same commands and facts.
"""

from __future__ import annotations

from dataclasses import dataclass

from textworld.generator.inform7 import Inform7Game
from textworld.logic import Proposition, State

from taskdecomp.abstraction.game import TextGame

__all__ = ["EXCLUDED_VERBS", "Facts", "TextWorldModel", "Transition", "is_navigation"]

#: Commands the planner never takes: Table A1's look/inventory/examine change nothing, and
#: MiniGrid cannot lock a door or a container again, so 'lock' has no counterpart there.
EXCLUDED_VERBS = ("look", "inventory", "examine", "lock")

Facts = frozenset[Proposition]


def is_navigation(command: str) -> bool:
    """'go east' and the like (the merge drops them)."""
    return command.startswith("go ")


@dataclass(frozen=True)
class Transition:
    command: str
    target: Facts


class TextWorldModel:
    """Admissible commands and their effects for one TextWorld game."""

    def __init__(self, text_game: TextGame) -> None:
        self.text_game = text_game
        self.game = text_game.game
        self._rules = list(self.game.kb.rules.values())
        self._constants = self.game.kb.types.constants_mapping
        self._logic = self.game.kb.logic
        self._inform7 = Inform7Game(self.game)
        # one winning event per zone of the goal room (:mod:`taskdecomp.scene.zones`)
        self._goals = [event.condition for event in self.game.quests[0].win_events]
        self._goal = self._goals[0]
        self.start: Facts = frozenset(self.game.world.state.facts)
        self._transitions: dict[Facts, tuple[Transition, ...]] = {}
        self._cramped: frozenset[str] | None = None

    def transitions(self, facts: Facts) -> tuple[Transition, ...]:
        """The admissible commands from ``facts`` (sorted, without EXCLUDED_VERBS) and where
        each leads."""
        known = self._transitions.get(facts)
        if known is not None:
            return known
        state = State(self._logic, facts)
        actions = list(state.all_applicable_actions(self._rules, self._constants))
        commands = self._inform7.gen_commands_from_actions(actions)
        found: dict[str, Facts] = {}
        for command, action in zip(commands, actions, strict=True):
            if command.split(" ")[0] in EXCLUDED_VERBS or command in found:
                continue
            after = state.copy()
            after.apply(action)
            found[command] = frozenset(after.facts)
        result = tuple(Transition(c, found[c]) for c in sorted(found))
        self._transitions[facts] = result
        return result

    def step(self, facts: Facts, command: str) -> Facts:
        """The state after ``command``; KeyError if it is not admissible there."""
        for transition in self.transitions(facts):
            if transition.command == command:
                return transition.target
        admissible = ", ".join(t.command for t in self.transitions(facts))
        raise KeyError(f"'{command}' is not admissible here; admissible: {admissible}")

    def sets_down_in_the_way(self, facts: Facts, command: str) -> bool:
        """Whether ``command`` drops a thing in a zone where nothing can be set down without
        blocking the way (:func:`taskdecomp.scene.zones.zones_without_drop`): TextWorld admits
        it, the planners never take it (the grounded game has no such drop)."""
        if not command.startswith("drop "):
            return False
        if self._cramped is None:
            from taskdecomp.scene.zones import zones_without_drop

            self._cramped = zones_without_drop(self.text_game.scene)
        return bool(self._cramped) and any(
            f.name == "at"
            and f.arguments[0].name == "P"
            and self.text_game.name_of(f.arguments[1].name) in self._cramped
            for f in facts
        )

    def is_goal(self, facts: Facts) -> bool:
        """Whether the quest's win condition (Definition 8) holds."""
        state = State(self._logic, facts)
        return any(state.is_applicable(goal) for goal in self._goals)

    @property
    def goal_facts(self) -> tuple[Proposition, ...]:
        """The facts every winning event needs (the goal room's zone aside when it has
        several)."""
        common = set(self._goal.preconditions)
        for goal in self._goals[1:]:
            common &= set(goal.preconditions)
        return tuple(f for f in self._goal.preconditions if f in common)

    def readable(self, fact: Proposition) -> str:
        """'on(apple, table)' with the scene's names."""
        args = ", ".join(self.text_game.name_of(v.name) for v in fact.arguments)
        return f"{fact.name}({args})"

    def named_facts(self, facts: Facts) -> frozenset[tuple[str, ...]]:
        """Facts as (predicate, name, ...) tuples in the scene's names."""
        return frozenset(
            (f.name, *(self.text_game.name_of(v.name) for v in f.arguments)) for f in facts
        )
