"""How large a run's updates may be, and that the frames are whole updates.

Holds:
    MAX_UPDATE_FRAMES -- the most frames one update may gather.
    check_update_frames -- ConfigError for an update too large to allocate, or frames that are
        not a whole number of updates.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from taskdecomp.train.settings import ConfigError

if TYPE_CHECKING:
    from taskdecomp.train.config import TrainConfig

__all__ = ["MAX_UPDATE_FRAMES", "check_update_frames"]


#: the most frames one update may gather (its buffers are allocated at once)
MAX_UPDATE_FRAMES = 2**18


def check_update_frames(config: TrainConfig) -> None:
    """An update's frames fit in memory, and the frames are a whole number of updates (PPO
    trains whole updates: 2,048 frames at 32 x 128 a update would train 4,096)."""
    per, size = config.frames_per_update, f"procs {config.procs} x frames_per_proc "
    size += f"{config.frames_per_proc} = {config.frames_per_update:,} frames"
    if per > MAX_UPDATE_FRAMES:
        raise ConfigError(
            f"an update of {size} is more than the {MAX_UPDATE_FRAMES:,} one update "
            "may gather; lower --procs or --frames-per-proc"
        )
    if config.frames % per:
        low, high = config.frames // per * per, (config.frames // per + 1) * per
        raise ConfigError(
            f"frames (--frames) {config.frames:,} is not a whole number of updates "
            f"of {size}: PPO trains whole updates, so it would train {high:,}; give "
            + (f"--frames {low} or {high}" if low else f"--frames {high}")
        )
