"""The solved guard: an update whose next rollout does worse than the hold is undone."""

from __future__ import annotations

import json

import pytest
import torch
from torch import nn

import taskdecomp.train.guard as guard_module
from run_folders import seed_columns, train_killed_writing
from taskdecomp.train.config import ConfigError, TrainConfig
from taskdecomp.train.guard import DELAY, WINDOW, Guard, GuardRule, judge


def row(update: int, success: float | None, episodes: int) -> dict:
    return {"update": update, "success_rate": success, "episodes": episodes}


def test_the_guard_keeps_the_policies_that_passed_and_puts_an_earlier_one_back():
    policy = nn.Linear(3, 2)
    policy.optimizer = torch.optim.Adam(policy.parameters())  # type: ignore[assignment]
    config = TrainConfig(preset="paper", solved_hold=3, solved_guard=1.5)  # 2048 frames an update
    guard, rows = Guard(), []

    def after(*new: dict) -> list[bool]:
        verdicts = []
        for r in new:
            rows.append(r)
            verdicts.append(judge(guard, rows, GuardRule.of(config), policy))
        return verdicts

    def nudge() -> None:  # an update: the weights move, Adam's state with them
        policy.zero_grad()
        policy(torch.ones(1, 3)).sum().backward()
        policy.optimizer.step()

    def state() -> tuple[torch.Tensor, torch.Tensor]:
        return policy.weight.detach().clone(), policy.optimizer.state_dict()["state"][0][
            "exp_avg"
        ].clone()

    # before the hold nothing is judged, not even a failing rollout
    assert after(row(1, 0.5, 4), row(2, 1.0, 100), row(3, None, 0), row(4, 1.0, 128))
    assert guard.yardstick is None
    nudge()
    assert after(row(5, 1.0, 64)) == [True]
    assert guard.yardstick == [16.0, 32.0]  # frames per episode over the hold's rows
    states = {}
    for update in range(6, 12):  # within 1.5x the median; update 9's the fewest frames
        nudge()
        states[update] = state()
        assert after(row(update, 1.0, 70 if update == 9 else 64)) == [True]
    nudge()
    # 51.2 frames per episode, over 1.5x 32: back to the best of the last DELAY that passed
    assert after(row(12, 1.0, 40)) == [False] and guard.undone == [12]
    assert len(states) - 1 == DELAY and all(
        torch.equal(a, b) for a, b in zip(state(), states[9], strict=True)
    )
    # success under 0.9, or no episode ended: the same policy again
    assert after(row(13, 0.85, 64), row(14, None, 0), row(15, 1.0, 64)) == [False, False, True]
    assert guard.undone == [12, 13, 14]
    assert all(torch.equal(a, b) for a, b in zip(state(), states[9], strict=True))
    assert len(guard.kept) == 2 and guard.yardstick[-1] == 32.0
    # the yardstick is the last WINDOW rollouts that passed: episodes that shortened since
    # make a rate that passed before fail now
    assert all(after(*(row(16 + i, 1.0, 128) for i in range(WINDOW))))
    assert guard.yardstick == [16.0] * WINDOW and len(guard.kept) == DELAY
    assert after(row(26, 1.0, 64)) == [False]
    # a policy put back that fails as many rollouts as an episode spans (1000 steps, 128 a
    # rollout) is trained on again, and the guard stands aside until a rollout passes
    assert not any(after(*(row(27 + i, 1.0, 64) for i in range(7))))
    assert guard.failing == 8 and guard.released == []
    assert after(row(34, 1.0, 64), row(35, 0.5, 10)) == [True, True]
    assert guard.released == [34] and guard.undone[-1] == 33 and guard.kept == []
    assert after(row(36, 1.0, 128), row(37, 1.0, 64)) == [True, False]  # on guard again


def test_the_guard_is_refused_where_it_could_not_act():
    for settings, message in [
        ({"solved_guard": 1.5}, "a hold to start after"),
        ({"solved_guard": 0.5, "solved_hold": 50}, "a factor of 1 or more"),
        ({"solved_guard": 1.5, "solved_hold": 50, "algorithm": "ppo"}, "recurrent-ppo"),
        ({"solved_hold": 50}, "give one of them too"),
        (
            {"solved_learning_rate": 1e-4, "solved_hold": 50, "guard_forget": True},
            "give solved_guard too",
        ),
    ]:
        with pytest.raises(ConfigError, match=message):
            TrainConfig(preset="paper", **settings).check()
    TrainConfig(
        preset="paper",
        solved_guard=1.5,
        stop_when_solved=50,
        stop_when_optimal=1.1,
        eval_interval=5,
    ).check()
    assert (
        "solved_guard" not in TrainConfig(preset="paper").overrides()
    )  # the published runs keep theirs


