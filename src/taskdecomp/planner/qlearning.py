"""RL-TextWorld (Section 2.6): tabular Q-learning over the TextWorld game, Table A1's settings.

Holds:
    QLearningConfig -- Table A1 (5 epochs x 150 episodes, min_expl 0.05, expl_decay_rate
        0.004, gamma 0.9, learning rate 0.8, at most 400 steps an episode).
    QLearningResult -- the greedy plan after training and the curves of the paper's
        Figures 3 and 5 (moves and exploration per episode).
    q_learning -- train and read off the greedy plan.

A state is the set of true facts; the actions are the admissible commands without
look/inventory/examine (and lock, which MiniGrid lacks). It learns on TextWorld's rules, as the
paper's RL-TextWorld did, which let any thing be taken from a holder; MiniGrid takes the top
of its stack only (:mod:`taskdecomp.planner.stacks`), so the greedy plan is read off with the
stacks: the best command they allow (a plan that took the book from under the remote would
be one the robot cannot carry out), never a drop where it would block the way, and never a
'close' (no shortest plan needs one, :mod:`taskdecomp.planner.search`; the grounded game the
plan is checked on has none). The goal pays 100 + 100/n, n the steps the episode took
(Definition 8); every other step pays 0.
Exploration decays per episode as max(min_expl, exp(-expl_decay_rate * episode)): the paper's
appendix says the rate was chosen so that exploration reaches min_expl by the end of
training, and exp(-0.004 * 749) is 0.050.
"""

from __future__ import annotations

import math
import random
import time
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING

from taskdecomp.planner.stacks import Stacks

if TYPE_CHECKING:  # annotations only: importing Q-learning loads no TextWorld
    from taskdecomp.planner.model import Facts, TextWorldModel

__all__ = ["QLearningConfig", "QLearningResult", "q_learning"]


@dataclass(frozen=True)
class QLearningConfig:
    """Table A1 of the paper."""

    max_epochs: int = 5
    """epochs of training; an epoch is max_episodes episodes"""
    max_episodes: int = 150
    """episodes per epoch"""
    min_exploration: float = 0.05
    """floor of the exploration rate (min_expl)"""
    exploration_decay: float = 0.004
    """expl_decay_rate: exploration = max(min_exploration, exp(-rate * episode))"""
    gamma: float = 0.9
    """discount"""
    learning_rate: float = 0.8
    """step size of the Q update"""
    max_steps: int = 400
    """steps at most per episode"""

    def exploration(self, episode: int) -> float:
        return max(self.min_exploration, math.exp(-self.exploration_decay * episode))

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass
class QLearningResult:
    plan: tuple[str, ...] | None
    moves: list[int] = field(default_factory=list)
    exploration: list[float] = field(default_factory=list)
    won: list[bool] = field(default_factory=list)
    seconds: float = 0.0
    states_visited: int = 0
    #: the wall-clock budget ran out before Table A1's episodes were done
    out_of_time: bool = False

    @property
    def length(self) -> int | None:
        return None if self.plan is None else len(self.plan)


def q_learning(
    model: TextWorldModel,
    config: QLearningConfig | None = None,
    seed: int = 1,
    seconds: float | None = None,
) -> QLearningResult:
    """Train a Q-table on the game and return the greedy plan; same seed, same result.
    ``seconds`` bounds the wall-clock time: the episodes stop there (``out_of_time``), and
    the greedy plan is read off the table as it is."""
    config = config or QLearningConfig()
    rng = random.Random(seed)
    q: dict[Facts, dict[str, float]] = {}
    result = QLearningResult(plan=None)
    started = time.perf_counter()
    for episode in range(config.max_epochs * config.max_episodes):
        if seconds is not None and time.perf_counter() - started > seconds:
            result.out_of_time = True
            break
        epsilon = config.exploration(episode)
        facts, won, steps = model.start, False, 0
        for steps in range(1, config.max_steps + 1):  # noqa: B007 (steps is read after the loop)
            transitions = model.transitions(facts)
            if not transitions:
                break
            values = q.setdefault(facts, {t.command: 0.0 for t in transitions})
            if rng.random() < epsilon:
                chosen = rng.choice(transitions)
            else:
                best = max(values.values())
                chosen = rng.choice([t for t in transitions if values[t.command] == best])
            target_facts = chosen.target
            if model.is_goal(target_facts):
                target = 100.0 + 100.0 / steps
                won = True
            else:
                following = q.get(target_facts)
                target = config.gamma * (max(following.values()) if following else 0.0)
            value = values[chosen.command]
            values[chosen.command] = value + config.learning_rate * (target - value)
            facts = target_facts
            if won:
                break
        result.moves.append(steps)
        result.exploration.append(epsilon)
        result.won.append(won)
    result.seconds = time.perf_counter() - started
    result.states_visited = len(q)
    result.plan = _greedy_plan(model, q, config.max_steps)
    return result


def _greedy_plan(
    model: TextWorldModel, q: dict[Facts, dict[str, float]], max_steps: int
) -> tuple[str, ...] | None:
    """Follow the best command the holders' stacks allow from the start, no 'close' and no
    drop in the way (ties: alphabetically first); None if the policy loops, leaves the
    learned states or runs past max_steps."""
    stacks = Stacks(model.text_game.scene, [])
    facts, order = model.start, stacks.start
    seen = {(facts, order)}
    plan: list[str] = []
    while not model.is_goal(facts):
        values = {
            c: v
            for c, v in q.get(facts, {}).items()
            if stacks.allows(order, c)
            and not model.sets_down_in_the_way(facts, c)
            and not c.startswith("close ")
        }
        if not values or len(plan) >= max_steps:
            return None
        best = max(values.values())
        command = min(c for c, v in values.items() if v == best)
        facts, order = model.step(facts, command), stacks.after(order, command)
        if (facts, order) in seen:
            return None
        seen.add((facts, order))
        plan.append(command)
    return tuple(plan)
