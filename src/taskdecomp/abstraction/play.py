"""Playing the compiled TextWorld game of a scene as text.

Holds:
    play -- compile (or reuse) the game and run a read-command loop on the Inform7 game.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable

import textworld

from taskdecomp.abstraction.game import compile_game
from taskdecomp.scene.model import Scene
from taskdecomp.task.model import Task

__all__ = ["play"]


def play(
    scene: Scene,
    tasks: list[Task],
    ask: Callable[[str], str] = input,
    say: Callable[[str], None] = print,
) -> int:
    """Play until won or the player types quit (or input ends); returns 0."""
    game = compile_game(scene, tasks)
    infos = textworld.EnvInfos(admissible_commands=True, won=True, moves=True)
    with warnings.catch_warnings():
        # Jericho says this of every TextWorld game; TextWorld keeps the score itself
        warnings.filterwarnings("ignore", message="Game .* is not fully supported")
        env = textworld.start(str(game.z8_path), request_infos=infos)
    state = env.reset()
    say(f"{scene.name}: {'; '.join(t.mission for t in tasks)}  (type 'quit' to stop)")
    say(state.feedback.strip())
    while not state["won"]:
        try:
            command = ask("> ").strip()
        except EOFError:
            break
        except UnicodeDecodeError:
            say("(that line is not UTF-8 text; type the command again)")
            continue
        if not command.isprintable() or "\ufffd" in command:
            say("(a command is printable text: that line holds control characters, a NUL or "
                "bytes that are not UTF-8; type it again)")  # fmt: skip
            continue
        if command in ("quit", "exit", "q"):
            break
        if command == "help":
            say("admissible: " + ", ".join(state["admissible_commands"]))
            continue
        state, _, _ = env.step(command)
        say(state.feedback.strip())
    if state["won"]:
        say(f"won in {state['moves']} moves")
    env.close()
    return 0
