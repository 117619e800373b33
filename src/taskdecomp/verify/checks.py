"""The formal checks of a scene, task and plan: A1-A4, Theorem 1, and the abstraction.

Holds:
    verify -- every check on one instance -> VerifyReport.
    Check, VerifyReport -- pass or fail with a counterexample, and the optimum per start
        direction (the best return any policy can reach) beside the unconstrained optimum.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from taskdecomp.errors import TaskdecompError
from taskdecomp.ltl.task_spec import TaskSpec
from taskdecomp.planner.subtasks import SubTask
from taskdecomp.reward.rules import time_factor
from taskdecomp.scene.model import DIRECTIONS, Scene
from taskdecomp.scene.structure import door_blocked, rooms_cut_off, rooms_disconnected
from taskdecomp.task.model import Task
from taskdecomp.verify.dfa import SceneDFA
from taskdecomp.verify.search import (
    DEFAULT_STATE_BUDGET,
    SearchFailure,
    Solution,
    returns_of,
    solve,
)

__all__ = ["Check", "VerifyReport", "verify"]


@dataclass
class Check:
    name: str
    passed: bool
    detail: str

    def line(self) -> str:
        return f"{'PASS' if self.passed else 'FAIL'}  {self.name}: {self.detail}"


@dataclass
class VerifyReport:
    scene: Scene
    task: Task
    subtasks: tuple[SubTask, ...]
    max_steps: int
    checks: list[Check] = field(default_factory=list)
    #: start direction -> (with sub-tasks and shield, goal only)
    optimum: dict[str, tuple[Solution | None, Solution | None]] = field(default_factory=dict)
    #: direction -> why the goal alone has no optimum there ('not proven within N states')
    goal_alone_notes: dict[str, str] = field(default_factory=dict)
    #: direction -> (no shorter, no longer) for a goal-alone optimum not proven; None: unknown
    goal_alone_bounds: dict[str, tuple[int, int | None]] = field(default_factory=dict)
    spec: TaskSpec | None = None

    @property
    def passed(self) -> bool:
        return all(check.passed for check in self.checks)

    def goal_alone(self, direction: str) -> str:
        """The goal-alone optimum facing ``direction``, or why it is not known, in words."""
        free = self.optimum[direction][1]
        if free is not None:
            return f"{free.length} actions"
        note = self.goal_alone_notes.get(direction, "none")
        if direction in self.goal_alone_bounds:
            lower, upper = self.goal_alone_bounds[direction]
            note += f"; at least {lower} actions" + (f", at most {upper}" if upper else "")
        return note

    def returns(self, solution: Solution) -> dict:
        return returns_of(solution.completions, len(self.subtasks), solution.length, self.max_steps)

    def to_dict(self) -> dict:
        optimum = {}
        for direction, (ours, free) in self.optimum.items():
            optimum[direction] = {
                "length": ours.length if ours else None,
                "actions": [a.name for a in ours.actions] if ours else None,
                "returns": self.returns(ours) if ours else None,
                "goal_only_length": free.length if free else None,
                **(
                    {"goal_only_bounds": list(self.goal_alone_bounds[direction])}
                    if direction in self.goal_alone_bounds
                    else {}
                ),  # fmt: skip
                "goal_only_sparse_return": (
                    100.0 * time_factor(free.length, self.max_steps) if free else None
                ),
            }
        return {
            "scene": self.scene.name,
            "task": self.task.mission,
            **({"spec": self.spec.text} if self.spec is not None else {}),
            "subtasks": [s.text for s in self.subtasks],
            "passed": self.passed,
            "checks": [
                {"name": c.name, "passed": c.passed, "detail": c.detail} for c in self.checks
            ],
            "optimum": optimum,
        }


def check_a1(scene: Scene, task: Task, subtasks: tuple[SubTask, ...]) -> Check:
    """Every object of the task and the plan exists and is identified in both worlds."""
    from taskdecomp.abstraction.game import build_game

    game = build_game(scene, [task])
    text_names = {info.name for info in game.game.infos.values()}
    named = [task.object, task.support, task.room]
    named += [n for s in subtasks for n in (s.object, s.target, s.key) if n is not None]
    scene_names = {o.name for o in scene.objects} | {r.name for r in scene.rooms}
    missing_scene = sorted({n for n in named if n not in scene_names})
    # a room cut into zones is in the game as its zones (taskdecomp.scene.zones)
    # a door with furniture in front of it is no exit and not in the game
    in_game = {o.name for o in scene.objects} - {o.name for o in scene.blocked_doors}
    in_game |= {z.name for z in scene.zones}
    missing_text = sorted(in_game - text_names)
    if missing_scene or missing_text:
        parts = []
        if missing_scene:
            parts.append(f"not in the scene: {', '.join(missing_scene)}")
        if missing_text:
            parts.append(f"not in the TextWorld game: {', '.join(missing_text)}")
        return Check("A1 objects identified", False, "; ".join(parts))
    return Check(
        "A1 objects identified",
        True,
        f"{len(scene.objects)} objects and {len(scene.rooms)} rooms in both worlds"
        + (
            f" (the rooms as {len(scene.zones)} places)"
            if len(scene.zones) > len(scene.rooms)
            else ""
        ),
    )


def check_a2_a3(scene: Scene) -> Check:
    """Every room's free cells (supports and containers are obstacles) are connected."""
    problem = rooms_disconnected(scene)
    detail = problem or f"all {len(scene.rooms)} rooms' free cells connected"
    return Check("A2/A3 rooms connected", problem is None, detail)


