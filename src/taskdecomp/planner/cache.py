"""Plans kept on disk, keyed by what made them.

Holds:
    plan_key -- the key of a plan: the scene's content (every field of the loaded Scene), the
        tasks, the spec's text, the planner (and Q-learning's seed for its plans), the source
        of the planner, the abstraction and what they read (scene, spec, simulator) and
        TextWorld's version and logic files; changed code or data plans again.
    cached_plan -- the plan JSON of a scene and tasks, read from the cache or planned now and
        written there.
    cached_subtasks -- the sub-tasks of that plan.
    optimal_plan_cached -- the CLI's: A*'s Plan read from the cache (TextWorld not loaded, no
        game built) or made now and written there.

Entries are read through :func:`taskdecomp.cachefile.read_entry` (their key and digest) with
checks (the format, the scene and tasks, the commands, the sub-tasks against the scene): a
damaged or foreign entry is planned again and replaced, never trusted. A cache that cannot
be written is skipped: the plan is still returned.
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import importlib.util
import json
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from taskdecomp.cachefile import cache_root, read_entry, write_entry
from taskdecomp.errors import TaskdecompError
from taskdecomp.files import safe_slug, source_digest
from taskdecomp.planner.plan import PLAN_FORMAT, Plan, make_plan, planned_tasks
from taskdecomp.planner.search import DEFAULT_BUDGET
from taskdecomp.planner.subtasks import PlanError, SubTask, check_subtasks
from taskdecomp.scene.model import Scene
from taskdecomp.task.model import Task

if TYPE_CHECKING:
    from taskdecomp.ltl.task_spec import TaskSpec

__all__ = ["cached_plan", "cached_subtasks", "optimal_plan_cached", "plan_key"]

#: the packages whose source a plan depends on
CODE = ("abstraction", "planner", "scene", "simulator", "spec")


def _canonical(value: Any) -> Any:
    """A JSON value of ``value`` that is the same in every process: dataclasses by their
    fields, sets sorted, anything else by its repr."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        fields = dataclasses.fields(value)
        return {
            "~": type(value).__name__,
            **{f.name: _canonical(getattr(value, f.name)) for f in fields if f.name[0] != "_"},
        }
    if isinstance(value, dict):
        pairs = [[_canonical(k), _canonical(v)] for k, v in value.items()]
        return sorted(pairs, key=lambda pair: json.dumps(pair[0], sort_keys=True))
    if isinstance(value, set | frozenset):
        return sorted((_canonical(v) for v in value), key=lambda v: json.dumps(v, sort_keys=True))
    if isinstance(value, list | tuple):
        return [_canonical(v) for v in value]
    if value is None or isinstance(value, str | int | float | bool):
        return value
    return repr(value)


def _textworld_digest() -> str:
    """TextWorld's version file and logic files, found without importing TextWorld."""
    digest = hashlib.sha256()
    found = importlib.util.find_spec("textworld")
    if found is not None and found.origin is not None:
        root = Path(found.origin).parent
        for path in [root / "version.py", *sorted((root / "generator/data/logic").glob("*"))]:
            if path.is_file():
                digest.update(path.name.encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()[:16]


def plan_key(
    scene: Scene, tasks, seed: int = 1, planner: str = "optimal", spec: TaskSpec | None = None
) -> str:
    """The cache key of a plan (its file name, less the scene's name)."""
    content = {
        "scene": _canonical(scene),
        "tasks": _canonical(tuple(tasks)),
        "spec": spec.text if spec is not None else None,
        "textworld": _textworld_digest(),
    }
    key = hashlib.sha256(json.dumps(content, sort_keys=True).encode()).hexdigest()[:20]
    which = f"q-learning-seed{seed}" if planner == "q-learning" else planner
    return f"{key}-{source_digest(*CODE)[:12]}-{which}"


def _path(scene: Scene, key: str) -> Path:
    return cache_root() / "plans" / f"{safe_slug(scene.name)}-{key}.json"


def _parse(scene: Scene, tasks) -> Callable[[bytes], dict]:
    """The checks of an entry's JSON: a plan of this scene and these tasks, its commands,
    sub-tasks (against the scene) and the fields its readers use."""
    asked = [dataclasses.asdict(t) for t in tasks]

    def parse(payload: bytes) -> dict:
        data = json.loads(payload.decode("utf-8"))
        if not isinstance(data, dict) or data.get("format") != PLAN_FORMAT:
            raise ValueError("not a plan")
        if data.get("scene") != scene.name or data.get("tasks") != asked:
            raise ValueError("a plan of another scene or other tasks")
        for name in ("plan", "shortest_plan"):
            commands = data.get(name)
            if not isinstance(commands, list) or not all(isinstance(c, str) for c in commands):
                raise ValueError(f"'{name}' is not a list of commands")
        if not isinstance(data.get("optimal"), bool) or not isinstance(data.get("subtasks"), list):
            raise ValueError("no 'optimal' or 'subtasks'")
        subtasks = tuple(SubTask.from_dict(item) for item in data["subtasks"])
        check_subtasks(scene, subtasks)
        return data

    return parse


def _read(path: Path, scene: Scene, tasks) -> dict | None:
    """The entry at ``path`` if it is whole and a plan of the scene and tasks, else None."""
    return read_entry(path, path.stem, _parse(scene, tasks))


def _keep(path: Path, data: dict) -> None:
    with contextlib.suppress(TaskdecompError):  # an unwritable cache: only slower
        write_entry(path, path.stem, json.dumps(data, indent=1).encode())


def cached_plan(
    scene: Scene,
    tasks: tuple[Task, ...],
    seed: int = 1,
    planner: str = "optimal",
    spec: TaskSpec | None = None,
) -> dict:
    """The plan JSON (``taskdecomp-plan/1``) of the tasks (or of a task with time), planned
    once per key (the Q-learning seed matters only to the planner 'q-learning')."""
    planned = planned_tasks(tasks, spec)
    path = _path(scene, plan_key(scene, planned, seed, planner, spec))
    data = _read(path, scene, planned)
    if data is None:
        data = make_plan(scene, tasks, seed=seed, planner=planner, spec=spec).to_dict()
        _keep(path, data)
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


def optimal_plan_cached(
    scene: Scene,
    tasks,
    seed: int = 1,
    budget: int = DEFAULT_BUDGET,
    spec: TaskSpec | None = None,
) -> tuple[Plan, bool]:
    """A*'s plan of the tasks (Q-learning's default settings and ``seed`` in its JSON), and
    whether it came from the cache. An entry is used only if the search that made it
    explored fewer than ``budget`` states (a smaller budget plans again, and fails as it
    would have)."""
    planned = planned_tasks(tasks, spec)
    path = _path(scene, plan_key(scene, planned, seed, "optimal", spec))
    data = _read(path, scene, planned)
    if data is not None:
        try:
            plan = Plan.from_dict(data, scene, planned, spec)
        except PlanError:
            plan = None
        if plan is not None and plan.seed == seed and plan.search.states_explored < budget:
            return plan, True
    plan = make_plan(scene, tasks, seed=seed, budget=budget, spec=spec)
    _keep(path, plan.to_dict())
    return plan, False
