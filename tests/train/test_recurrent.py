"""Truncated BPTT: the chunked LSTM pass equals sb3-contrib's step-by-step one, and the
buffer hands out every step once per epoch, each chunk with the state it was collected from."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy
from torch import nn

from taskdecomp.train.recurrent import lstm_over_chunks

STEP_BY_STEP = RecurrentActorCriticPolicy._process_sequence


@pytest.mark.parametrize("chunks, k, reset", [(32, 8, 0.1), (5, 8, 0.5), (16, 1, 0.3),
                                              (8, 8, 0.0), (4, 16, 1.0)])  # fmt: skip
def test_the_chunked_pass_equals_the_step_by_step_one(chunks, k, reset):
    torch.manual_seed(chunks * k)
    lstm = nn.LSTM(12, 10)
    x = torch.randn(chunks * k, 12)
    state = (torch.randn(1, chunks, 10), torch.randn(1, chunks, 10))
    starts = (torch.rand(chunks * k) < reset).float()
    x1, x2 = x.clone().requires_grad_(), x.clone().requires_grad_()
    out1, (h1, c1) = lstm_over_chunks(x1, state, starts, lstm)
    out2, (h2, c2) = STEP_BY_STEP(x2, state, starts, lstm)
    for a, b in ((out1, out2), (h1, h2), (c1, c2)):
        assert torch.allclose(a, b, atol=1e-6)
    (out1**2).sum().backward()
    (out2**2).sum().backward()
    assert torch.allclose(x1.grad, x2.grad, atol=1e-5)


def test_an_episode_start_inside_a_chunk_cuts_the_memory():
    torch.manual_seed(0)
    lstm = nn.LSTM(4, 3)
    x = torch.randn(8, 4)
    state = (torch.randn(1, 1, 3), torch.randn(1, 1, 3))
    starts = torch.zeros(8)
    starts[5] = 1.0
    out, _ = lstm_over_chunks(x, state, starts, lstm)
    fresh, _ = lstm(x[5:].unsqueeze(1), (torch.zeros(1, 1, 3), torch.zeros(1, 1, 3)))
    assert torch.allclose(out[5:], fresh.squeeze(1), atol=1e-6)
    # the steps before are unchanged by what follows the cut
    other = x.clone()
    other[6:] += 1.0
    assert torch.allclose(lstm_over_chunks(other, state, starts, lstm)[0][:5], out[:5])


def test_the_buffer_hands_out_every_step_once_with_its_chunk_state():
    from gymnasium import spaces

    from taskdecomp.train.recurrent import ChunkedRolloutBuffer

    n_steps, n_envs, k = 16, 3, 4
    space = spaces.Dict({"image": spaces.Box(0, 255, (2,), np.uint8)})
    buffer = ChunkedRolloutBuffer(n_steps, space, spaces.Discrete(5), (n_steps, 1, n_envs, 2),
                                  "cpu", n_envs=n_envs)  # fmt: skip
    buffer.recurrence = k
    for step in range(n_steps):
        tag = np.array([[step, env] for env in range(n_envs)], dtype=np.uint8)
        buffer.hidden_states_pi[step] = np.array([[[step, env] for env in range(n_envs)]])
        buffer.observations["image"][step] = tag
        buffer.actions[step] = np.arange(n_envs)[:, None]
        buffer.pos += 1
    buffer.full = True
    np.random.seed(0)
    seen = []
    for sample in buffer.get(batch_size=8):
        image = sample.observations["image"].numpy().reshape(-1, k, 2)
        h = sample.lstm_states.pi[0].numpy()[0]  # (chunks, hidden)
        for chunk, state in zip(image, h, strict=True):
            steps, envs = chunk[:, 0], chunk[:, 1]
            assert list(steps) == list(range(steps[0], steps[0] + k)) and len(set(envs)) == 1
            assert steps[0] % k == 0 and list(state) == [steps[0], envs[0]]
            seen += [(int(s), int(e)) for s, e in chunk]
    assert sorted(seen) == [(s, e) for s in range(n_steps) for e in range(n_envs)]


@pytest.mark.slow
def test_rollout_workers_give_the_same_log_twice_and_train_alike(tmp_path):
    import csv

    from taskdecomp.train.config import TrainConfig
    from taskdecomp.train.trainer import train

    def log(name, **settings):
        config = TrainConfig(preset="paper", scene="medium", seed=3, n_envs=4, n_steps=64, batch_size=64,
                             frames=8 * 256, max_steps=150, eval_episodes=0, **settings)  # fmt: skip
        train(config, tmp_path / name, progress=False)
        with open(tmp_path / name / "log.csv") as handle:
            rows = list(csv.DictReader(handle))
        return [{k: v for k, v in r.items() if k not in ("fps", "seconds")} for r in rows]

    two = log("a", rollout_workers=2)
    assert log("b", rollout_workers=2) == two
    one = log("c")
    assert len(one) == len(two) == 8
    # the same envs and the same policy, only the sampling's random streams differ
    assert [r["frames"] for r in one] == [r["frames"] for r in two]
    assert one != two


def test_update_threads_serve_the_update_alone_and_repeat_a_run(tmp_path, monkeypatch):
    import csv

    from sb3_contrib import RecurrentPPO

    from taskdecomp.train.config import TrainConfig
    from taskdecomp.train.trainer import train

    seen = []
    update = RecurrentPPO.train

    def counted(self):
        seen.append(torch.get_num_threads())
        update(self)

    monkeypatch.setattr(RecurrentPPO, "train", counted)

    def log(name):
        config = TrainConfig(preset="paper", scene="medium", seed=5, n_envs=4, n_steps=64, batch_size=64,
                             frames=3 * 256, max_steps=100, eval_episodes=0,
                             update_threads=2)  # fmt: skip
        train(config, tmp_path / name, progress=False)
        with open(tmp_path / name / "log.csv") as handle:
            return [{k: v for k, v in r.items() if k not in ("fps", "seconds")}
                    for r in csv.DictReader(handle)]  # fmt: skip

    first = log("a")
    assert log("b") == first and len(first) == 3
    assert seen == [2] * 6 and torch.get_num_threads() == 1  # the rollouts keep one
    assert "update_threads" in TrainConfig(preset="paper", update_threads=2).overrides()
    assert (
        "update_threads" not in TrainConfig(preset="paper").overrides()
    )  # the published runs' identity


@pytest.mark.slow
@pytest.mark.parametrize("separate", [False, True], ids=["shared", "separate"])
def test_a_separate_critic_keeps_the_value_loss_off_the_policy(tmp_path, separate):
    from taskdecomp.train.config import TrainConfig
    from taskdecomp.train.trainer import load_model, train

    config = TrainConfig(preset="paper", scene="medium", seed=2, n_envs=4, n_steps=64, batch_size=64,
                         frames=2 * 256, max_steps=100, eval_episodes=0, observe_kind=True,
                         observe_route=True, navigation=True,
                         separate_critic=separate)  # fmt: skip
    train(config, tmp_path / "run", progress=False)
    _, model = load_model(tmp_path / "run")
    policy = model.policy
    space = model.observation_space
    space.seed(0)
    obs = {key: torch.as_tensor(np.stack([space[key].sample() for _ in range(6)]))
           for key in space.spaces}  # fmt: skip
    states = (torch.zeros(1, 6, 64), torch.zeros(1, 6, 64))
    policy.zero_grad()
    policy.predict_values(obs, states, torch.ones(6)).square().sum().backward()

    def moved(module: nn.Module) -> bool:
        return any(p.grad is not None and bool(p.grad.abs().sum() > 0) for p in module.parameters())

    assert moved(policy.value_net)
    # shared, the critic is a head on the policy's LSTM with the gradient stopped; separate,
    # the value loss trains the critic's own convolutions and LSTM. Never the policy's.
    assert not moved(policy.pi_features_extractor) and not moved(policy.lstm_actor)
    assert not moved(policy.action_net) and not moved(policy.mlp_extractor.policy_net)
    critic = [policy.vf_features_extractor, policy.lstm_critic]
    assert [module is not None and moved(module) for module in critic] == [separate] * 2
    assert ("separate_critic" in config.overrides()) is separate  # old runs keep their names
