"""The reward schemes by name, and the shield each takes unless told.

A leaf module (it imports nothing), so the Gymnasium registry, the training config and the
reward wrapper share one table without importing each other.

The paper's 'dense' is the dense reward with the shield, its 'sparse' the sparse reward
without; potential-based shaping keeps Ng et al.'s guarantee only without the shield.
"""

__all__ = ["REWARDS"]

#: reward name -> the shield it takes unless told
REWARDS: dict[str, bool] = {"sparse": False, "dense": True, "potential": False}
