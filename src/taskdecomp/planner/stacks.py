"""The order of things on a support or in a container, which the TextWorld game does not keep.

Holds:
    Stacks -- per holder, its items bottom to top; which commands a state's stacks allow
        (a 'take X from H' only when X is on top) and how a command changes them.

Why. MiniGrid's holders are stacks: a pickup takes the top item, a drop puts on top. The
TextWorld rules let any item be taken from a holder, so a plan that puts the pear into the
fridge over the apple and then takes the apple is valid there and cannot be carried out in
the simulator. The planners keep the stacks beside the game state and take only from the top;
with at most one thing per holder, as in the bundled scenes, nothing changes.
"""

from __future__ import annotations

from taskdecomp.abstraction.commands import parse_game_command
from taskdecomp.scene.model import Scene

__all__ = ["Stacks"]


class Stacks:
    def __init__(self, scene: Scene, commands: list[str]) -> None:
        holders = [h.name for h in scene.holders]
        self.index = {name: i for i, name in enumerate(holders)}
        self.start = tuple(
            tuple(o.name for o in scene.objects if o.holder == name) for name in holders
        )
        self.scene = scene
        #: command -> (+1 adds / -1 takes, holder index, thing), None if it moves no stack;
        #: ``commands`` are read now, any other command when first met
        self.effect: dict[str, tuple[int, int, str] | None] = {}
        for text in commands:
            self.effect_of(text)

    def effect_of(self, text: str) -> tuple[int, int, str] | None:
        if text in self.effect:
            return self.effect[text]
        effect = None
        if text.split(" ", 1)[0] in ("take", "put", "insert"):
            command = parse_game_command(self.scene, text)
            if command.verb == "take" and command.target in self.index:
                effect = (-1, self.index[command.target], command.object)
            elif command.verb in ("put", "insert") and command.target in self.index:
                effect = (1, self.index[command.target], command.object)
        self.effect[text] = effect
        return effect

    def allows(self, stacks: tuple, command: str) -> bool:
        effect = self.effect_of(command)
        return effect is None or effect[0] > 0 or stacks[effect[1]][-1:] == (effect[2],)

    def after(self, stacks: tuple, command: str) -> tuple:
        effect = self.effect_of(command)
        if effect is None:
            return stacks
        sign, h, thing = effect
        items = stacks[h][:-1] if sign < 0 else (*stacks[h], thing)
        return stacks[:h] + (items,) + stacks[h + 1 :]