def check_a4(scene: Scene) -> Check:
    """The rooms are connected through their doors: every room is entered from the start
    through doors whose cell on each side is free (a door with furniture in front of it is
    a wall to the agent; the planners never use it)."""
    problem = rooms_cut_off(scene)
    if problem is not None:
        return Check("A4 doors join rooms", False, problem)
    blocked = scene.blocked_doors
    passable = len(scene.doors) - len(blocked)
    doors = f"{passable} door{'s' * (passable != 1)}"
    detail = f"all {len(scene.rooms)} rooms joined through {doors} between free cells"
    if blocked:
        detail += f"; not used: {door_blocked(scene)}"
    return Check("A4 doors join rooms", True, detail)


def check_theorem(report: VerifyReport, dfa: SceneDFA, budget: int) -> Check:
    failures = []
    spent = None  # (direction, least length) of a goal alone the budget did not prove
    for start in dfa.start_states():
        direction = DIRECTIONS[start.direction]
        ours = solve(dfa, start, report.subtasks, budget)
        upper = ours.length if isinstance(ours, Solution) else None
        if spent is None:
            # the sub-tasks' solution reaches the goal too: the search ends once nothing
            # shorter is left
            free = solve(dfa, start, None, budget, ours if isinstance(ours, Solution) else None)
        else:
            # turning to the direction not proven takes at most two actions, so a solution
            # from here is at most two shorter than the least length there
            free = SearchFailure(
                f"not searched: facing {spent[0]} was not proven within {budget:,} states "
                f"(raise the budget, --budget)",
                0, True, 0, max(spent[1] - 2, 0),
            )  # fmt: skip
        report.optimum[direction] = (
            ours if isinstance(ours, Solution) else None,
            free if isinstance(free, Solution) else None,
        )
        if not isinstance(free, Solution):
            report.goal_alone_notes[direction] = free.reason
            if free.lower is not None:
                report.goal_alone_bounds[direction] = (free.lower, upper)
                spent = spent or (direction, free.lower)
        if not isinstance(ours, Solution):
            failures.append(f"facing {direction}: {ours.reason}")
    if failures:
        return Check("Theorem 1 sub-tasks leave a solution", False, "; ".join(failures))
    lengths = [ours.length for ours, _ in report.optimum.values() if ours is not None]
    return Check(
        "Theorem 1 sub-tasks leave a solution",
        True,
        f"shortest solution {min(lengths)}-{max(lengths)} actions over "
        f"{len(lengths)} start direction(s)",
    )


def check_abstraction(scene: Scene, task: Task, commands: tuple[str, ...]) -> Check:
    """Every TextWorld command of the plan can be carried out in the simulator from the
    matching state, and the facts agree after each."""
    from taskdecomp.abstraction.facts import facts_of_state
    from taskdecomp.abstraction.game import build_game
    from taskdecomp.abstraction.realize import realize_all
    from taskdecomp.planner.model import TextWorldModel
    from taskdecomp.simulator.env import SceneEnv

    model = TextWorldModel(build_game(scene, [task]))
    directions = range(4) if scene.agent_direction is None else [scene.agent_direction]
    doorway = False
    for direction in directions:
        env = SceneEnv(scene, task)
        env.reset(seed=0)
        env.agent_dir = direction
        facts = model.start
        steps = realize_all(env, commands)
        for number, command in enumerate(commands, start=1):
            try:
                comparable = next(steps)
                doorway = doorway or not comparable
                facts = model.step(facts, command)
            except (TaskdecompError, KeyError) as error:
                return Check(
                    "abstraction faithful",
                    False,
                    f"facing {DIRECTIONS[direction]}: command {number} '{command}' cannot be "
                    f"carried out: {error}",
                )
            ours, theirs = facts_of_state(scene, env.dfa_state()), model.named_facts(facts)
            if comparable and ours != theirs:
                diff = sorted(map(str, ours ^ theirs))
                return Check(
                    "abstraction faithful",
                    False,
                    f"after command {number} '{command}' the worlds disagree on: {', '.join(diff)}",
                )
    return Check(
        "abstraction faithful",
        True,
        f"all {len(commands)} commands carried out, facts agree after each"
        + ("" if not doorway else " (a go stopped in a doorway: after the take that follows)"),
    )


def verify(
    scene: Scene,
    task: Task,
    subtasks: tuple[SubTask, ...],
    commands: tuple[str, ...] | None = None,
    max_steps: int = 1000,
    budget: int = DEFAULT_STATE_BUDGET,
    spec: TaskSpec | None = None,
) -> VerifyReport:
    """Run every check; ``commands`` (the TextWorld plan) enables the abstraction check. With
    a task spec, Theorem 1 is checked in the product with its automaton: the sub-tasks and
    the shield (the constraint shield included) leave a solution the spec accepts."""
    report = VerifyReport(scene, task, tuple(subtasks), max_steps, spec=spec)
    report.checks.append(check_a1(scene, task, report.subtasks))
    report.checks.append(check_a2_a3(scene))
    report.checks.append(check_a4(scene))
    if commands is not None:
        report.checks.append(check_abstraction(scene, task, commands))
    report.checks.append(check_theorem(report, SceneDFA(scene, task, spec), budget))
    return report
