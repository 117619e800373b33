"""A scene drawn as a floor plan for people: rooms named, each kind of furniture and thing
its own look, every object labelled, one legend; optionally a plan's route over it.

Holds:
    look_of -- the look of an object (bed, sofa, shelf, ... apple, book, key, mug, ...) from
        its name and kind: what the legend calls it, a face colour and hatch (furniture), a
        marker (things).
    draw_scene -- the figure: walls, rooms, doors (open, closed, locked), furniture over all
        its cells drawn once, things where they start (on or in their holder), the robot
        facing its start direction; with a ``route``, the path walked coloured by sub-task
        and each sub-task numbered where it is done.
    Route -- the cells the robot walks and the sub-task in progress at each, the cells where
        each sub-task is done, and the sub-tasks' texts.

The simulator's own picture (MiniGrid's tiles, what the agent is trained on) stays
``taskdecomp show --minigrid``; this one is for reading.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from taskdecomp.scene.model import Cell, Scene, SceneObject

__all__ = ["FURNITURE", "THINGS", "Route", "draw_scene", "look_of"]

#: furniture looks: (the legend's name, the words of a name that call for it, colour, hatch)
FURNITURE: tuple[tuple[str, tuple[str, ...], str, str], ...] = (
    ("bed", ("bed", "cot"), "#c9a0dc", ".."),
    ("sofa", ("sofa", "couch", "bench"), "#e8a87c", "oo"),
    ("shelf", ("shelf", "bookshelf", "rack", "stand"), "#b5895a", "---"),
    ("drawer", ("drawer", "filing"), "#d4b483", "++"),
    ("wardrobe", ("wardrobe", "cabinet", "sideboard", "closet"), "#8d6e63", "||"),
    ("fridge", ("fridge", "refrigerator", "freezer", "washing"), "#90caf9", "xx"),
    ("table", ("table", "desk", "counter", "workbench"), "#9ccc65", ""),
    ("box", ("box", "chest", "basket", "trunk", "bin", "toolbox"), "#ffe082", "//"),
)
#: thing looks: (the legend's name, words, marker)
THINGS: tuple[tuple[str, tuple[str, ...], str], ...] = (
    ("apple", ("apple", "fruit", "orange", "pear"), "o"),
    ("book", ("book", "notebook", "magazine", "newspaper", "pen", "comb"), "s"),
    ("key", ("key",), "$\u26b7$"),
    ("mug", ("mug", "cup", "jar", "glass", "bowl", "vase"), "^"),
    ("ball", ("ball", "toy"), "h"),
    ("plate", ("plate", "dish"), "D"),
    ("clothes", ("sock", "hat", "shoe", "towel"), "p"),
)
#: MiniGrid's colour names as drawn
COLOURS = {"red": "#e53935", "green": "#43a047", "blue": "#1e88e5", "purple": "#8e24aa",
           "yellow": "#fdd835", "grey": "#757575"}  # fmt: skip
ROOM_TINTS = ("#eef5ff", "#fff4e6", "#eefaf0", "#fbeefa", "#f6f6e6", "#e9f7f7", "#f3eefc")
LABEL_BOX = {"boxstyle": "round,pad=0.1", "fc": "white", "alpha": 0.7, "linewidth": 0}
STAGES = ("#1565c0", "#c62828", "#2e7d32", "#6a1b9a", "#ef6c00", "#00838f", "#ad1457")


@dataclass(frozen=True)
class Look:
    name: str
    colour: str
    hatch: str = ""
    marker: str = ""


@dataclass(frozen=True)
class Route:
    #: the robot's cell at each step (its start first) and the sub-task (0-based) in progress
    cells: tuple[Cell, ...]
    stages: tuple[int, ...]
    #: per sub-task, the robot's cell when it was done, and the cell it faced
    done_at: tuple[tuple[Cell, Cell], ...]
    texts: tuple[str, ...]


def look_of(obj: SceneObject) -> Look:
    words = obj.name.lower().replace("_", " ").split()
    if obj.is_holder:
        for name, calls, colour, hatch in FURNITURE:
            if any(word in calls for word in words):
                return Look(name, colour, hatch)
        return Look("box" if obj.spec.holds == "in" else "table", "#bdbdbd", "")
    for name, calls, marker in THINGS:
        if any(word in calls for word in words) or (name == "key" and obj.spec.unlocks):
            return Look(name, COLOURS.get(obj.color, "#555555"), marker=marker)
    return Look("other thing", COLOURS.get(obj.color, "#555555"), marker="X")


def _box(cells) -> tuple[int, int, int, int]:
    xs, ys = [c[0] for c in cells], [c[1] for c in cells]
    return min(xs), min(ys), max(xs) - min(xs) + 1, max(ys) - min(ys) + 1


def draw_scene(scene: Scene, direction: int = 0, route: Route | None = None, title: str = ""):
    """The figure of ``scene`` (y down, as the map is written), one inch per four cells at
    most 8 inches wide; the legend under it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Rectangle

    scale = min(0.75, 8.0 / scene.width)  # inches per cell
    width = max(6.0, min(8.0, scene.width * scale))
    looks = {look_of(o).name for o in scene.objects if not o.spec.door}
    looks |= {f"door {o.state}" for o in scene.door_objects}
    kinds_rows = -(-(len(looks) + 2) // 4)  # the legend's rows: kinds, the robot, closed
    tasks_rows = -(-len(route.texts) // 2) if route is not None else 0
    legend_height = 0.15 + 0.15 * kinds_rows + (0.25 + 0.15 * tasks_rows if tasks_rows else 0)
    map_height = scene.height * scale + (0.5 if title else 0.1)
    figure = plt.figure(figsize=(width, map_height + legend_height))
    halves: Any = figure.subfigures(2, 1, height_ratios=[map_height, legend_height])
    top, bottom = halves
    axis = top.add_axes((0.01, 0.01, 0.98, 0.98 - (0.45 / map_height if title else 0)))
    axis.set_xlim(0.6, scene.width - 0.6)  # the outer walls a strip, not a whole cell
    axis.set_ylim(scene.height - 0.6, 0.6)  # y down, as the map is written
    axis.set_aspect("equal")
    axis.axis("off")
    small = 6 if scale < 0.35 else 7 if scale < 0.6 else 8
    axis.add_patch(Rectangle((0, 0), scene.width, scene.height, color="#424242", linewidth=0))
    for index, room in enumerate(scene.rooms):
        for x, y in room.cells:  # a little over the cell's edges: no seams between cells
            axis.add_patch(Rectangle((x - 0.02, y - 0.02), 1.04, 1.04, linewidth=0,
                                     color=ROOM_TINTS[index % len(ROOM_TINTS)]))  # fmt: skip
    taken = {c for o in scene.objects for c in o.covers} | {scene.agent_cell}
    for room in scene.rooms:
        corner = min(room.cells - taken or room.cells, key=lambda c: (c[1], c[0]))
        axis.text(corner[0] + 0.05, corner[1] + 0.05, room.name, fontsize=small, va="top",
                  style="italic", color="#37474f", zorder=6, bbox=LABEL_BOX)  # fmt: skip
    legend: dict[str, object] = {}
    for door in scene.door_objects:
        x, y = door.cell
        axis.add_patch(Rectangle((x, y), 1, 1, color="#e0e0e0", linewidth=0))
        state = door.state or "closed"
        face = {"open": "#ffffff", "closed": "#8d6e63"}.get(state, COLOURS.get(door.color, "k"))
        axis.add_patch(Rectangle((x + 0.1, y + 0.1), 0.8, 0.8, facecolor=face,
                                 edgecolor="#3e2723", linewidth=1.2, zorder=3))  # fmt: skip
        if state == "locked":
            axis.plot(x + 0.5, y + 0.45, marker="o", color="#212121", markersize=4, zorder=4)
            axis.plot(x + 0.5, y + 0.6, marker="^", color="#212121", markersize=4, zorder=4)
        legend.setdefault(f"door ({state})", Patch(facecolor=face, edgecolor="#3e2723"))
    stacks: dict[str, list[SceneObject]] = {}
    for obj in scene.objects:
        if obj.holder is not None:
            stacks.setdefault(obj.holder, []).append(obj)
    for obj in scene.holders:
        look = look_of(obj)
        x, y, w, h = _box(obj.covers)  # one piece over all its cells
        closed = obj.spec.opens and obj.state != "open"
        axis.add_patch(Rectangle((x + 0.06, y + 0.06), w - 0.12, h - 0.12, facecolor=look.colour,
                                 hatch=look.hatch, edgecolor="#3e2723", linewidth=1.0,
                                 linestyle="--" if closed else "-", zorder=3))  # fmt: skip
        inside = [t.name for t in stacks.get(obj.name, [])]
        label = obj.name + (f"\n({', '.join(inside)})" if inside else "")
        axis.text(x + w / 2, y + h - 0.08, label, ha="center", va="bottom", fontsize=small - 1,
                  zorder=7, bbox={"boxstyle": "round,pad=0.1", "fc": "white", "alpha": 0.75,
                                  "linewidth": 0})  # fmt: skip
        legend.setdefault(look.name, Patch(facecolor=look.colour, hatch=look.hatch,
                                           edgecolor="#3e2723"))  # fmt: skip
        for number, thing in enumerate(stacks.get(obj.name, [])):
            at = (x + 0.28 + 0.3 * (number % 3), y + 0.3 + 0.25 * (number // 3))
            _thing(axis, thing, at, None, legend)
    for obj in scene.objects:
        if obj.is_movable and obj.holder is None:
            _thing(axis, obj, (obj.cell[0] + 0.5, obj.cell[1] + 0.45), small, legend)
    _robot(axis, scene.agent_cell, direction)
    legend["robot (start)"] = Line2D([], [], marker=">", color="#212121", linestyle="none")
    legend["closed container"] = Patch(facecolor="white", edgecolor="#3e2723", linestyle="--")
    if route is not None:
        _route(axis, route, legend)
    kinds = {k: v for k, v in legend.items() if not k[0].isdigit()}
    bottom.legend(list(kinds.values()), list(kinds), loc="upper center", ncol=4, fontsize=7,
                  frameon=False)  # fmt: skip
    if route is not None:
        steps = {wrap(k, 48): v for k, v in legend.items() if k[0].isdigit()}
        bottom.legend(list(steps.values()), list(steps), loc="lower center", ncol=2,
                      fontsize=7, frameon=False, title="the plan's sub-tasks, where each is "
                      "done", title_fontsize=7)  # fmt: skip
    if title:
        top.suptitle(title, fontsize=9)
    return figure


def wrap(text: str, width: int) -> str:
    import textwrap

    return "\n".join(textwrap.wrap(text, width)) or text


def _thing(axis, obj: SceneObject, at: tuple[float, float], small, legend) -> None:
    """A thing's marker at ``at``, named under it unless ``small`` is None (its holder's
    label names it)."""
    from matplotlib.lines import Line2D

    look = look_of(obj)
    size = 11 if look.marker.startswith("$") else 7
    axis.plot(*at, marker=look.marker, color=look.colour, markeredgecolor="#212121",
              markersize=size, markeredgewidth=0.6, linestyle="none", zorder=8)  # fmt: skip
    if small is not None:
        axis.text(at[0], at[1] + 0.15, obj.name, ha="center", va="top", fontsize=small - 1,
                  zorder=9)  # fmt: skip
    legend.setdefault(look.name, Line2D([], [], marker=look.marker, color="#9e9e9e",
                                        markeredgecolor="#212121", linestyle="none",
                                        markersize=size))  # fmt: skip


def _robot(axis, cell: Cell, direction: int) -> None:
    marker = (">", "v", "<", "^")[direction % 4]
    axis.plot(cell[0] + 0.5, cell[1] + 0.5, marker=marker, color="#212121", markersize=11,
              linestyle="none", zorder=10)  # fmt: skip


def _route(axis, route: Route, legend) -> None:
    """The path walked, a colour per sub-task (shifted a little per sub-task so that a way
    walked twice shows twice), and a numbered disc where each sub-task is done."""
    from matplotlib.lines import Line2D

    used: list[tuple[float, float]] = []
    for stage in range(len(route.texts)):
        colour = STAGES[stage % len(STAGES)]
        shift = 0.12 * ((stage % 5) - 2)
        indices = [i for i, s in enumerate(route.stages) if s == stage]
        if indices:
            start = max(indices[0] - 1, 0)  # joined to where the last sub-task ended
            cells = route.cells[start : indices[-1] + 1]
            xs = [c[0] + 0.5 + shift for c in cells]
            ys = [c[1] + 0.5 + shift for c in cells]
            axis.plot(xs, ys, color=colour, linewidth=2.0, alpha=0.85, zorder=5,
                      solid_capstyle="round")  # fmt: skip
        if stage >= len(route.done_at):
            continue  # not done in the simulator (the route's env ended before)
        (ax, ay), (fx, fy) = route.done_at[stage]
        spot = (ax + 0.5 + 0.2 * (fx - ax), ay + 0.5 + 0.2 * (fy - ay))  # leaning to the thing
        mx, my = spot[0] + 0.45 * used.count(spot), spot[1]  # side by side where they meet
        used.append(spot)
        axis.text(mx, my, str(stage + 1), ha="center", va="center", fontsize=8, color="white",
                  weight="bold", zorder=11, bbox={"boxstyle": "circle,pad=0.2", "fc": colour,
                                                  "ec": "white"})  # fmt: skip
        legend[f"{stage + 1}. {route.texts[stage]}"] = Line2D([], [], color=colour, linewidth=2)
