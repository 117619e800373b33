"""The simulator: a MiniGrid env of a scene, its objects and its DFA state."""

from taskdecomp.simulator.env import HomeActions, SceneEnv
from taskdecomp.simulator.objects import Container, Movable, Support
from taskdecomp.simulator.registration import env_id, make_env
from taskdecomp.simulator.state import ObjectState, SimState

__all__ = [
    "Container",
    "HomeActions",
    "Movable",
    "ObjectState",
    "SceneEnv",
    "SimState",
    "Support",
    "env_id",
    "make_env",
]
