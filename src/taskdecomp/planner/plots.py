"""Q-learning's curves, as the paper's Figures 3 and 5.

Holds:
    plot_learning -- moves per episode and the exploration rate over episodes, to a PNG.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

from taskdecomp.planner.plan import Plan

__all__ = ["plot_learning"]


def plot_learning(plan: Plan, path: Path) -> None:
    """Two panels sharing the episode axis: moves per episode, exploration rate."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    learning = plan.learning
    if learning is None:
        raise ValueError("the plan was made without Q-learning: nothing to plot")
    episodes = range(1, len(learning.moves) + 1)
    figure, (moves, exploration) = plt.subplots(2, 1, sharex=True, figsize=(8, 5.4),
                                                layout="constrained")  # fmt: skip
    moves.plot(episodes, learning.moves, linewidth=0.8, color="tab:blue")
    moves.axhline(len(plan.shortest), color="tab:green", linestyle="--", linewidth=1,
                  label=f"shortest plan ({len(plan.shortest)})")  # fmt: skip
    moves.set_ylabel("moves per episode")
    moves.set_yscale("log")
    figure.legend(loc="outside lower center", fontsize=8, frameon=False)  # off the data
    exploration.plot(episodes, learning.exploration, color="tab:orange")
    exploration.set_ylabel("exploration rate")
    exploration.set_xlabel("episode")
    tasks = "; ".join(task.mission for task in plan.tasks)
    title = textwrap.fill(f"RL-TextWorld on {plan.scene.name}: {tasks}", 90)
    figure.suptitle(title, fontsize=10)
    figure.savefig(path, format="png", dpi=100)  # 800 pixels wide, the docs' column
    plt.close(figure)
