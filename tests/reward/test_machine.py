"""Reward machines: Algorithm 1's dense reward (SubTaskReward without the shield) is the
machine with the sub-task rewards on its edges, run on a labelling read from the simulator;
the export reads back."""

from __future__ import annotations

import numpy as np
import pytest

from taskdecomp.ltl import make_spec
from taskdecomp.planner.cache import cached_subtasks
from taskdecomp.planner.plan import make_plan
from taskdecomp.reward.machine import RewardMachine, read_reward_machine
from taskdecomp.reward.rules import completes, time_factor
from taskdecomp.reward.wrapper import SubTaskReward
from taskdecomp.scene import load_scene
from taskdecomp.simulator.env import SceneEnv
from taskdecomp.task import default_task

CASES = [
    ("easy", None),
    ("medium", None),
    ("hard", None),
    ("hard", "F(on(key, table) & F(on(apple, table) & at(living room)))"),
    ("medium", "F(on(apple, table) & at(living room)) & G(open(door) -> G open(door))"),
]


def _setup(name, text):
    scene = load_scene(name)
    if text is None:
        return scene, None, cached_subtasks(scene, (default_task(scene),))
    spec = make_spec(scene, text)
    return scene, spec, make_plan(scene, [], spec=spec).subtasks


def _letters(machine, scene_env, before, after) -> set[str]:
    """L(s, a, s'), read from the simulator: the letters of the sub-task rules the step
    satisfies, 'g' when the task is accepted, 'v' when its constraint is broken."""
    true = {
        letter
        for sub, letter in zip(machine.subtasks, machine.letter_of, strict=True)
        if completes(sub, before[sub.object], after[sub.object])
    }
    if scene_env.goal_reached():
        true.add("g")
    if scene_env.violated():
        true.add("v")
    return true


@pytest.mark.parametrize(("name", "text"), CASES)
def test_the_machine_pays_what_algorithm_1_pays_step_for_step(name, text):
    scene, spec, subtasks = _setup(name, text)
    machine = RewardMachine.of(subtasks)
    objects = sorted({sub.object for sub in subtasks})
    rng = np.random.default_rng(0)
    progressed = 0
    for episode in range(12):
        env = SubTaskReward(SceneEnv(scene, spec=spec, max_steps=400), subtasks, "dense",
                            shield=False)  # fmt: skip
        scene_env = env.scene_env
        env.reset(seed=episode)
        state = 0
        # a random walk biased to manipulations, so sub-tasks get done (and undone)
        for action in rng.choice(6, size=400, p=[0.15, 0.15, 0.3, 0.14, 0.13, 0.13]):
            before = {name: scene_env.object_view(name) for name in objects}
            _, paid, terminated, truncated, info = env.step(action)
            after = {name: scene_env.object_view(name) for name in objects}
            state, reward = machine.step(state, _letters(machine, scene_env, before, after))
            factor = time_factor(scene_env.step_count, scene_env.max_steps)
            assert reward * factor == pytest.approx(paid)
            assert state in (info["subtasks_done"], machine.accept, machine.violate)
            assert terminated == (state in (machine.accept, machine.violate))
            progressed = max(progressed, info["subtasks_done"])
            if terminated or truncated:
                break
    assert progressed >= 1  # the walks did earn sub-task rewards


def test_the_export_reads_back_as_the_same_machine():
    _, _, subtasks = _setup("hard", None)
    machine = RewardMachine.of(subtasks)
    initial, terminal, edges = read_reward_machine(machine.to_text())
    assert initial == 0 and terminal == [machine.accept, machine.violate]
    assert edges == list(machine.edges)
    # every non-terminal state has exactly one edge for every set of letters
    letters = sorted(machine.events)
    for u in range(len(subtasks) + 1):
        for mask in range(1 << len(letters)):
            true = {c for i, c in enumerate(letters) if mask >> i & 1}
            hits = [e for e in machine.edges if e[0] == u and _holds(e[2], true)]
            assert len(hits) == 1, (u, true, hits)


def _holds(dnf, true):
    from taskdecomp.reward.machine import _holds as holds

    return holds(dnf, true)
