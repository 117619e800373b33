"""The executor: commands carried out in closed loop with the oracle, re-planned after the
world changes, refused before anything moves; its JSON; a trained run's policy loaded."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import taskdecomp
from taskdecomp.cli import main
from taskdecomp.executor import OraclePolicy, Perturbation, RunRefusedError, budget_of
from taskdecomp.executor.api import prepare
from taskdecomp.executor.loop import execute
from taskdecomp.executor.world import move_thing
from taskdecomp.scene import load_scene
from taskdecomp.train.presets import preset_config

ROOT = Path(__file__).resolve().parents[2]
FOUR_ROOMS = str(ROOT / "bench" / "scenes" / "four_rooms.yaml")
CORRIDOR = str(ROOT / "tests" / "data" / "homes" / "ball_before_door.yaml")


def consistent(result) -> None:
    """What every result holds: the trace adds up to the steps, a plan per re-plan, and no
    run shorter than verify's optimum from where its last plan was made."""
    assert result.steps == sum(stage.steps for stage in result.trace)
    assert result.replans == len(result.plans) - 1
    assert result.plans[0].at == 0 and result.plans[0].optimum == result.optimum
    last = result.plans[-1]
    assert result.steps >= last.at + last.optimum
    for stage in result.trace:
        assert stage.budget == budget_of(stage.optimum)
    if result.success:
        assert result.trace[-1].outcome == "goal"


@pytest.mark.parametrize(
    ("scene", "command"),
    [
        ("easy", "put the apple on the table"),
        ("medium", "put the apple on the table"),
        ("hard", "put the key in the fridge"),
        (CORRIDOR, "put the cup on the table"),
        (FOUR_ROOMS, "put the book on the desk"),
        (FOUR_ROOMS, "put the mug on the shelf, then the ball on the table"),
    ],
    ids=["easy", "medium", "hard", "corridor", "four-rooms", "four-rooms-ordered"],
)
def test_the_oracle_carries_out_commands_on_bundled_and_hand_drawn_homes(scene, command):
    result = taskdecomp.run(None, command, scene=scene, policy="oracle")
    assert result.success and result.replans == 0
    consistent(result)
    assert result.steps >= result.optimum
    assert [stage.outcome for stage in result.trace[:-1]] == ["done"] * (len(result.trace) - 1)
    assert result.steps <= 1.5 * result.optimum  # shortest moves per sub-task, greedy drops


def _with_change(scene: str, command: str, change):
    """The oracle's run with ``change(scene_env, steps)`` called after every step (the
    world changed behind the agent's back)."""
    ready = prepare(preset_config(scene=scene), load_scene(scene), command)
    env = ready.env.unwrapped
    return execute(ready.env, OraclePolicy(), ready.command, ready.optimum,
                   on_step=lambda result, note: change(env, result.steps))  # fmt: skip


def test_a_moved_thing_is_planned_again_and_the_command_still_done():
    moved = []

    def move(env, steps):
        if steps == 4 and not moved:
            move_thing(env, "book", "table")  # from the kitchen's shelf to the living room
            moved.append(steps)

    result = _with_change(FOUR_ROOMS, "put the book on the desk", move)
    assert moved and result.success and result.replans == 1
    assert result.trace[0].outcome == "world changed" and result.trace[0].steps == 4
    assert "take book from table" in result.plans[1].subtasks
    assert "take book from shelf" not in result.plans[1].subtasks
    consistent(result)


def test_a_door_locked_again_is_unlocked_again():
    # hard: the agent takes the key (3 steps), unlocks and opens the door (7); before step
    # 11 it faces the open door, the key in hand, and a seeded change of a door locks it
    for seed in range(10):
        result = taskdecomp.run(None, "put the key in the fridge", scene="hard",
                                policy="oracle", perturb=Perturbation(seed, at=11, kind="door"))  # fmt: skip
        if "before step 11: the door was open and is now locked" in result.events:
            break
    else:
        pytest.fail("no seed of ten locks the door")
    assert result.success and result.replans == 1
    assert result.plans[1].at == 10
    assert result.plans[1].subtasks[0] == "open door (unlock with key)"
    consistent(result)


def test_a_seeded_perturbation_is_the_same_twice_and_planned_around():
    runs = [
        taskdecomp.run(
            None,
            "put the apple on the table",
            scene="medium",
            policy="oracle",
            perturb=Perturbation(seed, kind="door"),
        )  # fmt: skip
        for seed in (0, 0, 1)
    ]
    assert runs[0].to_dict() == runs[1].to_dict()
    for result in runs:
        changes = [e for e in result.events if e.startswith("before step")]
        assert len(changes) == 1 and "the door was" in changes[0]
        assert result.success and result.replans >= 1
        consistent(result)


