"""Planning and verifying generated houses as they grow: rooms, movables, objectives.

For each house (``taskdecomp.scene.generate.generate_house``, seed 1): the time to build the
TextWorld game and ground its rules (the first run; the Inform7 compile is not needed to
plan and is cached by content when it runs), the optimal planner's A* on the grounded game
(the cached case), TextWorld's breadth-first search and Table A1's Q-learning beside it where
they finish within their budgets, and verify's Theorem 1 check (several objectives: as one final
state, their spec): 'Thm 1' is the shortest solution with the sub-tasks from the first
direction, 'optimum' the goal alone's, or, past the budget, the least it can be (A*'s
frontier) and the most (the sub-tasks' solution), and 'verify' the check's time, both
searches from every direction, proven or not. A search past its budget is '>budget'. 'sim'
is A*'s plan carried out in the simulator from every start direction, as ``taskdecomp plan``
does before it prints it: 'ok', with the things in the way it moved aside, or 'refused'.

Then homes as a person draws them, beside generated ones that look like them: the
hand-drawn homes of tests/data/homes (a hallway with several doors a side, furniture over
several cells, stacks, keys in drawers) and houses of ``taskdecomp generate --layout home``
(seed 1), measured alike; the Q-learning and BFS columns where the home has at most
--q-rooms and --bfs-rooms rooms.
Writes the plot (the grid houses' A* time) to docs/results/scaling/scaling.png, or --plot;
--replot TXT redraws it from a run's printed output (bench/results/scaling.txt) without
measuring anything. Runs with
an empty cache folder of its own, so 'build' grounds each home (the first one also parses
TextWorld's logic and grammar).

    python bench/scaling.py [--quick] [--homes-only] [--plot PNG]
    python bench/scaling.py --replot bench/results/scaling.txt
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

from taskdecomp.abstraction.game import build_game
from taskdecomp.ltl import spec_of_tasks
from taskdecomp.planner import QLearningConfig, TextWorldModel, q_learning, shortest_plan
from taskdecomp.planner.execute import CarryOutError, carry_out
from taskdecomp.planner.grounded import GroundedGame, optimal_plan
from taskdecomp.planner.subtasks import merge
from taskdecomp.scene import Scene, load_scene, parse_scene
from taskdecomp.scene.generate import GenerateError, generate_house
from taskdecomp.task import make_task
from taskdecomp.verify import SceneDFA, VerifyReport
from taskdecomp.verify.checks import check_theorem
from taskdecomp.verify.search import DEFAULT_STATE_BUDGET

PLOT = Path(__file__).parents[1] / "docs" / "results" / "scaling" / "scaling.png"
#: the homes written by hand, as a person describes their home
HAND_DRAWN = Path(__file__).parents[1] / "tests" / "data" / "homes"
#: generated homes (rooms, movables, locked, objectives), seed 1: the sizes of the
#: hand-drawn ones (house14: 14 rooms, 8 movables, 2 locks in a chain) and between
GENERATED_HOMES = ((4, 3, 1, 1), (8, 3, 2, 1), (8, 4, 2, 2), (14, 8, 2, 1), (14, 6, 2, 2))


def house(rooms: int, movables: int, objectives: int):
    locked = min(rooms - 1, 1 if rooms <= 4 else 2)
    scene = parse_scene(generate_house(rooms, movables, locked, 1, objectives))
    tasks = [make_task(scene, **o) for o in scene.objectives]
    return scene, tasks, locked


def measure(rooms, movables, objectives, args) -> dict:
    scene, tasks, locked = house(rooms, movables, objectives)
    return measure_scene(scene, tasks, locked, movables, args)


def measure_scene(scene: Scene, tasks, locked: int, movables: int, args) -> dict:
    rooms, objectives = len(scene.rooms), len(tasks)
    row = {"rooms": rooms, "movables": movables, "objectives": objectives, "locked": locked}
    started = time.perf_counter()
    game = build_game(scene, tasks)
    grounded = GroundedGame(game)
    row["build"] = time.perf_counter() - started
    result = optimal_plan(grounded, args.budget)
    row["astar"] = result.seconds if result.plan else None
    row["states"] = result.states_explored
    row["length"] = len(result.plan) if result.plan else None
    if rooms <= args.bfs_rooms:
        bfs = shortest_plan(TextWorldModel(game), args.bfs_budget)
        row["bfs"] = bfs.seconds if bfs.plan else None
        # TextWorld's rules take from anywhere in a holder, MiniGrid from its top only (which
        # A* keeps): breadth-first search on the rules may find a shorter plan, never a longer
        assert bfs.plan is None or result.plan is None or len(bfs.plan) <= len(result.plan)
    if rooms <= args.q_rooms:
        learned = q_learning(TextWorldModel(game), QLearningConfig(), 1, args.q_seconds)
        row["qlearning"] = learned.seconds if learned.plan else None
        row["q_found"] = learned.plan is not None
    commands = result.plan
    if commands:
        try:
            commands, repairs = carry_out(scene, tasks, None, commands, grounded)
            row["sim"] = f"ok ({len(repairs)} aside)" if repairs else "ok"
        except CarryOutError:
            row["sim"] = "refused"
    if commands and rooms <= args.verify_rooms:
        subtasks = merge(scene, commands)
        # several objectives: one final state, the spec of them all
        spec = spec_of_tasks(scene, tasks) if objectives > 1 else None
        dfa = SceneDFA(scene, tasks[-1], spec)
        report = VerifyReport(scene, tasks[-1], tuple(subtasks), 1000, spec=spec)
        started = time.perf_counter()
        # verify's Theorem 1 check: the sub-tasks' search, then the goal alone's, which ends
        # once the sub-tasks' solution is proven shortest, and is not run again for the
        # other directions once one is past the budget
        check = check_theorem(report, dfa, args.verify_budget)
        row["verify_seconds"] = time.perf_counter() - started
        (ours, free), *_ = report.optimum.values()  # the first direction's
        row["theorem1"] = ours.length if check.passed and ours is not None else None
        bounds = list(report.goal_alone_bounds.values())
        # the goal alone's optimum from the first direction, or the bounds on it
        if free is not None:
            row["optimum"] = str(free.length)
        elif bounds:
            lower, upper = bounds[0]
            row["optimum"] = f"{lower}..{upper if upper is not None else '?'}"
    return row


def fmt(value) -> str:
    if value is None:
        return ">budget"
    if value < 0.01:
        return f"{value * 1000:.1f} ms"
    return f"{value * 1000:.0f} ms" if value < 1 else f"{value:.1f} s"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="2-8 rooms only")
    parser.add_argument("--homes-only", action="store_true", help="the homes' table alone")
    parser.add_argument("--plot", type=Path, default=PLOT, help="where the plot goes")
    parser.add_argument("--replot", metavar="TXT", help="redraw the plot from printed output")
    parser.add_argument("--budget", type=int, default=300_000, help="A* states")
    parser.add_argument("--bfs-budget", type=int, default=20_000)
    parser.add_argument("--bfs-rooms", type=int, default=4)
    parser.add_argument("--q-rooms", type=int, default=4)
    parser.add_argument("--q-seconds", type=float, default=10.0)
    parser.add_argument("--verify-rooms", type=int, default=16)
    parser.add_argument(
        "--verify-budget",
        type=int,
        default=DEFAULT_STATE_BUDGET,
        help="states per search (default: verify's)",
    )
    args = parser.parse_args()
    if args.replot:  # no measuring: the plot from a run's printed table
        plot(read_rows(Path(args.replot)), args.plot)
        return
    # an empty cache folder: each home grounded here, not read from an earlier run's
    # (taskdecomp.planner.grounding); the first build parses TextWorld's logic too
    os.environ["TASKDECOMP_CACHE"] = tempfile.mkdtemp(prefix="scaling-")
    sizes = () if args.homes_only else (2, 4, 8) if args.quick else (2, 4, 8, 16, 32)
    rows = []
    if sizes:
        print("generated houses (seed 1; locked doors: 1 up to 4 rooms, then 2); times on this "
              "machine")  # fmt: skip
        print(HEADER)
    for rooms in sizes:
        for movables in (1, 3, 6):
            for objectives in (1, 2, 3):
                if objectives > movables:
                    continue
                try:
                    row = measure(rooms, movables, objectives, args)
                except GenerateError:  # too many things for the rooms' places
                    print(f"{rooms:>5} {movables:>3} {objectives:>3}  (no such house)")
                    continue
                rows.append(row)
                print(line(row), flush=True)
    print()
    print("homes: drawn by hand (tests/data/homes) and generated (--layout home, seed 1)")
    print(f"{'home':<20} {HEADER}")
    for label, scene in homes():
        tasks = [make_task(scene, **o) for o in scene.objectives]
        if not tasks:
            print(f"{label:<20} (no task in the file)")
            continue
        locked = sum(d.state == "locked" for d in scene.door_objects)
        movables = sum(o.kind == "movable" for o in scene.objects)
        print(f"{label:<20} {line(measure_scene(scene, tasks, locked, movables, args))}",
              flush=True)  # fmt: skip
    if rows:
        plot(rows, args.plot)
        shown = args.plot.resolve()
        root = Path(__file__).parents[1].resolve()
        print(f"plot: {shown.relative_to(root) if shown.is_relative_to(root) else shown}")


HEADER = (f"{'rooms':>5} {'mov':>3} {'obj':>3} {'lock':>4} {'build':>8} {'A*':>8} {'states':>8} "
          f"{'length':>6} {'BFS':>8} {'Q-learn':>8} {'Thm 1':>8} {'optimum':>8} "
          f"{'verify':>8}  sim")  # fmt: skip


def line(row) -> str:
    """A row of the table, under HEADER."""
    q = row.get("qlearning", "-") if "qlearning" in row else "-"
    return (f"{row['rooms']:>5} {row['movables']:>3} {row['objectives']:>3} {row['locked']:>4} "
            f"{fmt(row['build']):>8} {fmt(row['astar']):>8} {row['states']:>8,} "
            f"{row['length'] if row['length'] else '-':>6} "
            f"{fmt(row['bfs']) if 'bfs' in row else '-':>8} "
            f"{fmt(q) if q != '-' else '-':>8} "
            f"{_theorem(row):>8} {row.get('optimum', '-'):>8} {_verify_time(row):>8}  "
            f"{row.get('sim', '-')}")  # fmt: skip


def homes():
    """(label, scene): the hand-drawn homes by file name, then the generated ones."""
    for path in sorted(HAND_DRAWN.glob("*.yaml")):
        yield path.stem, load_scene(path)
    for rooms, movables, locked, objectives in GENERATED_HOMES:
        text = generate_house(rooms, movables, locked, 1, objectives, layout="home")
        yield f"generated {rooms}/{movables}/{objectives}", parse_scene(text)


def _theorem(row) -> str:
    """Theorem 1's shortest solution from the first direction, or why there is none."""
    if "theorem1" not in row:
        return "-"
    return str(row["theorem1"]) if row["theorem1"] is not None else ">budget"


