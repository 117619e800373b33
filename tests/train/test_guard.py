"""The solved guard: an update whose next rollout does worse than the hold is undone."""

from __future__ import annotations

import csv
import dataclasses
import json

import pytest
import torch
from torch import nn

import taskdecomp.train.guard as guard_module
from taskdecomp.train.config import ConfigError, TrainConfig
from taskdecomp.train.guard import WINDOW, Guard, judge


def row(update: int, success: float | None, length: float | None) -> dict:
    return {"update": update, "success_rate": success, "length_mean": length}


def test_the_guard_keeps_the_policy_that_passed_and_puts_it_back_after_a_worse_rollout():
    policy = nn.Linear(3, 2)
    policy.optimizer = torch.optim.Adam(policy.parameters())  # type: ignore[assignment]
    config = TrainConfig(solved_hold=3, solved_guard=1.5)
    guard, rows = Guard(), []

    def after(*new: dict) -> list[bool]:
        verdicts = []
        for r in new:
            rows.append(r)
            verdicts.append(judge(guard, rows, config, policy))
        return verdicts

    def nudge() -> torch.Tensor:  # an update: the weights move, Adam's state with them
        policy.zero_grad()
        policy(torch.ones(1, 3)).sum().backward()
        policy.optimizer.step()
        return policy.weight.detach().clone()

    # before the hold nothing is judged, not even a failing rollout
    assert after(row(1, 0.5, 300.0), row(2, 1.0, 10.0), row(3, None, None), row(4, 1.0, 12.0))
    assert guard.lengths is None
    assert after(row(5, 1.0, 11.0)) == [True] and guard.lengths == [12.0, 11.0]  # the hold's
    nudge()
    kept = nudge()
    assert after(row(6, 1.0, 17.25)) == [True]  # within 1.5x the median: the good one now
    moments = {k: v.clone() for k, v in policy.optimizer.state_dict()["state"][0].items()}
    nudge()
    assert after(row(7, 1.0, 18.1)) == [False]  # over 1.5x 12: back to the policy of update 6
    assert torch.equal(policy.weight, kept) and guard.undone == [7]
    restored = policy.optimizer.state_dict()["state"][0]
    assert all(torch.equal(restored[k], v) for k, v in moments.items())
    nudge()
    # success under 0.9, or no episode ended where the hold's end well inside a rollout
    assert after(row(8, 0.85, 11.0), row(9, None, None), row(10, 1.0, 9.0)) == [False, False, True]
    assert guard.undone == [7, 8, 9] and torch.equal(policy.weight, kept)
    assert guard.lengths == [12.0, 11.0, 17.25, 9.0]  # the failed rollouts are not counted
    # the yardstick is the last WINDOW rollouts that passed: episodes that shortened since the
    # hold make a length that passed then fail now
    assert all(after(*(row(11 + i, 1.0, 5.0) for i in range(WINDOW))))
    assert guard.lengths == [5.0] * WINDOW
    assert after(row(21, 1.0, 9.0)) == [False]
    # episodes as long as a rollout at 1.5x: none ending in one says nothing
    config = dataclasses.replace(config, solved_guard=128 / 5)
    assert after(row(22, None, None)) == [True]


def test_the_guard_is_refused_where_it_could_not_act():
    for settings, message in [
        ({"solved_guard": 1.5}, "a hold to start after"),
        ({"solved_guard": 0.5, "solved_hold": 50}, "a factor of 1 or more"),
        ({"solved_guard": 1.5, "solved_hold": 50, "algorithm": "ppo"}, "recurrent-ppo"),
        ({"solved_hold": 50}, "give one of them too"),
    ]:
        with pytest.raises(ConfigError, match=message):
            TrainConfig(**settings).check()
    TrainConfig(
        solved_guard=1.5, stop_when_solved=50, stop_when_optimal=1.1, eval_interval=5
    ).check()
    assert "solved_guard" not in TrainConfig().identity()  # the published runs keep theirs


@pytest.mark.slow
def test_an_undone_update_is_not_trained_on_and_a_resumed_run_keeps_the_guard(
    tmp_path, monkeypatch
):
    import taskdecomp.train.checkpoint as checkpoint
    from taskdecomp.train.recurrent import TruncatedRecurrentPPO
    from taskdecomp.train.trainer import load_model, train

    # rollouts 4 and 5 fail; easy with the shield is solved from the first update
    monkeypatch.setattr(
        guard_module, "_passes", lambda r, longest, steps: r["update"] not in (4, 5)
    )
    weights = []
    collect = TruncatedRecurrentPPO.collect_rollouts

    def recording(self, *args, **kwargs):
        weights.append(self.policy.action_net.weight.detach().clone())
        return collect(self, *args, **kwargs)

    monkeypatch.setattr(TruncatedRecurrentPPO, "collect_rollouts", recording)
    config = TrainConfig(scene="easy", frames=8 * 2048, solved_hold=2, solved_guard=1.5,
                         save_interval=2, eval_episodes=0)  # fmt: skip
    summary = train(config, tmp_path / "whole", progress=False)
    assert summary["run"].startswith("easy__dense-hold2-guard1.5__seed1__")
    assert summary["undone_updates"] == [4, 5] and summary["updates"] == 8
    _, model = load_model(tmp_path / "whole")
    assert model._n_updates == config.epochs * (8 - 2)  # two rollouts thrown away untrained
    # rollouts 5 and 6 are collected by the policy that collected rollout 3, the last that passed
    assert torch.equal(weights[4], weights[2]) and torch.equal(weights[5], weights[2])
    assert not torch.equal(weights[3], weights[2]) and not torch.equal(weights[6], weights[2])

    real = checkpoint.write_atomically

    def dying(path, write):
        if path.name == "update00006.pkl":
            raise KeyboardInterrupt
        return real(path, write)

    monkeypatch.setattr(checkpoint, "write_atomically", dying)
    with pytest.raises(KeyboardInterrupt):
        train(config, tmp_path / "killed", progress=False)
    monkeypatch.setattr(checkpoint, "write_atomically", real)
    assert json.loads((tmp_path / "killed" / "checkpoint.json").read_text())["update"] == 4
    resumed = train(config, tmp_path / "killed", resume=True, progress=False)
    assert resumed["undone_updates"] == [4, 5]

    def log(run: str) -> list[dict]:
        with open(tmp_path / run / "log.csv", newline="") as handle:
            return [{k: v for k, v in r.items() if k not in ("fps", "seconds")}
                    for r in csv.DictReader(handle)]  # fmt: skip

    assert log("killed") == log("whole")
