"""rl-starter-files' network, as a Stable-Baselines3 features extractor.

Holds:
    MiniGridCNN -- three small convolutions over MiniGrid's 7x7x3 view (16, 32, 64 channels,
        2x2 kernels, a 2x2 max-pool after the first), 64 features; with the sub-task index in
        the observation, its one-hot code is appended, and the observed vectors after it.
    vector_keys -- the vectors of an observation (its Box keys but the image), in the order
        the features append them.
    policy_kwargs -- the rest of that network for SB3's policies: an LSTM of 64 units, the
        critic's head reading it with the gradient stopped (or, separate, the critic's own
        convolutions and LSTM), and 64-unit tanh heads.

The image is fed as the integers MiniGrid encodes (no division by 255), as rl-starter-files
does.
"""

from __future__ import annotations

import math

import torch
from gymnasium import spaces
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from torch import nn

__all__ = ["VECTORS", "MiniGridCNN", "policy_kwargs", "vector_keys"]

#: the vectors of the published runs' observations, in the order their networks read them:
#: the target's compass, the sub-task's kind, the route (observations/plan.py)
VECTORS = ("target", "kind", "route")


def vector_keys(space: spaces.Dict) -> list[str]:
    """The Box keys of ``space`` but the image: VECTORS' in their order, then any other in
    the order of their names (an observation added later is read with no change here)."""
    boxes = {k for k, v in space.spaces.items() if isinstance(v, spaces.Box) and k != "image"}
    return [k for k in VECTORS if k in boxes] + sorted(boxes - set(VECTORS))


class MiniGridCNN(BaseFeaturesExtractor):
    """Image convolutions (+ the one-hot sub-task index and the vectors, when observed)."""

    def __init__(self, observation_space: spaces.Dict) -> None:
        image = observation_space["image"]
        assert image.shape is not None
        channels, height, width = image.shape  # SB3 gives images channels-first
        embedding = ((height - 1) // 2 - 2) * ((width - 1) // 2 - 2) * 64
        subtask = observation_space.spaces.get("subtask")
        extra = int(subtask.n) if isinstance(subtask, spaces.Discrete) else 0
        self.vectors = vector_keys(observation_space)  # in order: a run's network depends on it
        sizes = sum(math.prod(observation_space[key].shape or ()) for key in self.vectors)
        super().__init__(observation_space, features_dim=embedding + extra + sizes)
        self.image_conv = nn.Sequential(
            nn.Conv2d(channels, 16, (2, 2)),
            nn.ReLU(),
            nn.MaxPool2d((2, 2)),
            nn.Conv2d(16, 32, (2, 2)),
            nn.ReLU(),
            nn.Conv2d(32, 64, (2, 2)),
            nn.ReLU(),
            nn.Flatten(),
        )
        self.has_subtask = extra > 0

    def forward(self, observations: dict[str, torch.Tensor]) -> torch.Tensor:
        features = self.image_conv(observations["image"].float())
        if self.has_subtask:  # SB3 one-hot encodes a Discrete observation itself
            features = torch.cat([features, observations["subtask"].float().flatten(1)], dim=1)
        for key in self.vectors:
            features = torch.cat([features, observations[key].float().flatten(1)], dim=1)
        return features


def policy_kwargs(lstm_hidden_size: int, adam_eps: float, recurrent: bool) -> dict:
    """SB3's policy arguments. The LSTM is the actor's, and sb3-contrib stops the value
    loss's gradient where the critic's head reads it, so the value loss trains only that
    head (the separate critic, a research variant, is :mod:`taskdecomp.train.research`)."""
    kwargs = {
        "features_extractor_class": MiniGridCNN,
        "normalize_images": False,
        "net_arch": {"pi": [64], "vf": [64]},
        "activation_fn": nn.Tanh,
        # Adam over all parameters at once: a third of the optimizer's time on CPU, the same
        # numbers as one parameter at a time (a training log was checked equal)
        "optimizer_kwargs": {"eps": adam_eps, "foreach": True},
    }
    if recurrent:
        kwargs.update(lstm_hidden_size=lstm_hidden_size, shared_lstm=True, enable_critic_lstm=False)
    return kwargs
