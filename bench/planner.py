"""Planner timings: Q-learning (Table A1) and the exact search on the bundled scenes and on
generated rows of 2, 4, 8 and 16 rooms, and the step rate of each TextWorld backend.

Each timing starts from a fresh model, so it includes computing the game's transitions.

    python bench/planner.py [--rows 2 4 8 16] [--backend-steps 300]
"""

from __future__ import annotations

import argparse
import random
import tempfile
import time
import warnings

import textworld

from taskdecomp.abstraction.game import build_game, compile_game
from taskdecomp.planner import QLearningConfig, TextWorldModel, q_learning, shortest_plan
from taskdecomp.scene import load_scene, parse_scene
from taskdecomp.scene.generate import row_of_rooms
from taskdecomp.task import default_task


def fresh_model(scene) -> TextWorldModel:
    return TextWorldModel(build_game(scene, [default_task(scene)]))


def measure(scene, learn: bool = True) -> dict:
    search = shortest_plan(fresh_model(scene))
    row = {"search_s": search.seconds, "states": search.states_explored, "shortest": search.length}
    if learn:
        learned = q_learning(fresh_model(scene), QLearningConfig(), seed=1)
        row.update(q_s=learned.seconds, q_length=learned.length)
    return row


def backend_rates(steps: int) -> dict[str, float]:
    """Random admissible commands per second: TextWorld's logic-only env on the .json, the
    compiled Inform7 game (.z8), and the planner's model on TextWorld's logic engine."""
    scene = load_scene("medium")
    rates = {}
    with tempfile.TemporaryDirectory() as folder:
        game = compile_game(scene, [default_task(scene)], folder=folder)
        infos = textworld.EnvInfos(admissible_commands=True, facts=True, won=True)
        for label, path in (
            ("logic-only env (.json)", game.json_path),
            ("Inform7 game (.z8)", game.z8_path),
        ):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                env = textworld.start(str(path), request_infos=infos)
            rng = random.Random(0)
            state = env.reset()
            started = time.perf_counter()
            for _ in range(steps):
                state, _, done = env.step(rng.choice(state["admissible_commands"]))
                if done:
                    state = env.reset()
            rates[label] = steps / (time.perf_counter() - started)
            env.close()
    model, rng = fresh_model(scene), random.Random(0)
    facts, started = model.start, time.perf_counter()
    for _ in range(steps):
        facts = rng.choice(model.transitions(facts)).target
        if model.is_goal(facts):
            facts = model.start
    rates["planner model (TextWorld logic, memoised)"] = steps / (time.perf_counter() - started)
    return rates


def header(label: str) -> str:
    columns = f"{'search':>10} {'states':>7} {'shortest':>8} {'Q-learning':>11} {'Q length':>8}"
    return f"  {label:<8} {columns}"


def line(label, row: dict) -> str:
    search = f"{row['search_s'] * 1000:>7.1f} ms"
    learned = f"{row['q_s']:>9.2f} s {str(row['q_length']):>8}"
    return f"  {label:<8} {search} {row['states']:>7} {row['shortest']:>8} {learned}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, nargs="*", default=[2, 4, 8, 16])
    parser.add_argument("--backend-steps", type=int, default=300)
    args = parser.parse_args()
    fresh_model(load_scene("easy"))  # load the knowledge base once, outside the timings
    print("bundled scenes; Q-learning at Table A1, seed 1")
    print("  (goals: Q-learning < 2 s on medium, exact search < 50 ms)")
    print(header("scene"))
    for name in ("easy", "medium", "hard"):
        print(line(name, measure(load_scene(name))))
    print("rooms in a row: apple in a fridge in the last room, table in the first")
    print("  (goal: exact search on 16 rooms < 2 s)")
    print(header("rooms") + "  optimum found")
    for rooms in args.rows:
        row = measure(parse_scene(row_of_rooms(rooms)))
        found = "yes" if row["q_length"] == row["shortest"] else "no"
        print(line(str(rooms), row) + f"  {found}")
    print(f"TextWorld backends on medium, random admissible commands ({args.backend_steps} steps)")
    for label, rate in backend_rates(args.backend_steps).items():
        print(f"  {label:<44} {rate:>10,.0f} commands/s")


if __name__ == "__main__":
    main()
