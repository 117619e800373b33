"""The closed loop: carry out a plan's sub-tasks one by one, watch each, re-plan.

Holds:
    budget_of -- the steps a sub-task may take: max(2 x its optimum, its optimum + 20).
    PlanTrace -- one plan followed: when, why, its optimum, its sub-tasks.
    StageTrace -- one sub-task (or the last walk to the goal's room) as it went.
    RunResult -- what a run of a command did: success, steps, optimum, re-plans, the trace.
    Perturbation -- one change of the world at a random step (a seed, the step drawn).
    execute -- the loop over an env whose reward core follows the plan, with any policy.

Each sub-task's budget comes from verify's optimum from the state the plan starts in, cut
at the sub-tasks' completions (:func:`taskdecomp.executor.planning.optimum_now`). The loop
re-plans from the simulator's state when a sub-task spends its budget, when the world is
not as the agent left it at its last step, or when a step leaves it other than verify's
model of the simulator says it does (a thing moved, a door locked that was open): the scene
rebuilt as it is, planned again, the new sub-tasks followed from there, up to
``max_replans`` times.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import gymnasium as gym

from taskdecomp.executor.planning import Command, Optimum, optimum_now, plan_now
from taskdecomp.executor.policies import Policy
from taskdecomp.executor.world import perturb, surprised, world_of
from taskdecomp.observations.plan import observation_now
from taskdecomp.planner.search import ImpossibleTaskError, SearchBudgetError
from taskdecomp.planner.subtasks import SubTask
from taskdecomp.reward.wrapper import core_of
from taskdecomp.simulator.env import SceneEnv
from taskdecomp.verify import SceneDFA

__all__ = ["Perturbation", "PlanTrace", "RunResult", "StageTrace", "budget_of", "execute"]

RESULT_FORMAT = "taskdecomp-run/1"
#: re-plans allowed unless told
MAX_REPLANS = 3
#: verify's state budget for each optimum
VERIFY_BUDGET = 200_000


def budget_of(optimum: int) -> int:
    """A sub-task's step budget: twice its optimum, and at least 20 steps over it (a short
    sub-task, a door one turn away, gets room for a detour of a few cells)."""
    return max(2 * optimum, optimum + 20)


@dataclass
class StageTrace:
    """One sub-task of a plan (``plan`` 0 the first, k after k re-plans), or the walk to the
    goal's room after its last sub-task; ``outcome``: done, budget spent, world changed,
    goal (the run's goal reached in it), or the reason the run stopped."""

    subtask: str
    plan: int
    optimum: int
    budget: int
    steps: int = 0
    outcome: str = ""


@dataclass
class PlanTrace:
    """A plan the run followed: the step it started at (0 the first), why it was made,
    verify's optimum from the state it was made in, its sub-tasks."""

    at: int
    reason: str
    optimum: int
    subtasks: list[str]


@dataclass
class RunResult:
    command: str
    understood: str
    scene: str
    success: bool
    steps: int
    #: verify's optimum from the start for the first plan (the shield on)
    optimum: int
    replans: int
    trace: list[StageTrace] = field(default_factory=list)
    #: what happened beside the trace: the perturbation, why each re-plan, why it stopped
    events: list[str] = field(default_factory=list)
    #: each plan followed, the first and each re-plan's
    plans: list[PlanTrace] = field(default_factory=list)

    @property
    def over_optimum(self) -> float:
        return self.steps / self.optimum if self.optimum else float("nan")

    def to_dict(self) -> dict:
        return {"format": RESULT_FORMAT, **asdict(self)}

    def lines(self) -> list[str]:
        """The trace as text: a line per sub-task, the events, the verdict."""
        rows = [
            f"  plan {t.plan}  {t.subtask:<40} {t.steps:>4} steps (optimum {t.optimum}, "
            f"budget {t.budget})  {t.outcome}"
            for t in self.trace
        ]
        rows += [f"  {event}" for event in self.events]
        verdict = "success" if self.success else "no success"
        rows.append(f"{verdict} in {self.steps} steps (optimum {self.optimum}), "
                    f"{self.replans} re-plan{'s' * (self.replans != 1)}")  # fmt: skip
        return rows


@dataclass(frozen=True)
class Perturbation:
    """One change of the world (:func:`taskdecomp.executor.world.perturb`), drawn by
    ``random.Random(seed)`` among those after which the command can still be planned, made
    before step ``at`` (unless given, drawn first by the same generator, uniformly from 1
    to the first plan's optimum)."""

    seed: int
    #: the step before which the change is made (None: drawn)
    at: int | None = None
    #: "move" (a thing) or "door" only (None: either)
    kind: str | None = None


def _stages(subtasks: tuple[SubTask, ...], optimum: Optimum, room: str | None, plan: int):
    stages = [
        StageTrace(sub.text, plan, part, budget_of(part))
        for sub, part in zip(subtasks, optimum.parts, strict=True)
    ]
    if optimum.tail:
        stages.append(StageTrace(f"reach the {room or 'goal'}", plan, optimum.tail,
                                 budget_of(optimum.tail)))  # fmt: skip
    return stages


def _plannable(env: SceneEnv, command: Command, dfa: SceneDFA) -> bool:
    """Whether a re-plan from the env's state would find a plan verify can carry out."""
    try:
        _, subtasks = plan_now(env, command)
    except (ImpossibleTaskError, SearchBudgetError):
        return False
    return not isinstance(optimum_now(env, dfa, subtasks, VERIFY_BUDGET), str)


def execute(
    env: gym.Env,
    policy: Policy,
    command: Command,
    optimum: Optimum,
    perturbation: Perturbation | None = None,
    max_replans: int = MAX_REPLANS,
    on_step: Callable[[RunResult, str], None] | None = None,
) -> RunResult:
    """Carry out the plan the env's reward core follows (its first sub-task due, the env
    just reset), its verify ``optimum`` from that start, with ``policy``;
    ``on_step(result, caption)`` after the reset and every step (a GIF's frames)."""
    core = core_of(env)
    scene_env = env.unwrapped
    assert isinstance(scene_env, SceneEnv)
    dfa = SceneDFA(scene_env.scene, command.task, command.spec)
    room = scene_env.task.room if command.spec is None or command.spec.reach else None
    result = RunResult(command.text, command.understood, scene_env.scene.name, False, 0,
                       optimum.length, 0)  # fmt: skip
    result.plans.append(PlanTrace(0, "the command", optimum.length,
                                  [sub.text for sub in core.subtasks]))  # fmt: skip
    obs = observation_now(env)
    stages = _stages(core.subtasks, optimum, room, 0)
    rng = random.Random(perturbation.seed) if perturbation is not None else None
    when = None
    if perturbation is not None and rng is not None:
        when = perturbation.at or rng.randint(1, max(1, optimum.length))
    index, spent = 0, 0  # the stage due, its steps so far
    policy.reset(env, True)
    if on_step:
        on_step(result, "start")

    def replan(reason: str) -> str | None:
        """The new plan followed, or why the run stops."""
        nonlocal stages, index, spent, obs
        if index < len(stages):
            stages[index].outcome = reason
            result.trace.append(stages[index])
        if result.replans >= max_replans:
            return f"stopped: {reason}, and the {max_replans} re-plans allowed are used"
        result.replans += 1
        try:
            _, subtasks = plan_now(scene_env, command)
        except (ImpossibleTaskError, SearchBudgetError) as error:
            return f"stopped: re-planning after '{reason}' finds no plan: {error}"
        best = optimum_now(scene_env, dfa, subtasks, VERIFY_BUDGET)
        if isinstance(best, str):
            return f"stopped: the new plan cannot be carried out: {best}"
        core.replan(subtasks)
        texts = [sub.text for sub in subtasks]
        result.plans.append(PlanTrace(result.steps, reason, best.length, texts))
        result.events.append(f"re-planned at step {result.steps} ({reason}): "
                             f"{'; '.join(texts) or 'reach the room'}")  # fmt: skip
        stages, index, spent = _stages(subtasks, best, room, result.replans), 0, 0
        obs = observation_now(env)
        policy.reset(env, False)
        return None

    stop = None
    seen = dfa.from_env(scene_env)  # the world as last seen
    while stop is None:
        if index >= len(stages):  # every sub-task done, the goal not reached
            stop = replan("the goal does not hold")
            continue
        if spent >= stages[index].budget:
            stop = replan("budget spent")
            continue
        event = None
        if when is not None and rng is not None and result.steps + 1 == when:
            when = None
            event = perturb(scene_env, rng, perturbation.kind if perturbation else None,
                            lambda: _plannable(scene_env, command, dfa))  # fmt: skip
            result.events.append(f"before step {result.steps + 1}: "
                                 f"{event or 'nothing could be changed'}")  # fmt: skip
        before = dfa.from_env(scene_env)
        if world_of(before) != world_of(seen):  # changed since the last step: not by the agent
            seen = before
            stop = replan("world changed")
            continue
        done = core.done
        action = policy.act(obs, env)
        obs, _, terminated, truncated, info = env.step(action)
        result.steps += 1
        spent += 1
        stages[index].steps += 1
        if on_step:
            on_step(result, event or stages[index].subtask)
        if info.get("success"):
            result.success = True
            stages[index].outcome = "goal"
            result.trace.append(stages[index])
            break
        if terminated or truncated:
            stop = "stopped: the task's constraint is broken" if terminated else (
                f"stopped: the env's limit of {scene_env.max_steps} steps")  # fmt: skip
            stages[index].outcome = stop
            result.trace.append(stages[index])
            break
        seen = dfa.from_env(scene_env)
        if surprised(dfa, before, action, seen):
            stop = replan("world changed")
        elif core.done > done:  # stage k is sub-task k: a step may complete more than one
            for finished in stages[index : core.done]:
                finished.outcome = "done"
                result.trace.append(finished)
            index, spent = core.done, 0
            policy.reset(env, False)
    if stop is not None:
        result.events.append(stop)
    if on_step:
        on_step(result, "goal reached" if result.success else stop or "no success")
    return result
