"""Ordered and constrained commands beside their twins: the states A* generates, the seconds
and the plan's length, for each command as `taskdecomp plan` reads it.

A twin is the same objectives joined by "and" and without constraints: a final state, which
the quest planner plans (planner/grounded.py); a command with order or constraints is planned
in the product of the game and its automaton (planner/temporal.py). The seconds are the
search's and its grounding of the game's rules (not building the text game), so both sides
count the same work. The goal: each variant within 2x its twin's states, every plan shortest.

    python bench/ordered.py [--budget N]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from taskdecomp.abstraction.game import build_game
from taskdecomp.ltl.task_spec import resolve_task, spec_of_tasks
from taskdecomp.planner.grounded import GroundedGame, optimal_plan
from taskdecomp.planner.temporal import product_plan
from taskdecomp.scene import load_scene

SCENES = Path(__file__).parent / "scenes"

#: scene file -> (twin, its ordered and constrained variants)
GROUPS = {
    "apartment.yaml": [
        (
            "put the mug in the dishwasher and put the book on the shelf",
            [
                "first put the mug in the dishwasher, then put the book on the shelf",
                "put the mug in the dishwasher and put the book on the shelf without going "
                "into the bathroom",
            ],
        ),
        (
            "put the book on the shelf and put the mug in the dishwasher",
            [
                "first put the book on the shelf, then put the mug in the dishwasher",
                "first put the book on the shelf, then put the mug in the dishwasher, without "
                "opening the fridge",
            ],
        ),
        (
            "put the towel in the cabinet and put the book on the shelf",
            [
                "put the towel in the cabinet, then put the book on the shelf",
                "put the towel in the cabinet, then put the book on the shelf without going "
                "into the kitchen",
            ],
        ),
        (
            "put the mug in the dishwasher, put the book on the shelf and put the towel in "
            "the cabinet",
            [
                "first put the mug in the dishwasher, then put the book on the shelf, then put "
                "the towel in the cabinet",
                "put the mug in the dishwasher and the book on the shelf, then put the towel in "
                "the cabinet",
            ],
        ),
        (
            "put the towel in the cabinet, put the book on the shelf and put the mug in the "
            "dishwasher",
            [
                "first put the towel in the cabinet, then put the book on the shelf, then put "
                "the mug in the dishwasher",
            ],
        ),
        (
            "put the book on the shelf",
            [
                "put the book on the shelf and don't touch the remote",
                "put the book on the shelf without opening the wardrobe",
                "put the book on the shelf without closing the corridor door",
            ],
        ),
        (
            "put the towel in the cabinet",
            [
                "put the towel in the cabinet and keep the bedroom door closed",
                "put the towel in the cabinet and don't touch the sweater",
            ],
        ),
    ],
    "four_rooms.yaml": [
        (
            "put the mug on the desk and put the book on the table",
            ["first put the mug on the desk, then put the book on the table"],
        ),
        (
            "put the book on the desk",
            ["put the book on the desk and don't touch the ball"],
        ),
    ],
}


def measure(scene, words: str, budget: int) -> dict:
    """How `plan` reads ``words`` and what its search does: the quest planner for a final
    state, the product planner otherwise."""
    task, spec = resolve_task(scene, words, None)
    if spec is None:
        spec = spec_of_tasks(scene, [task])
    final = spec.reach is not None
    text_game = build_game(scene, spec.reach if final else spec.objectives)
    started = time.perf_counter()
    if final:
        search = optimal_plan(GroundedGame(text_game), budget)
    else:
        search = product_plan(text_game, spec, budget)
    seconds = time.perf_counter() - started
    return {
        "planner": "quest" if final else "product",
        "spec": spec.text,
        "states": search.states_explored,
        "seconds": seconds,
        "length": search.length,
        "why": search.reason,
    }


def line(words: str, row: dict, twin: dict | None) -> str:
    ratio = f"{row['states'] / twin['states']:>5.2f}x" if twin else f"{'twin':>6}"
    length = "none" if row["length"] is None else str(row["length"])
    head = f"  {row['planner']:<7} {row['states']:>9,} {row['seconds']:>7.2f} s {length:>6} {ratio}"
    out = f"{head}  {words}\n{'':>40}{row['spec']}"
    if row["length"] is None:
        out += f"\n{'':>40}{row['why']}"
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--budget", type=int, default=1_000_000)
    args = parser.parse_args()
    worst = 0.0
    for name, groups in GROUPS.items():
        scene = load_scene(SCENES / name)
        print(f"{scene.name} (bench/scenes/{name})")
        print(f"  {'planner':<7} {'states':>9} {'seconds':>9} {'length':>6} {'/twin':>6}  command")
        for twin_words, variants in groups:
            twin = measure(scene, twin_words, args.budget)
            print(line(twin_words, twin, None))
            for words in variants:
                row = measure(scene, words, args.budget)
                print(line(words, row, twin))
                worst = max(worst, row["states"] / twin["states"])
            print()
    print(f"most states of a variant over its twin's: {worst:.2f}x (goal: at most 2x)")


if __name__ == "__main__":
    main()
