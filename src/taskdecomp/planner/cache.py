"""Plans kept on disk, keyed by what made them.

Holds:
    cached_plan -- the plan JSON of a scene and tasks, read from the cache or planned now and
        written there; the key covers the scene's and tasks' content, the Q-learning seed and
        the source of the planner and the abstraction, so changed code plans again.
    cached_subtasks -- the sub-tasks of that plan.
"""

from __future__ import annotations

import hashlib
import json

from taskdecomp.abstraction.game import cache_dir, content_key
from taskdecomp.files import safe_slug, source_digest, write_json
from taskdecomp.planner.plan import PLAN_FORMAT, make_plan
from taskdecomp.planner.subtasks import SubTask
from taskdecomp.scene.model import Scene
from taskdecomp.spec.task_spec import TaskSpec
from taskdecomp.task.model import Task

__all__ = ["cached_plan", "cached_subtasks"]


def cached_plan(
    scene: Scene,
    tasks: tuple[Task, ...],
    seed: int = 1,
    planner: str = "optimal",
    spec: TaskSpec | None = None,
) -> dict:
    """The plan JSON (``taskdecomp-plan/1``) of the tasks (or of a task with time), planned
    once per key (the Q-learning seed matters only to the planner 'q-learning')."""
    key = f"{content_key(scene, tasks)}-{source_digest('planner', 'abstraction', 'spec')[:12]}"
    if spec is not None:
        key += "-" + hashlib.sha256(spec.text.encode()).hexdigest()[:12]
    which = f"q-learning-seed{seed}" if planner == "q-learning" else planner
    path = cache_dir() / "plans" / f"{safe_slug(scene.name)}-{key}-{which}.json"
    if path.is_file():
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError):
            data = None  # a damaged entry is planned again and replaced
        if isinstance(data, dict) and data.get("format") == PLAN_FORMAT:
            return data
    data = make_plan(scene, tasks, seed=seed, planner=planner, spec=spec).to_dict()
    write_json(path, data, indent=1)
    return data


def cached_subtasks(
    scene: Scene,
    tasks: tuple[Task, ...],
    seed: int = 1,
    planner: str = "optimal",
    spec: TaskSpec | None = None,
) -> tuple[SubTask, ...]:
    """The sub-tasks of :func:`cached_plan`'s plan."""
    data = cached_plan(scene, tasks, seed, planner, spec)
    return tuple(
        SubTask.from_dict(item, f"cached plan: subtasks[{i}]")
        for i, item in enumerate(data["subtasks"])
    )