def test_a_perturbation_leaves_the_task_possible():
    # hard: locking the door with the key left in the living room and the agent in the
    # kitchen would leave no plan; every drawn change leaves one
    for seed in range(6):
        result = taskdecomp.run(None, "put the apple on the table", scene="hard",
                                policy="oracle", perturb=seed)  # fmt: skip
        assert result.success, (seed, result.lines())
        consistent(result)


class Untouched:
    """A policy that must never be asked: the command is refused before anything moves."""

    def reset(self, env, episode):
        raise AssertionError("the run started")

    def act(self, obs, env):
        raise AssertionError("the run moved")


@pytest.mark.parametrize(
    ("scene", "command", "reason"),
    [
        ("medium", "put the pear on the table", "unknown word 'pear'"),
        ("medium", "dance with the fridge", "refused before moving"),
        (str(ROOT / "tests/data/medium_with_pear.yaml"), "put the pear on the table",
         "already on the table"),
        (str(ROOT / "tests/data/key_locked_in_kitchen.yaml"), "put the apple on the table",
         "cannot be done"),
    ],
    ids=["a-thing-not-in-the-home", "not-a-command", "done-already", "impossible"],
)  # fmt: skip
def test_a_command_that_cannot_be_done_is_refused_before_moving(scene, command, reason, tmp_path,
                                                                capsys):  # fmt: skip
    with pytest.raises(RunRefusedError, match=reason):
        taskdecomp.run(None, command, scene=scene, policy=Untouched())
    out = tmp_path / "run.json"
    assert main(["run", scene, command, "--policy", "oracle", "--json", str(out),
                 "--gif", str(tmp_path / "run.gif")]) == 2  # fmt: skip
    error = capsys.readouterr().err
    assert "refused before moving" in error and "Traceback" not in error
    assert not out.exists() and not (tmp_path / "run.gif").exists()


def test_the_command_line_prints_the_trace_and_writes_the_json_and_gif(tmp_path, capsys):
    from PIL import Image

    out, gif = tmp_path / "run.json", tmp_path / "run.gif"
    assert main(["run", "medium", "put the apple on the table", "--policy", "oracle",
                 "--perturb", "5", "--json", str(out), "--gif", str(gif)]) == 0  # fmt: skip
    printed = capsys.readouterr().out
    assert "open fridge" in printed and "success in" in printed
    data = json.loads(out.read_text())
    for key in ("success", "steps", "optimum", "replans", "trace", "plans", "events"):
        assert key in data
    assert data["success"] is True
    assert data["steps"] == sum(stage["steps"] for stage in data["trace"])
    assert data["steps"] >= data["plans"][-1]["at"] + data["plans"][-1]["optimum"]
    assert data["replans"] == len(data["plans"]) - 1
    with Image.open(gif) as image:
        assert image.n_frames == data["steps"] + 2  # the start, every step, the verdict
    # a second run refuses to replace them without --force
    assert main(["run", "medium", "put the apple on the table", "--policy", "oracle",
                 "--json", str(out)]) == 2  # fmt: skip


def test_a_run_folder_is_needed_for_the_trained_policy(tmp_path, capsys):
    assert main(["run", str(tmp_path), "put the apple on the table"]) == 2
    assert "not a run folder" in capsys.readouterr().err


@pytest.mark.slow
def test_a_trained_runs_policy_is_loaded_and_driven(tmp_path):
    from taskdecomp.train.config import TrainConfig
    from taskdecomp.train.trainer import train

    config = TrainConfig(scene="easy", seed=1, n_envs=2, n_steps=64, batch_size=64,
                         frames=128, eval_episodes=0)  # fmt: skip
    train(config, tmp_path / "run", progress=False)
    first = taskdecomp.run(tmp_path / "run", "put the apple on the table", max_replans=1)
    again = taskdecomp.run(tmp_path / "run", "put the apple on the table", max_replans=1)
    assert first.to_dict() == again.to_dict()  # greedy, its memory cleared at the start
    consistent(first)
    assert first.steps > 0
    (tmp_path / "run" / "model.zip").unlink()
    with pytest.raises(taskdecomp.TaskdecompError, match="no model.zip"):
        taskdecomp.run(tmp_path / "run", "put the apple on the table")