def _verify_time(row) -> str:
    """Both searches from every direction, whether or not the goal alone was proven."""
    return fmt(row["verify_seconds"]) if "verify_seconds" in row else "-"


def read_rows(path: Path) -> list[dict]:
    """The rows of this script's printed table (for --replot)."""
    rows = []
    for line in path.read_text().splitlines():
        parts = line.split()
        if len(parts) > 6 and parts[0].isdigit() and parts[3].isdigit():
            a_star = (
                None
                if parts[6] == ">budget"
                else float(parts[6]) / (1000 if parts[7] == "ms" else 1)
            )
            if a_star == 0:  # printed as '0 ms': under half a millisecond
                a_star = 0.0005
            rows.append({"rooms": int(parts[0]), "movables": int(parts[1]),
                         "objectives": int(parts[2]), "astar": a_star})  # fmt: skip
    return rows


def plot(rows, where: Path = PLOT) -> None:
    """A* plan time against rooms, a panel per objective count and a line per movables
    count, at the docs' width (taskdecomp.experiments.figures), one legend below."""
    from matplotlib.lines import Line2D

    from taskdecomp.experiments import figures as fig

    figure, axes = fig.panel_grid(3, row_height=2.6, sharey=True)
    movables_counts, past = (1, 3, 6), False
    for axis, objectives in zip(axes, (1, 2, 3), strict=True):
        for index, movables in enumerate(movables_counts):
            style = {**fig.line_style(index), "marker": fig.marker_of(index), "markersize": 4}
            points = [(r["rooms"], r["astar"]) for r in rows
                      if r["objectives"] == objectives and r["movables"] == movables]  # fmt: skip
            solved = [(x, y) for x, y in points if y is not None]
            if solved:
                axis.plot(*zip(*solved, strict=True), linewidth=1.1, **style)
            for x, y in points:
                if y is None:  # past the budget: marked at the top
                    axis.plot([x], [10], "x", color=style["color"])
                    past = True
        axis.set_xscale("log", base=2)
        axis.set_yscale("log")
        rooms = sorted({r["rooms"] for r in rows})
        axis.set_xticks(rooms, [str(r) for r in rooms])
        axis.minorticks_off()
        fig.style_axis(axis, f"{objectives} objective{'s' if objectives > 1 else ''}", 3)
    fig.label_bottom(axes, 3, "rooms")
    axes[0].set_ylabel("A* plan time (s)", fontsize=8)
    figure.suptitle("A* on the grounded game, generated houses (seed 1)"
                    + ("; x: past the budget" if past else ""), fontsize=9)  # fmt: skip
    handles = [Line2D([], [], linewidth=1.1, **fig.line_style(i), marker=fig.marker_of(i),
                      markersize=4) for i in range(len(movables_counts))]  # fmt: skip
    names = [f"{m} movable{'s' if m > 1 else ''}" for m in movables_counts]
    fig.legend_below(figure, handles, names)
    where.parent.mkdir(parents=True, exist_ok=True)
    fig.save(figure, where)


if __name__ == "__main__":
    main()
