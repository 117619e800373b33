"""The ``taskdecomp`` command line.

Commands:
    scenes [PATH ...]             list the bundled scenes (and any scene files given)
    show SCENE_OR_PATH --out PNG  render a scene as it starts

Every bad input ends in one line on stderr naming the place at fault, exit status 2, and no
file written.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path

from taskdecomp.errors import TaskdecompError
from taskdecomp.scene import Scene, bundled_scenes, load_scene

__all__ = ["main"]


def _describe(scene: Scene) -> str:
    rooms = ", ".join(room.name for room in scene.rooms)
    things = ", ".join(f"{obj.name} ({obj.kind})" for obj in scene.objects)
    return (
        f"{scene.name:<10} {scene.width}x{scene.height}  rooms: {rooms}\n"
        f"{'':<10} objects: {things}\n"
        f"{'':<10} {scene.description}"
    )


def _cmd_scenes(args: argparse.Namespace) -> int:
    scenes = [load_scene(name) for name in bundled_scenes()] + [load_scene(p) for p in args.paths]
    for scene in scenes:
        print(_describe(scene))
    return 0


def write_atomically(path: Path, write) -> None:
    """Call ``write(tmp_path)`` and move the result to ``path`` only if it succeeded."""
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(handle)
    try:
        write(Path(tmp))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _cmd_show(args: argparse.Namespace) -> int:
    from PIL import Image

    from taskdecomp.simulator import make_env

    scene = load_scene(args.scene)
    env = make_env(scene, render_mode="rgb_array")
    env.reset(seed=args.seed)
    frame = env.get_full_render(highlight=False, tile_size=args.tile_size)
    env.close()
    out = Path(args.out)
    write_atomically(out, lambda tmp: Image.fromarray(frame).save(tmp, format="PNG"))
    print(f"{scene.name}: wrote {out} ({frame.shape[1]}x{frame.shape[0]} pixels)")
    print(env.pprint_grid())
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="taskdecomp",
        description="Turn a command to a home robot into sub-tasks and dense rewards.",
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    scenes = commands.add_parser("scenes", help="list the bundled scenes and any files given")
    scenes.add_argument("paths", nargs="*", metavar="PATH", help="scene files to check and list")
    scenes.set_defaults(run=_cmd_scenes)

    show = commands.add_parser("show", help="render a scene to a PNG")
    show.add_argument("scene", metavar="SCENE_OR_PATH", help="a bundled scene or a YAML file")
    show.add_argument("--out", required=True, help="the PNG to write")
    show.add_argument("--seed", type=int, default=1, help="seed of the start direction")
    show.add_argument("--tile-size", type=int, default=64, help="pixels per cell")
    show.set_defaults(run=_cmd_show)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except TaskdecompError as error:
        print(f"taskdecomp: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
