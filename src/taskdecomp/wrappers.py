"""Wrappers for trainers that take any Gymnasium env.

Holds:
    BoxObservation -- the scene env's observation as a dict of Box spaces only, for a
        trainer's default network: ``PPO("MultiInputPolicy", BoxObservation(env))`` in plain
        Stable-Baselines3.

Why: the ids' observation is MiniGrid's: a text ``mission`` space, which SB3 (and most
trainers) cannot encode, and a 7x7x3 uint8 image, which SB3 takes for a picture and feeds
to its Atari CNN, whose 8x8 kernel does not fit. Here the image is a float Box in [0, 1]
(flattened by SB3's ``CombinedExtractor``), the discrete parts are one-hot, and the mission
is left out (it is the same in every episode of an env) unless asked for, as UTF-8 codes.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

__all__ = ["BoxObservation"]

#: bytes kept of the mission when ``mission=True``
MISSION_BYTES = 128


def _image_scale() -> np.ndarray:
    """Per channel, the largest code MiniGrid (with taskdecomp's kinds) writes."""
    from minigrid.core.constants import COLOR_TO_IDX, OBJECT_TO_IDX, STATE_TO_IDX

    import taskdecomp.simulator.objects  # noqa: F401  (adds the kinds to OBJECT_TO_IDX)

    return np.array(
        [max(OBJECT_TO_IDX.values()), max(COLOR_TO_IDX.values()), max(STATE_TO_IDX.values())],
        dtype=np.float32,
    )


class BoxObservation(gym.ObservationWrapper):
    """Every part of the observation a ``Box``: ``image`` as float32 in [0, 1] (each channel
    over its largest code), each ``Discrete`` part (``direction``, ``subtask``) one-hot, the
    vectors (``target``, ``kind``, ``route``) as they are; ``mission`` left out, or with
    ``mission=True`` its UTF-8 bytes (first 128, zero-padded) as a uint8 vector.

    Example:
        >>> import gymnasium as gym
        >>> import taskdecomp
        >>> env = BoxObservation(gym.make("taskdecomp/Medium-Dense-v0"))
        >>> sorted(env.observation_space.spaces)
        ['direction', 'image']
        >>> obs, info = env.reset(seed=1)
        >>> obs["image"].dtype, float(obs["image"].max()) <= 1.0, obs["direction"].sum()
        (dtype('float32'), True, np.float32(1.0))
    """

    def __init__(self, env: gym.Env, mission: bool = False) -> None:
        super().__init__(env)
        space = env.observation_space
        if not isinstance(space, spaces.Dict) or "image" not in space.spaces:
            raise TypeError(f"BoxObservation wraps a scene env's Dict observation, not {space}")
        self.mission = mission
        self.scale = _image_scale()
        parts: dict[str, spaces.Space] = {}
        for key, part in space.spaces.items():
            if key == "image":
                parts[key] = spaces.Box(0.0, 1.0, part.shape, np.float32)
            elif isinstance(part, spaces.Discrete):
                parts[key] = spaces.Box(0.0, 1.0, (int(part.n),), np.float32)
            elif isinstance(part, spaces.Box):
                parts[key] = part
            elif key == "mission" and mission:
                parts[key] = spaces.Box(0, 255, (MISSION_BYTES,), np.uint8)
        self.observation_space = spaces.Dict(parts)

    def observation(self, observation: dict[str, Any]) -> dict[str, np.ndarray]:
        out: dict[str, np.ndarray] = {}
        for key, part in self.observation_space.spaces.items():  # type: ignore[attr-defined]
            value = observation[key]
            if key == "image":
                out[key] = np.minimum(np.asarray(value, np.float32) / self.scale, 1.0)
            elif key == "mission":
                codes = np.zeros(MISSION_BYTES, np.uint8)
                raw = str(value).encode()[:MISSION_BYTES]
                codes[: len(raw)] = np.frombuffer(raw, np.uint8)
                out[key] = codes
            elif isinstance(self.env.observation_space[key], spaces.Discrete):  # type: ignore[index]
                hot = np.zeros(part.shape, np.float32)
                hot[int(value)] = 1.0
                out[key] = hot
            else:
                out[key] = np.asarray(value, part.dtype)
        return out
