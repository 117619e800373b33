"""Reward machines (Toro Icarte et al. 2018, 2022): the plan's sub-tasks and the task's
automaton as a machine with Algorithm 1's rewards on its edges.

Holds:
    RewardMachine -- states 0..n (sub-tasks done), ``n + 1`` (the task accepted) and ``n + 2``
        (its constraint broken); events are letters: one per distinct sub-task rule (its
        completion), ``accept`` and ``violate``; edges carry Algorithm 1's reward.
    read_reward_machine -- the text format back (edges and terminal states), for checking.

The machine's edges from state t (t sub-tasks done): the task accepted -> n + 1 with 100;
its constraint broken -> n + 2 with 0; sub-task t + 1 completed -> t + 1 with
``10 / (n - t)`` (Algorithm 1's reward for it, 0 for the last, whose 100 is the goal's);
else a loop with 0. Run on the labelling read from the simulator before and after each step
(the letters of the sub-task rules the step satisfies, ``g`` and ``v``), times MiniGrid's time
factor, this machine pays exactly what ``SubTaskReward(env, subtasks, "dense", shield=False)``
pays, step for step, its state the wrapper's ``subtasks_done`` until the task ends (tested
on every bundled scene): Algorithm 1's dense reward is this reward machine, and
:class:`~taskdecomp.reward.wrapper.SubTaskReward` is the one wrapper that pays it.

``to_text`` writes the format of the authors' public code (``reward_machines/*.txt``): the
initial state, the list of terminal states, then one ``(u1, u2, 'dnf', ConstantRewardFunction(r))``
per edge, each proposition one letter; each edge's comment says what its letter means.
"""

from __future__ import annotations

import ast
import re
import string
from dataclasses import dataclass

from taskdecomp.planner.subtasks import SubTask
from taskdecomp.reward.rules import subtask_reward
from taskdecomp.reward.wrapper import RewardError

__all__ = ["RewardMachine", "read_reward_machine"]


@dataclass(frozen=True)
class RewardMachine:
    """Edges ``(u1, u2, dnf, reward)``; ``events`` letter -> what it means."""

    subtasks: tuple[SubTask, ...]
    events: dict[str, str]
    letter_of: tuple[str, ...]  # per sub-task: its event's letter
    edges: tuple[tuple[int, int, str, float], ...]

    @property
    def accept(self) -> int:
        return len(self.subtasks) + 1

    @property
    def violate(self) -> int:
        return len(self.subtasks) + 2

    @classmethod
    def of(cls, subtasks) -> RewardMachine:
        """The machine of a sub-task list (see the module docstring).

        Raises:
            RewardError: no sub-tasks, or more distinct rules than letters.
        """
        subtasks = tuple(subtasks)
        if not subtasks:
            raise RewardError("a reward machine needs sub-tasks; plan the task first")
        letters = [c for c in string.ascii_lowercase if c not in "gv"]
        events: dict[str, str] = {}
        by_rule: dict[SubTask, str] = {}
        for sub in subtasks:
            if sub not in by_rule:
                if len(by_rule) == len(letters):
                    raise RewardError(f"more than {len(letters)} distinct sub-tasks to name")
                by_rule[sub] = letters[len(by_rule)]
                events[by_rule[sub]] = sub.text
        events["g"], events["v"] = "the task is accepted", "the task's constraint is broken"
        n = len(subtasks)
        edges: list[tuple[int, int, str, float]] = []
        for t in range(n + 1):
            edges.append((t, n + 1, "g", 100.0))
            edges.append((t, n + 2, "v&!g", 0.0))
            if t < n:
                e = by_rule[subtasks[t]]
                reward = subtask_reward(t + 1, n) if t + 1 < n else 0.0
                edges.append((t, t + 1, f"{e}&!g&!v", reward))
                edges.append((t, t, f"!{e}&!g&!v", 0.0))
            else:
                edges.append((t, t, "!g&!v", 0.0))
        return cls(subtasks, events, tuple(by_rule[s] for s in subtasks), tuple(edges))

    def step(self, u: int, true: set[str]) -> tuple[int, float]:
        """The next state and the edge's reward for the letters ``true``."""
        for u1, u2, dnf, reward in self.edges:
            if u1 == u and _holds(dnf, true):
                return u2, reward
        return u, 0.0  # a terminal state

    def to_text(self) -> str:
        lines = ["0  # initial state", f"[{self.accept}, {self.violate}]  # terminal states"]
        for u1, u2, dnf, reward in self.edges:
            said = "; ".join(f"{c}: {self.events[c]}" for c in sorted(set(dnf) & set(self.events)))
            lines.append(f"({u1},{u2},'{dnf}',ConstantRewardFunction({float(reward)!r}))  # {said}")
        return "\n".join(lines) + "\n"


def _holds(dnf: str, true: set[str]) -> bool:
    return any(
        all(
            (lit[1:] not in true) if lit.startswith("!") else (lit in true)
            for lit in clause.split("&")
        )  # fmt: skip
        for clause in dnf.split("|")
    )


_EDGE = re.compile(r"\((\d+),(\d+),'([^']*)',ConstantRewardFunction\(([-0-9.e+]+)\)\)")


def read_reward_machine(text: str) -> tuple[int, list[int], list[tuple[int, int, str, float]]]:
    """(initial state, terminal states, edges) of a reward machine in the text format."""
    lines = [line.split("#")[0].strip() for line in text.splitlines()]
    lines = [line for line in lines if line]
    initial, terminal = int(lines[0]), list(ast.literal_eval(lines[1]))
    edges = []
    for line in lines[2:]:
        match = _EDGE.fullmatch(line.replace(" ", ""))
        if match is None:
            raise ValueError(f"not an edge: {line!r}")
        u1, u2, dnf, reward = match.groups()
        edges.append((int(u1), int(u2), dnf, float(reward)))
    return initial, terminal, edges
