"""Training frames per second at Table A2 on the medium dense env, side by side in one run:
torch-ac's PPOAlgo (the paper's trainer, recurrence 8) with rl-starter-files' network,
sb3-contrib's whole-segment RecurrentPPO (recurrent-ppo-segment), ours (recurrent-ppo:
truncated BPTT, recurrence 8) in one process, with its update on 2 threads
(--update-threads 2) and with 2 rollout workers, and PPO without memory on the sub-task
index.

Each trainer is timed from a fresh policy (episodes run to the 1000-step limit) and from a
part-trained one (the published medium dense policy, whose episodes end every few dozen
steps inside the rollouts: the case where sequence handling costs most; for PPO without
memory, a policy trained here first); the weights are copied into each trainer's network.
Interleaved: every repeat times every trainer once, after one warm-up update. Frames per
CPU-second count the CPU of child processes too (torch-ac steps 15 of its 16 envs in
processes of its own; ours with rollout workers, in 2).

    python bench/trainer_fps.py [--updates 10] [--repeats 3]
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import time
from pathlib import Path

import numpy as np
import torch
import torch_ac
from torch import nn
from torch.distributions.categorical import Categorical

from taskdecomp.problem import resolve
from taskdecomp.reward import make_reward_env
from taskdecomp.train.backends import BACKENDS
from taskdecomp.train.config import TrainConfig
from taskdecomp.train.envs import PolicyObservation
from taskdecomp.train.trainer import _new_model

ROOT = Path(__file__).parents[1]
FRAMES = 2048  # an update at Table A2: 16 envs x 128 frames


class StarterModel(nn.Module, torch_ac.RecurrentACModel):
    """rl-starter-files' ACModel (image only, memory on): three convolutions, an LSTMCell of
    64 units, 64-unit tanh actor and critic heads."""

    def __init__(self, n_actions: int) -> None:
        super().__init__()
        self.image_conv = nn.Sequential(
            nn.Conv2d(3, 16, (2, 2)), nn.ReLU(), nn.MaxPool2d((2, 2)),
            nn.Conv2d(16, 32, (2, 2)), nn.ReLU(), nn.Conv2d(32, 64, (2, 2)), nn.ReLU(),
        )  # fmt: skip
        self.memory_rnn = nn.LSTMCell(64, 64)
        self.actor = nn.Sequential(nn.Linear(64, 64), nn.Tanh(), nn.Linear(64, n_actions))
        self.critic = nn.Sequential(nn.Linear(64, 64), nn.Tanh(), nn.Linear(64, 1))

    @property
    def memory_size(self) -> int:
        return 128

    def forward(self, obs, memory):
        x = obs.image.transpose(1, 3).transpose(2, 3)
        x = self.image_conv(x).reshape(x.shape[0], -1)
        hidden = self.memory_rnn(x, (memory[:, :64], memory[:, 64:]))
        dist = Categorical(logits=nn.functional.log_softmax(self.actor(hidden[0]), dim=1))
        return dist, self.critic(hidden[0]).squeeze(1), torch.cat(hidden, dim=1)

    def load_sb3(self, policy) -> None:
        """The weights of an SB3 LSTM policy of the same shape (ours)."""
        conv = policy.features_extractor.image_conv
        for mine, theirs in zip((0, 3, 5), (0, 3, 5), strict=True):
            self.image_conv[mine].load_state_dict(conv[theirs].state_dict())
        lstm = policy.lstm_actor
        self.memory_rnn.load_state_dict({
            "weight_ih": lstm.weight_ih_l0, "weight_hh": lstm.weight_hh_l0,
            "bias_ih": lstm.bias_ih_l0, "bias_hh": lstm.bias_hh_l0,
        })  # fmt: skip
        self.actor[0].load_state_dict(policy.mlp_extractor.policy_net[0].state_dict())
        self.actor[2].load_state_dict(policy.action_net.state_dict())
        self.critic[0].load_state_dict(policy.mlp_extractor.value_net[0].state_dict())
        self.critic[2].load_state_dict(policy.value_net.state_dict())


def _preprocess(obss, device=None):
    images = torch.tensor(np.array([obs["image"] for obs in obss]), dtype=torch.float)
    return torch_ac.DictList({"image": images})


def _cpu_seconds() -> float:
    """CPU seconds of this process and of its live child processes (env workers)."""
    total = time.process_time()
    me = str(os.getpid())
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if fields[1] == me:
            total += (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    return total


def time_torch_ac(updates: int, trained) -> tuple[float, float, float]:
    envs = []
    for index in range(16):
        env = PolicyObservation(make_reward_env("medium", reward="dense"))
        env.reset(seed=1 + index)
        envs.append(env)
    model = StarterModel(envs[0].action_space.n)
    if trained is not None:
        model.load_sb3(trained["recurrent"])
    algo = torch_ac.PPOAlgo(envs, model, "cpu", 128, 0.99, 0.001, 0.95, 0.01, 0.5, 0.5, 8,
                            1e-8, 0.2, 4, 256, _preprocess)  # fmt: skip
    exps, _ = algo.collect_experiences()
    algo.update_parameters(exps)  # warm-up
    wall, cpu, lengths = time.perf_counter(), _cpu_seconds(), []
    for _ in range(updates):
        exps, logs = algo.collect_experiences()
        algo.update_parameters(exps)
        lengths += logs["num_frames_per_episode"]
    return time.perf_counter() - wall, _cpu_seconds() - cpu, float(np.mean(lengths))


def time_ours(updates: int, trained, **settings) -> tuple[float, float, float]:
    config = TrainConfig(
        preset="paper", scene="medium", reward="dense", eval_episodes=0, **settings
    )
    model = _new_model(config, resolve(config))
    key = "recurrent" if BACKENDS[config.algorithm].recurrent else "ppo"
    if trained is not None:
        model.policy.load_state_dict(trained[key].state_dict())
    model.learn(FRAMES)  # warm-up
    wall, cpu = time.perf_counter(), _cpu_seconds()
    model.learn(updates * FRAMES, reset_num_timesteps=False)
    seconds, cpu = time.perf_counter() - wall, _cpu_seconds() - cpu
    lengths = [info["l"] for info in model.ep_info_buffer]
    model.get_env().close()
    return seconds, cpu, float(np.mean(lengths)) if lengths else float("nan")


TRAINERS = {
    "torch-ac PPOAlgo, recurrence 8 (the paper's)": time_torch_ac,
    "recurrent-ppo-segment (sb3-contrib RecurrentPPO)": lambda u, t: time_ours(
        u, t, algorithm="recurrent-ppo-segment"
    ),
    "recurrent-ppo (ours, recurrence 8), 1 process": lambda u, t: time_ours(u, t),
    "recurrent-ppo (ours, recurrence 8), update on 2 threads": lambda u, t: time_ours(
        u, t, update_threads=2
    ),
    "recurrent-ppo (ours, recurrence 8), 2 rollout workers": lambda u, t: time_ours(
        u, t, rollout_workers=2
    ),
    "ppo, sub-task index observed (no memory)": lambda u, t: time_ours(
        u, t, algorithm="ppo", observe_subtask=True
    ),
}


def trained_policies() -> dict:
    """The published medium dense policy (LSTM), and a PPO policy trained here on the
    sub-task index (with the navigation potential, which solves medium in a few dozen
    updates) until its episodes are short."""
    import tempfile

    from sb3_contrib import RecurrentPPO
    from stable_baselines3 import PPO

    from taskdecomp.train.trainer import train

    (recurrent,) = (ROOT / "docs/results/logs").glob(
        "medium__paper-q-segment-stop50__seed1__*/model.zip"
    )
    config = TrainConfig(preset="paper", scene="medium", algorithm="ppo", observe_subtask=True,
                         navigation=True, frames=60 * FRAMES, stop_when_solved=5,
                         eval_episodes=0)  # fmt: skip
    with tempfile.TemporaryDirectory() as folder:
        train(config, Path(folder) / "run", progress=False)
        ppo = PPO.load(Path(folder) / "run" / "model.zip", device="cpu").policy
    return {"recurrent": RecurrentPPO.load(recurrent, device="cpu").policy, "ppo": ppo}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--updates", type=int, default=10, help="timed updates of 2048 frames")
    parser.add_argument("--repeats", type=int, default=3, help="interleaved repeats")
    args = parser.parse_args()
    torch.set_num_threads(1)
    starts = {"fresh policy": None, "part-trained policy": trained_policies()}
    print(f"training frames per second, medium dense, Table A2 (16 envs x 128 frames, "
          f"{args.updates} timed updates after 1 warm-up, {args.repeats} interleaved repeats, "
          "1 torch thread unless said)")  # fmt: skip
    for start, trained in starts.items():
        results: dict[str, list] = {label: [] for label in TRAINERS}
        for _ in range(args.repeats):
            for label, timer in TRAINERS.items():
                results[label].append(timer(args.updates, trained))
        frames = args.updates * FRAMES
        paper = statistics.median(frames / wall for wall, _, _ in results[next(iter(TRAINERS))])
        print(f"\nfrom a {start}:")
        print(f"  {'trainer':<54} {'frames/s (range)':>22} {'x paper':>8} "
              f"{'frames/CPU-s':>13} {'episode':>8}")  # fmt: skip
        for label, runs in results.items():
            rates = [frames / wall for wall, _, _ in runs]
            per_cpu = statistics.median(frames / cpu for _, cpu, _ in runs)
            rate = statistics.median(rates)
            length = statistics.mean(length for _, _, length in runs)
            print(f"  {label:<54} {rate:>8,.0f} ({min(rates):,.0f}-{max(rates):,.0f}) "
                  f"{rate / paper:>7.2f}x {per_cpu:>13,.0f} {length:>8.0f}")  # fmt: skip
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"\npeak resident memory of this benchmark process: {peak:,.0f} MB")


if __name__ == "__main__":
    main()