@pytest.mark.slow
def test_an_undone_update_is_not_trained_on_and_a_resumed_run_keeps_the_guard(
    tmp_path, monkeypatch
):
    from taskdecomp.train.recurrent import TruncatedRecurrentPPO
    from taskdecomp.train.trainer import load_model, train

    # rollouts 4 and 5 fail; easy with the shield is solved from the first update
    monkeypatch.setattr(
        guard_module, "_passes", lambda r, measure, yardstick, factor: r["update"] not in (4, 5)
    )
    weights = []
    collect = TruncatedRecurrentPPO.collect_rollouts

    def recording(self, *args, **kwargs):
        weights.append(self.policy.action_net.weight.detach().clone())
        return collect(self, *args, **kwargs)

    monkeypatch.setattr(TruncatedRecurrentPPO, "collect_rollouts", recording)

    config = TrainConfig(preset="paper", scene="easy", frames=8 * 2048, solved_hold=2, solved_guard=1.5,
                         save_interval=2, eval_episodes=0)  # fmt: skip
    summary = train(config, tmp_path / "whole", progress=False)
    assert summary["run"] == config.run_name and config.reward_label == "dense-hold2-guard1.5"
    assert summary["undone_updates"] == [4, 5] and summary["updates"] == 8
    assert summary["guard_released"] == []
    _, model = load_model(tmp_path / "whole")
    assert model._n_updates == config.n_epochs * (8 - 2)  # two rollouts thrown away untrained
    # the guard armed at rollout 2; rollouts 5 and 6 are collected by the policy of rollout
    # 2 or 3, the two kept when rollout 4 failed, whichever ended more episodes
    episodes = [int(r["episodes"]) for r in seed_columns(tmp_path / "whole" / "log.csv")]
    best = 1 if episodes[1] >= episodes[2] else 2
    assert torch.equal(weights[4], weights[best]) and torch.equal(weights[5], weights[best])
    assert not torch.equal(weights[1], weights[2]) and not torch.equal(weights[3], weights[best])
    assert not torch.equal(weights[6], weights[best])

    train_killed_writing(config, tmp_path / "killed", "update00006", monkeypatch)
    assert json.loads((tmp_path / "killed" / "checkpoint.json").read_text())["update"] == 4
    resumed = train(config, tmp_path / "killed", resume=True, progress=False)
    assert resumed["undone_updates"] == [4, 5]

    assert seed_columns(tmp_path / "killed" / "log.csv") == seed_columns(
        tmp_path / "whole" / "log.csv"
    )


@pytest.mark.slow
def test_a_policy_put_back_starts_its_rollout_from_a_cleared_memory(tmp_path, monkeypatch):
    from taskdecomp.train.recurrent import TruncatedRecurrentPPO
    from taskdecomp.train.trainer import train

    monkeypatch.setattr(
        guard_module, "_passes", lambda r, measure, yardstick, factor: r["update"] not in (4, 5)
    )
    starts = []
    collect = TruncatedRecurrentPPO.collect_rollouts

    def recording(self, *args, **kwargs):
        starts.append([s.abs().sum().item() for s in (*self._last_lstm_states.pi,
                                                       *self._last_lstm_states.vf)])  # fmt: skip
        return collect(self, *args, **kwargs)

    monkeypatch.setattr(TruncatedRecurrentPPO, "collect_rollouts", recording)
    for forget in (False, True):
        starts.clear()
        config = TrainConfig(preset="paper", scene="easy", frames=7 * 2048, solved_hold=2, solved_guard=1.5,
                             guard_forget=forget, eval_episodes=0)  # fmt: skip
        summary = train(config, tmp_path / str(forget), progress=False)
        assert summary["undone_updates"] == [4, 5]
        assert summary["run"] == config.run_name
        assert config.reward_label == "dense-hold2-guard1.5" + "-forget" * forget
        # rollout 1 starts from the zeros of the first reset; rollouts 5 and 6 follow the
        # rollouts undone, and start from zeros only when the memory is cleared
        cleared = [i + 1 for i, sums in enumerate(starts) if not any(sums)]
        assert cleared == ([1, 5, 6] if forget else [1])
