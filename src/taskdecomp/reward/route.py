"""The route of a plan on the map: where the robot walks for each sub-task.

Holds:
    plan_route -- the plan's commands carried out in the simulator from a start direction,
        stepped through the sub-task reward (the same wrapper training uses), so that each
        step is told the sub-task in progress and each sub-task the cell where it is done;
        a :class:`~taskdecomp.scene.picture.Route` for ``taskdecomp show --plan``.
"""

from __future__ import annotations

from typing import Any

from taskdecomp.abstraction.realize import realize
from taskdecomp.planner.subtasks import SubTask
from taskdecomp.reward.wrapper import SubTaskReward
from taskdecomp.scene.geometry import as_cell
from taskdecomp.scene.model import Scene
from taskdecomp.scene.picture import Route
from taskdecomp.simulator.env import SceneEnv

__all__ = ["plan_route"]


def plan_route(
    scene: Scene,
    commands: tuple[str, ...],
    subtasks: tuple[SubTask, ...],
    seed: int,
    task=None,
    spec=None,
) -> Route:
    """The cells walked from the start of ``reset(seed)`` and the sub-task in progress at
    each; the robot's cell and the cell it faces where each sub-task is done (the task, or
    the task with time ``spec``, sets when the episode ends)."""
    walker = SceneEnv(scene=scene, task=task, spec=spec)
    walker.reset(seed=seed)
    actions = [action for command in commands for action in realize(walker, command)]
    env = SubTaskReward(SceneEnv(scene=scene, task=task, spec=spec), subtasks, reward="dense")
    _, info = env.reset(seed=seed)
    core: Any = env.unwrapped
    cells, stages = [as_cell(core.agent_pos)], [0]
    done_at = []
    for action in actions:
        stage = info["subtask_index"]
        _, _, _, _, info = env.step(action)
        cells.append(as_cell(core.agent_pos))
        stages.append(stage)
        if info["subtask_index"] > stage:
            done_at.append((as_cell(core.agent_pos), as_cell(core.front_pos)))
    texts = tuple(s.text for s in subtasks)
    return Route(tuple(cells), tuple(stages), tuple(done_at[: len(texts)]), texts)
