"""Training speed at Table A2's settings on the medium dense env: our trainer (sb3-contrib's
RecurrentPPO, and PPO on the observation with the sub-task index) beside torch-ac's PPOAlgo
(the paper's trainer) with rl-starter-files' network, in one run.

    python bench/trainer_fps.py [--updates 20]
"""

from __future__ import annotations

import argparse
import tempfile
import time

import torch
import torch_ac
from torch import nn
from torch.distributions.categorical import Categorical

from taskdecomp.reward import make_reward_env
from taskdecomp.train.config import TrainConfig
from taskdecomp.train.envs import PolicyObservation
from taskdecomp.train.trainer import train


class StarterModel(nn.Module, torch_ac.RecurrentACModel):
    """rl-starter-files' ACModel (image only, memory on): three convolutions, an LSTMCell of
    64 units, 64-unit tanh actor and critic heads."""

    def __init__(self, n_actions: int) -> None:
        super().__init__()
        self.image_conv = nn.Sequential(
            nn.Conv2d(3, 16, (2, 2)), nn.ReLU(), nn.MaxPool2d((2, 2)),
            nn.Conv2d(16, 32, (2, 2)), nn.ReLU(), nn.Conv2d(32, 64, (2, 2)), nn.ReLU(),
        )  # fmt: skip
        self.image_embedding_size = 64
        self.memory_rnn = nn.LSTMCell(64, 64)
        self.actor = nn.Sequential(nn.Linear(64, 64), nn.Tanh(), nn.Linear(64, n_actions))
        self.critic = nn.Sequential(nn.Linear(64, 64), nn.Tanh(), nn.Linear(64, 1))

    @property
    def memory_size(self) -> int:
        return 2 * self.image_embedding_size

    def forward(self, obs, memory):
        x = obs.image.transpose(1, 3).transpose(2, 3)
        x = self.image_conv(x).reshape(x.shape[0], -1)
        hidden = (memory[:, :64], memory[:, 64:])
        hidden = self.memory_rnn(x, hidden)
        embedding = hidden[0]
        memory = torch.cat(hidden, dim=1)
        dist = Categorical(logits=nn.functional.log_softmax(self.actor(embedding), dim=1))
        return dist, self.critic(embedding).squeeze(1), memory


def preprocess(obss, device=None):
    import numpy as np

    images = torch.tensor(
        np.array([obs["image"] for obs in obss]), device=device, dtype=torch.float
    )
    return torch_ac.DictList({"image": images})


def torch_ac_fps(updates: int) -> float:
    envs = []
    for index in range(16):
        env = PolicyObservation(make_reward_env("medium", reward="dense"))
        env.reset(seed=1 + index)
        envs.append(env)
    model = StarterModel(envs[0].action_space.n)
    algo = torch_ac.PPOAlgo(
        envs, model, "cpu", 128, 0.99, 0.001, 0.95, 0.01, 0.5, 0.5, 8, 1e-8, 0.2, 4, 256, preprocess
    )
    started = time.perf_counter()
    for _ in range(updates):
        exps, _ = algo.collect_experiences()
        algo.update_parameters(exps)
    return updates * 2048 / (time.perf_counter() - started)


def ours_fps(updates: int, **settings) -> float:
    config = TrainConfig(
        scene="medium", reward="dense", frames=updates * 2048, eval_episodes=0, **settings
    )
    with tempfile.TemporaryDirectory() as folder:
        summary = train(config, folder + "/run", progress=False)
    return summary["frames"] / summary["seconds"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--updates", type=int, default=20, help="updates of 2048 frames each")
    args = parser.parse_args()
    torch.set_num_threads(1)
    rates = {
        "torch-ac PPOAlgo, recurrence 8 (the paper's)": torch_ac_fps(args.updates),
        "ours: RecurrentPPO (PPO + LSTM)": ours_fps(args.updates),
        "ours: PPO, sub-task index observed": ours_fps(
            args.updates, algorithm="ppo", observe_subtask=True
        ),
    }
    print(f"training frames per second, medium dense, Table A2 ({args.updates} updates of 2048")
    print("frames, 16 envs, 1 torch thread; goal: at least 2x the paper's trainer)")
    paper = next(iter(rates.values()))
    for label, rate in rates.items():
        print(f"  {label:<46} {rate:>8,.0f} frames/s   {rate / paper:.2f}x")


if __name__ == "__main__":
    main()
