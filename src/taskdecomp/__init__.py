"""taskdecomp: a person's command to a home robot -> sub-tasks and dense rewards.

The system of Petsanis et al., "Decomposing user-defined tasks in a reinforcement learning
setup using TextWorld" (Frontiers in Robotics and AI, 2023). Importing the package registers
its Gymnasium ids (``taskdecomp/Medium-v0`` and the others).
"""

from taskdecomp.errors import TaskdecompError
from taskdecomp.simulator.registration import register_envs

__all__ = ["TaskdecompError", "__version__"]
__version__ = "0.1.0"

register_envs()
