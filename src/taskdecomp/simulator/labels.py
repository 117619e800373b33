"""The labelling function of the simulator: which of a task spec's atoms hold in a SceneEnv.

Holds:
    env_labeller -- SceneEnv + automaton atoms -> a function giving the current letter (the
        bit mask of the atoms that hold): ``on``/``in`` (the thing among the holder's items),
        ``open``/``closed`` (a door's or container's status; locked counts as closed),
        ``holding`` (carried), ``at`` (the room of the agent's cell; none in a doorway).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from taskdecomp.spec.formula import Atom

if TYPE_CHECKING:
    from taskdecomp.simulator.env import SceneEnv

__all__ = ["env_labeller"]


def _test(env: SceneEnv, atom: Atom) -> Callable[[], bool]:
    p, args = atom.predicate, atom.args
    if p in ("on", "in"):
        thing, holder = args
        return lambda: any(item is env.objects[thing] for item in env._holder(holder).items)
    if p == "open":
        return lambda: env.object_view(args[0]).status == "open"
    if p == "closed":
        return lambda: env.object_view(args[0]).status != "open"
    if p == "holding":
        return lambda: env.carrying is not None and env.carrying is env.objects[args[0]]
    room = args[0]
    return lambda: env.scene.room_of(tuple(env.agent_pos)) == room  # at


def env_labeller(env: SceneEnv, atoms: tuple[Atom, ...]) -> Callable[[], int]:
    """The letter of the env's current state over ``atoms``."""
    tests = [_test(env, atom) for atom in atoms]

    def letter() -> int:
        value = 0
        for i, test in enumerate(tests):
            if test():
                value |= 1 << i
        return value

    return letter
