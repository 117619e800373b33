"""taskdecomp: a person's command to a home robot -> sub-tasks and dense rewards.

The system of Petsanis et al., "Decomposing user-defined tasks in a reinforcement learning
setup using TextWorld" (Frontiers in Robotics and AI, 2023). Importing the package registers
its Gymnasium ids (``taskdecomp/Medium-v0``, ``taskdecomp/Medium-Dense-v0`` and the others).
"""

__version__ = "0.1.0"

from taskdecomp.errors import TaskdecompError  # noqa: E402
from taskdecomp.registry import register_envs  # noqa: E402

__all__ = ["TaskdecompError", "__version__"]

register_envs()
