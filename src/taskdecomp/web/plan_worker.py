"""The plan and verify's verdicts of a command, in a worker process, one JSON line each as
it is found: ``python -m taskdecomp.web.plan_worker`` reads {"text", "command"} on stdin.

Holds:
    route -- the plan carried out in the simulator: the agent's cells per command, and which
        sub-task each command belongs to (the page draws the route numbered by sub-task).
    stream -- the lines: "reading", "plan" (commands, sub-tasks, route), one "check" per
        verdict of verify (A1, A2-A3, A4, the abstraction, Theorem 1), then "done"; or
        "error" with the planner's or verify's message.

The server runs this as a subprocess per command and forwards the lines as server-sent
events; the page closing the stream ends the process.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Iterator

from taskdecomp.errors import TaskdecompError
from taskdecomp.scene import Scene, parse_scene

__all__ = ["route", "stream"]

#: the command words that act on a thing (the rest walk between places)
_ACTS = {"open", "close", "take", "put", "insert", "drop", "unlock"}


def _place(scene: Scene, name: str | None) -> list[list[int]]:
    if name is None:
        return []
    try:
        obj = scene.object(name)
    except (KeyError, ValueError):
        return []
    return [list(cell) for cell in obj.covers]


def route(scene: Scene, tasks, spec, commands, subtasks) -> list[dict]:
    """Per command: its text, the cells the agent walks (its cell after each action) and
    the number (from 1) of the sub-task it carries out or walks towards."""
    from taskdecomp.abstraction.realize import RealizationError, realize_all
    from taskdecomp.simulator.env import SceneEnv

    # a task with time and no final state starts the simulator with its spec
    env = SceneEnv(scene, tasks[0]) if tasks else SceneEnv(scene, None, spec=spec)
    env.reset(seed=0)
    if scene.agent_direction is None:
        env.agent_dir = 0
    cells: list[list[int]] = []
    step = env.step

    def recording(action):
        result = step(action)
        cells.append([int(v) for v in env.agent_pos])
        return result

    env.step = recording  # type: ignore[method-assign]
    steps, number = [], 0
    realized = realize_all(env, commands)
    for command in commands:
        start = len(cells)
        try:
            next(realized)
        except (RealizationError, KeyError):
            break  # the plan's check found it carried out; a different start may differ
        acts = command.split()[0] in _ACTS
        if acts and number < len(subtasks) and subtasks[number].object in command:
            number += 1
            sub = number
        else:
            sub = min(number + 1, len(subtasks))
        steps.append({"command": command, "cells": cells[start:], "subtask": sub, "acts": acts})
    return steps


def stream(text: str, command: str) -> Iterator[dict]:
    from taskdecomp.planner import make_plan
    from taskdecomp.planner.execute import CarryOutError
    from taskdecomp.task import parse_command, task_of
    from taskdecomp.verify.checks import (
        VerifyReport,
        check_a1,
        check_a2_a3,
        check_a4,
        check_abstraction,
        check_theorem,
    )
    from taskdecomp.verify.dfa import SceneDFA

    scene = parse_scene(text)
    reading = parse_command(scene, command)
    yield {"event": "reading", "understood": reading.understood}
    spec = None
    if reading.spec_text:
        from taskdecomp.ltl import make_spec

        spec = make_spec(scene, reading.spec_text)
    tasks = list(reading.tasks) if spec is None else []
    try:
        plan = make_plan(scene, tasks, spec=spec)
    except CarryOutError as error:
        yield {"event": "note", "message": str(error)}
        plan = make_plan(scene, tasks, spec=spec, check=False)
    subtasks = plan.subtasks
    yield {
        "event": "plan",
        "commands": list(plan.commands),
        "subtasks": [
            {
                **s.to_dict(),
                "cells": _place(scene, s.target if s.verb in ("put", "insert") else s.object),
            }  # fmt: skip
            for s in subtasks
        ],
        "steps": route(scene, list(plan.tasks), spec, plan.commands, subtasks),
        "repairs": list(plan.repairs),
        "seconds": {k: round(v, 4) for k, v in plan.seconds.items()},
    }
    if spec is None and len(plan.tasks) != 1:
        yield {"event": "note", "message": "verify checks one objective at a time; the "
               "verdicts are left out for a command of several"}  # fmt: skip
        yield {"event": "done", "passed": None}
        return
    task = plan.tasks[0] if spec is None else task_of(scene, spec.objectives[-1]
                                                      if spec.objectives else None)  # fmt: skip
    report = VerifyReport(scene, task, tuple(subtasks), 1000, spec=spec)
    checks = [
        lambda: check_a1(scene, task, report.subtasks),
        lambda: check_a2_a3(scene),
        lambda: check_a4(scene),
        lambda: check_abstraction(scene, task, plan.commands),
        lambda: check_theorem(report, SceneDFA(scene, task, spec), 200_000),
    ]
    for make in checks:
        check = make()
        report.checks.append(check)
        yield {"event": "check", "name": check.name, "passed": check.passed,
               "detail": check.detail}  # fmt: skip
    yield {"event": "done", "passed": report.passed}


def main() -> int:
    request = json.loads(sys.stdin.read())
    try:
        for line in stream(request["text"], request["command"]):
            print(json.dumps(line), flush=True)
    except TaskdecompError as error:
        print(json.dumps({"event": "error", "message": str(error)}), flush=True)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
