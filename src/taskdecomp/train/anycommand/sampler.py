"""Commands drawn for a home: what a person might ask there, kept only where it can be done.

Holds:
    draw_command -- one command in words over a scene's movables and holders: one to three
        objectives, sometimes in order ("then"), sometimes with a constraint (stay out of a
        room, keep a door closed or open).
    TaskDraw -- what a pool's drawing did: the commands drawn, those refused and why.
    draw_problems -- draws commands until ``size`` distinct ones are plannable (each resolved
        as a per-command run resolves it: read, planned through the plan cache, verify's
        optimum from every start direction), refusing the rest; the same seed, the same
        commands. ``exclude`` leaves out tasks already held (a held-out draw leaves out the
        training pool's).
    task_key -- what makes two commands the same task: the scene and the formula.

A draw is seeded by the pool's seed, its own number and the scene's reference, so a pool's
first tasks do not change with its size.
"""

from __future__ import annotations

import dataclasses
import random
from collections import Counter
from collections.abc import Collection
from dataclasses import dataclass, field

from taskdecomp.errors import TaskdecompError
from taskdecomp.problem import Problem, resolve
from taskdecomp.scene import Scene, load_scene

__all__ = ["TaskDraw", "draw_command", "draw_problems", "task_key"]

#: the share of drawn commands with their objectives in order, and with a constraint
ORDERED, CONSTRAINED = 0.5, 0.3
#: how often a command has one, two or three objectives: the sub-tasks of few recur in
#: those of many
OBJECTIVE_WEIGHTS = (3, 2, 1)
#: draws per task asked for before a pool gives up (a home where few commands can be done)
ATTEMPTS_PER_TASK = 20


def draw_command(scene: Scene, rng: random.Random, max_objectives: int = 3) -> str:
    """A command in words for ``scene``: 1 to ``max_objectives`` things (different ones; one,
    two and three in the ratio 3:2:1), each to a holder other than the one it is in; the
    objectives joined by "and", or by "then" (in order) half the time; a constraint after
    them three times in ten."""
    movables = [o for o in scene.objects if o.is_movable]
    holders = list(scene.holders)
    most = max(1, min(max_objectives, len(movables)))
    count = rng.choices(range(1, most + 1), OBJECTIVE_WEIGHTS[:most])[0]
    places = []
    used: set[str] = set()
    for thing in rng.sample(movables, count):
        choices = [h for h in holders if h.name != thing.holder]
        holder = rng.choice(choices or holders)
        used |= {thing.name, holder.name}
        places.append(f"the {thing.name} {holder.spec.holds} the {holder.name}")
    if count > 1 and rng.random() < ORDERED:
        words = "put " + ", then put ".join(places)
    else:
        words = "put " + " and ".join(places)
    if rng.random() < CONSTRAINED:
        constraint = _constraint(scene, rng, used)
        if constraint:
            words += f", {constraint}"
    return words


def _constraint(scene: Scene, rng: random.Random, used: set[str]) -> str | None:
    """A constraint a home allows: stay out of a room none of the named things is in, or
    keep a door as it is at the start (closed or open)."""
    named_rooms = {scene.room_of(scene.object(name).cell) for name in used}
    rooms = [r.name for r in scene.rooms if r.name not in named_rooms]
    doors = [d for d in scene.door_objects if d.state in ("open", "closed")]
    options = [f"without entering the {room}" for room in rooms]
    options += [f"keep the {door.name} {door.state}" for door in doors]
    return rng.choice(options) if options else None


def task_key(problem: Problem) -> tuple[str, str]:
    """(the scene's hash, the task's formula or mission): two commands of one key are one
    task, however worded."""
    text = problem.spec.text if problem.spec is not None else problem.task.mission
    return problem.scene_sha256, text


@dataclass
class TaskDraw:
    """What drawing a pool did."""

    #: (command, its Problem), in the order drawn
    tasks: list[tuple[str, Problem]] = field(default_factory=list)
    drawn: int = 0
    #: why commands were refused: the kind of error (a reading, a plan, verify) -> count
    refused: Counter = field(default_factory=Counter)
    #: commands that were the same task as one drawn before, or one of ``exclude``
    repeated: int = 0

    def summary(self) -> dict:
        return {
            "drawn": self.drawn,
            "kept": len(self.tasks),
            "repeated": self.repeated,
            "refused": sum(self.refused.values()),
            "refused_by": dict(sorted(self.refused.items())),
        }


def draw_problems(
    config,
    scenes: list[str],
    size: int,
    seed: int | str = 1,
    max_objectives: int = 3,
    exclude: Collection[tuple[str, str]] = (),
    progress: str | None = None,
) -> TaskDraw:
    """Draw commands over ``scenes`` in turn until ``size`` distinct plannable tasks are
    held (or ``size * ATTEMPTS_PER_TASK`` draws, or none for a size of 0); each resolved
    as ``config`` (a
    TrainConfig: its planner, shield and verify budget) resolves a command. ``progress``:
    a bar of that title. Problems of one scene share its loaded Scene."""
    loaded = {ref: load_scene(ref) for ref in scenes}
    held = set(exclude)
    draw = TaskDraw()
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=size, unit="tasks", desc=progress)
    while len(draw.tasks) < size and draw.drawn < size * ATTEMPTS_PER_TASK:
        ref = scenes[draw.drawn % len(scenes)]
        rng = random.Random(f"{seed}/{draw.drawn}/{ref}")
        words = draw_command(loaded[ref], rng, max_objectives)
        draw.drawn += 1
        try:
            problem = resolve(dataclasses.replace(config, scene=ref, task=words, spec=None))
        except TaskdecompError as error:
            draw.refused[type(error).__name__] += 1
        else:
            key = task_key(problem)
            if key in held:
                draw.repeated += 1
            else:
                held.add(key)
                draw.tasks.append((words, dataclasses.replace(problem, scene=loaded[ref])))
                if bar is not None:
                    bar.update()
        if bar is not None:
            bar.set_postfix_str(f"drawn {draw.drawn}, refused {sum(draw.refused.values())}")
    if bar is not None:
        bar.close()
    return draw
