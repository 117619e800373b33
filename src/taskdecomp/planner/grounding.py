"""The grounding of a text game's rules, kept on disk per content of its world.

Holds:
    ground -- every action of the game's knowledge base that can ever apply (delete-relaxed
        reachability on TextWorld's own matcher), with its Inform7 command and the facts it
        needs and leaves, over the relaxed state's facts in order; read from the cache folder
        when the same world was grounded before, else grounded now and kept there.

The grounding depends on the world's start facts, the rules grounded and the names of the
game's entities (the commands' words), not on the quest: every task on one home shares it.
The key holds those, TextWorld's version and logic files, and the source of the planner and
the abstraction; an entry is read through the checked loader (taskdecomp.cachefile: its key and
sha256) and its shape checked (its facts' names, its actions' fact ids), and
a damaged or foreign one is grounded again and replaced. A cache that cannot be written is
skipped.
"""

from __future__ import annotations

import hashlib
import pickle
from typing import Any

import textworld
from textworld.generator.inform7 import Inform7Game
from textworld.logic import Proposition, State

from taskdecomp.abstraction.default_logic import keep
from taskdecomp.abstraction.game import TextGame, cache_dir
from taskdecomp.abstraction.knowledge import logic_digest
from taskdecomp.cachefile import read_entry
from taskdecomp.files import source_digest

__all__ = ["ground"]

#: (the relaxed state's facts in order, (command, ids of the facts needed, ids of the facts
#: after) for each action in the order of its command)
Grounding = tuple[list[Proposition], list[tuple[str, tuple[int, ...], tuple[int, ...]]]]


def ground(text_game: TextGame, leave_out) -> Grounding:
    """The grounding of ``text_game``'s rules but those of the verbs ``leave_out`` (see the
    module's docstring)."""
    game = text_game.game
    rules = sorted(r for r in game.kb.rules if r.split("/")[0] not in leave_out)
    content = [
        textworld.__version__,
        logic_digest(),
        source_digest("planner", "abstraction"),
        rules,
        sorted(str(f) for f in game.world.state.facts),
        sorted((key, info.name) for key, info in game.infos.items()),
    ]
    key = hashlib.sha256(repr(content).encode()).hexdigest()[:24]
    path = cache_dir() / "grounded" / f"{key}.pickle"
    kept = read_entry(path, key, _parse_grounding)  # the checked loader of every entry
    if kept is not None:
        return kept
    return keep(path, key, _ground(text_game, [game.kb.rules[r] for r in rules]))


def _parse_grounding(payload: bytes) -> Grounding:
    found = _checked(pickle.loads(payload))  # our own cache's file, its digest checked
    if found is None:
        raise ValueError("not a grounding")
    return found


def _ground(text_game: TextGame, rules) -> Grounding:
    """Relaxed reachability: every instance of the rules whose preconditions all hold when
    nothing is ever deleted, each adding its postconditions, until nothing new applies.

    The rules are matched one after another, each on the facts the ones before it added
    (the same fixpoint as matching all on each round's facts: facts are only added), and a
    rule again only once a fact of a predicate it needs is new since it was last matched."""
    game = text_game.game
    constants = game.kb.types.constants_mapping
    relaxed = State(game.kb.logic, list(game.world.state.facts))
    actions: dict[str, Any] = {}
    needs = [{p.name for p in rule.preconditions} for rule in rules]
    added = dict.fromkeys({n for names in needs for n in names}, 1)  # predicate -> when new
    matched = [0] * len(rules)  # rule -> when last matched
    clock = 1
    while any(max(added[n] for n in names) > matched[r] for r, names in enumerate(needs)):
        for r, rule in enumerate(rules):
            if max(added[n] for n in needs[r]) <= matched[r]:
                continue
            clock += 1
            matched[r] = clock
            for action in list(relaxed.all_applicable_actions([rule], constants)):
                if str(action) in actions:
                    continue
                actions[str(action)] = action
                for fact in action.postconditions:
                    if not relaxed.is_fact(fact):
                        relaxed.add_fact(fact)
                        clock += 1
                        added[fact.name] = clock
    facts = sorted(relaxed.facts, key=str)
    index = {fact: i for i, fact in enumerate(facts)}
    ordered = sorted(actions.values(), key=str)
    commands = Inform7Game(game).gen_commands_from_actions(ordered)
    # one command text can name several actions ('go east' from each room): keep them all
    pairs = sorted(zip(commands, ordered, strict=True), key=lambda p: p[0])
    return facts, [
        (
            command,
            tuple(sorted(index[f] for f in set(action.preconditions))),
            tuple(sorted(index[f] for f in set(action.postconditions))),
        )
        for command, action in pairs
    ]


def _checked(found: object) -> Grounding | None:
    """``found`` if it has the shape of a grounding, else None."""
    if not (isinstance(found, tuple) and len(found) == 2):
        return None
    facts, actions = found
    if not (isinstance(facts, list) and all(isinstance(f, Proposition) for f in facts)):
        return None
    if not isinstance(actions, list):
        return None
    n = len(facts)
    for item in actions:
        if not (isinstance(item, tuple) and len(item) == 3 and isinstance(item[0], str)):
            return None
        if not all(isinstance(i, int) and 0 <= i < n for i in (*item[1], *item[2])):
            return None
    return found
