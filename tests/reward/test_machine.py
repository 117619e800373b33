"""Reward machines: Algorithm 1's dense reward is the machine with the sub-task rewards on its
edges, over any scene env; the export reads back."""

from __future__ import annotations

import numpy as np
import pytest

from taskdecomp.ltl import make_spec
from taskdecomp.planner.cache import cached_subtasks
from taskdecomp.planner.plan import make_plan
from taskdecomp.reward.machine import RewardMachine, RewardMachineEnv, read_reward_machine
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


@pytest.mark.parametrize(("name", "text"), CASES)
def test_the_machine_pays_what_algorithm_1_pays_step_for_step(name, text):
    scene, spec, subtasks = _setup(name, text)
    machine = RewardMachine.of(subtasks)
    rng = np.random.default_rng(0)
    progressed = 0
    for episode in range(12):
        ours = RewardMachineEnv(SceneEnv(scene, spec=spec, max_steps=400), machine)
        theirs = SubTaskReward(SceneEnv(scene, spec=spec, max_steps=400), subtasks, "dense",
                               shield=False)  # fmt: skip
        ours.reset(seed=episode)
        _, info = theirs.reset(seed=episode)
        # a random walk biased to manipulations, so sub-tasks get done (and undone)
        for action in rng.choice(6, size=400, p=[0.15, 0.15, 0.3, 0.14, 0.13, 0.13]):
            _, r1, t1, u1, i1 = ours.step(action)
            _, r2, t2, u2, i2 = theirs.step(action)
            assert (r1, t1, u1) == pytest.approx((r2, t2, u2))
            assert i1["rm_state"] in (i2["subtasks_done"], machine.accept, machine.violate)
            progressed = max(progressed, i2["subtasks_done"])
            if t1 or u1:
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
