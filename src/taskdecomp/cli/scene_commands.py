"""The scene commands: ``scenes`` (list and check) and ``show`` (render to a PNG)."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from taskdecomp.cli.common import SEED, add_yes_argument, bounded_int, output_file, reads_of
from taskdecomp.errors import TaskdecompError

if TYPE_CHECKING:
    from taskdecomp.scene import Scene

__all__ = ["add_commands"]


def _describe(scene: Scene) -> str:
    rooms = ", ".join(room.name for room in scene.rooms)
    things = ", ".join(f"{obj.name} ({obj.kind})" for obj in scene.objects)
    return (
        f"{scene.name:<10} {scene.width}x{scene.height}  rooms: {rooms}\n"
        f"{'':<10} objects: {things}\n"
        f"{'':<10} {scene.description}"
    )


def _cmd_scenes(args: argparse.Namespace) -> int:
    from taskdecomp.ltl import scene_spec
    from taskdecomp.scene import bundled_scenes, load_scene

    scenes = [load_scene(name) for name in bundled_scenes()] + [load_scene(p) for p in args.paths]
    for scene in scenes:
        scene_spec(scene)  # a scene file's default spec, checked as its plan would check it
    for scene in scenes:
        print(_describe(scene))
    return 0


def _cmd_show(args: argparse.Namespace) -> int:
    from taskdecomp.files import write_atomically
    from taskdecomp.scene import load_scene
    from taskdecomp.simulator import make_env

    out = output_file(args.out, args.force, "--out", reads_of(SCENE_OR_PATH=args.scene))
    assert out is not None
    scene = load_scene(args.scene)
    if args.minigrid and args.plan is not None:
        raise TaskdecompError("--plan draws on the floor plan: leave out --minigrid")
    env = make_env(scene, render_mode="rgb_array")
    env.reset(seed=args.seed)
    if args.minigrid:
        from PIL import Image

        frame = env.get_full_render(highlight=False, tile_size=args.tile_size)
        write_atomically(
            out, lambda tmp: Image.fromarray(frame).save(tmp, format="PNG"), args.force
        )
        size = (frame.shape[1], frame.shape[0])
    else:
        size = _draw(args, scene, int(env.agent_dir), out)
    env.close()
    print(f"{scene.name}: wrote {out} ({size[0]}x{size[1]} pixels)")
    print(env.pprint_grid())
    return 0


def _draw(args: argparse.Namespace, scene: Scene, direction: int, out) -> tuple[int, int]:
    """The floor plan (with ``--plan``, the plan's route and numbered sub-tasks) to ``out``."""
    import matplotlib.pyplot as plt

    from taskdecomp.files import write_atomically
    from taskdecomp.scene.picture import draw_scene

    route, title = None, f"{scene.name}: {scene.description}" if scene.description else scene.name
    if args.plan is not None:
        from taskdecomp.cli.common import spec_from, tasks_from
        from taskdecomp.planner.cache import optimal_plan_cached
        from taskdecomp.reward.route import plan_route
        from taskdecomp.scene.structure import require_structure

        words = argparse.Namespace(text=args.plan or None, object=None, support=None,
                                   room=None, yes=args.yes, spec=None)  # fmt: skip
        spec = spec_from(words, scene)
        tasks = tasks_from(words, scene, every=True) if spec is None else list(spec.objectives)
        require_structure(scene)
        plan, _ = optimal_plan_cached(scene, tasks, spec=spec)
        route = plan_route(scene, plan.commands, plan.subtasks, args.seed,
                           tasks[0] if spec is None else None, spec)  # fmt: skip
        mission = spec.text if spec is not None else "; ".join(t.mission for t in tasks)
        title = (
            f"{scene.name}: {mission}\n{len(plan.commands)} commands, {len(route.cells) - 1} steps"
        )
        for number, sub in enumerate(plan.subtasks, 1):
            print(f"  {number}. {sub.text}")
    figure = draw_scene(scene, direction, route, title)
    figure.canvas.draw()
    width, height = figure.canvas.get_width_height()
    write_atomically(out, lambda tmp: figure.savefig(tmp, format="png", dpi=100), args.force)
    plt.close(figure)
    return width, height


def _cmd_generate(args: argparse.Namespace) -> int:
    from taskdecomp.files import write_atomically
    from taskdecomp.scene import parse_scene
    from taskdecomp.scene.generate import GenerateError, generate_house
    from taskdecomp.scene.structure import require_structure

    out = output_file(args.out, args.force, "--out")
    assert out is not None
    try:
        text = generate_house(args.rooms, args.movables, args.locked, args.seed, args.objectives,
                              layout=args.layout)  # fmt: skip
    except GenerateError as error:
        raise TaskdecompError(f"generate: {error}") from None
    scene = parse_scene(text)  # the loader's checks, as for any file
    require_structure(scene)
    write_atomically(out, lambda tmp: tmp.write_text(text), args.force)
    print(_describe(scene))
    print(f"wrote {out}")
    return 0


def add_commands(commands) -> None:
    generate = commands.add_parser("generate", help="write a generated house as a scene file")
    generate.add_argument("--rooms", type=bounded_int(1, 64), default=4, help="rooms (1-64)")
    generate.add_argument("--movables", type=bounded_int(1, 16), default=3,
                          help="things to move; the first ones make the task (1-16)")  # fmt: skip
    generate.add_argument("--locked", type=bounded_int(0, 6), default=1,
                          help="locked doors, each with its key (0-6)")  # fmt: skip
    generate.add_argument("--objectives", type=bounded_int(1, 3), default=1,
                          help="objectives of the task (1-3)")  # fmt: skip
    generate.add_argument("--seed", type=SEED, default=1, help="same seed, same house")
    generate.add_argument(
        "--layout",
        choices=("grid", "home"),
        default="grid",
        help="grid: rooms on a grid, one door a side, one-cell furniture, one thing per holder "
        "(default; the study's houses); home: a hallway with rooms off both sides (several "
        "doors a side), rooms behind rooms, furniture over several cells, things stacked 2-3 "
        "a holder, keys in containers behind locked doors in a chain, a thing on the floor in "
        "a gap between two pieces of furniture",
    )
    generate.add_argument("--out", required=True, help="the scene file to write")
    generate.add_argument("--force", action="store_true", help="replace an existing --out file")
    generate.set_defaults(run=_cmd_generate)

    scenes = commands.add_parser("scenes", help="list the bundled scenes and any files given")
    scenes.add_argument("paths", nargs="*", metavar="PATH", help="scene files to check and list")
    scenes.set_defaults(run=_cmd_scenes)

    show = commands.add_parser(
        "show", help="draw a scene to a PNG: a labelled floor plan (--plan: with a plan's route)"
    )
    show.add_argument("scene", metavar="SCENE_OR_PATH", help="a bundled scene or a YAML file")
    show.add_argument("--out", required=True, help="the PNG to write")
    show.add_argument("--seed", type=SEED, default=1, help="seed of the start direction")
    show.add_argument(
        "--plan",
        nargs="?",
        const="",
        metavar="COMMAND",
        help='plan COMMAND (words, e.g. "put the apple on the table"; none: the scene\'s task) '
        "and draw the route walked and the sub-tasks, numbered",
    )
    add_yes_argument(show)
    show.add_argument(
        "--minigrid",
        action="store_true",
        help="the simulator's own tiles (what the agent is trained on) instead",
    )
    show.add_argument("--tile-size", type=bounded_int(4, 128), default=64,
                      help="with --minigrid: pixels per cell, 4 to 128 (default 64)")  # fmt: skip
    show.add_argument("--force", action="store_true", help="replace an existing --out file")
    show.set_defaults(run=_cmd_show)
