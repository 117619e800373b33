"""The labelling function of the simulator: which of a task spec's atoms hold in a SceneEnv.

Holds:
    EnvLabeller -- SceneEnv + automaton atoms -> the current letter (the bit mask of the
        atoms that hold) when called: ``on``/``in`` (the thing among the holder's items),
        ``open``/``closed`` (a door's or container's status; locked counts as closed),
        ``holding`` (carried), ``at`` (the room of the agent's cell; none in a doorway).
        A plain object, so the env pickles with it.
"""

from __future__ import annotations

from taskdecomp.ltl.formula import Atom
from taskdecomp.simulator.env import SceneEnv, _status

__all__ = ["EnvLabeller"]


class EnvLabeller:
    def __init__(self, env: SceneEnv, atoms: tuple[Atom, ...]) -> None:
        self.env = env
        self.atoms = tuple((atom.predicate, atom.args) for atom in atoms)

    def _holds(self, predicate: str, args: tuple[str, ...]) -> bool:
        env = self.env
        if predicate in ("on", "in"):
            thing = env.objects[args[0]]
            return any(item is thing for item in env._holder(args[1]).items)
        if predicate in ("open", "closed"):  # a door's or container's own status
            return (_status(env.objects[args[0]]) == "open") == (predicate == "open")
        if predicate == "holding":
            return env.carrying is not None and env.carrying is env.objects[args[0]]
        return env.scene.room_of(tuple(env.agent_pos)) == args[0]  # at

    def __call__(self) -> int:
        value = 0
        for i, (predicate, args) in enumerate(self.atoms):
            if self._holds(predicate, args):
                value |= 1 << i
        return value
