"""Tasks with time on the command line: plan (and its reward machine), verify, train's
config; bad specs refused with the place and nothing written."""

from __future__ import annotations

import json

import pytest

from taskdecomp.cli import main
from taskdecomp.reward.machine import read_reward_machine
from taskdecomp.train.config import ConfigError, TrainConfig

ORDERED = "F(on(key, table) & F(on(apple, table) & at(living room)))"


def test_plan_with_a_spec_prints_it_and_writes_the_plan_and_its_reward_machine(tmp_path, capsys):
    out, machine = tmp_path / "plan.json", tmp_path / "rm.txt"
    args = ["plan", "hard", "--spec", ORDERED, "--json", str(out), "--reward-machine", str(machine)]
    assert main(args) == 0
    printed = capsys.readouterr().out
    assert f"spec: {ORDERED}" in printed and "3. put key on table" in printed
    data = json.loads(out.read_text())
    assert data["spec"] == ORDERED and data["plan"].index("put key on table") == 3
    initial, terminal, edges = read_reward_machine(machine.read_text())
    assert initial == 0 and terminal == [7, 8] and len(edges) == 6 * 4 + 3


def test_verify_with_a_spec_checks_theorem_1_in_the_product(capsys):
    spec = "F(on(apple, table) & at(living room)) & G(open(door) -> G open(door))"
    assert main(["verify", "medium", "--spec", spec]) == 0
    printed = capsys.readouterr().out
    assert "PASS  Theorem 1" in printed and "goal alone: 19 actions" in printed


@pytest.mark.parametrize(
    ("command", "words"),
    [
        (["plan", "medium", "--spec", "F(on(apple, tabel))"], "did you mean 'table'"),
        (["plan", "medium", "--spec", "F(on(apple, table)"], "ends too soon"),
        (["plan", "medium", "--spec", "F on(apple, table) & G !open(fridge)"],
         "on(apple, table), open(fridge) never hold without breaking it"),
        (["plan", "medium", "put the apple on the table", "--spec", "F on(apple, table)"],
         "not both"),
        (["plan", "hard", "--spec", ORDERED, "--pddl", "x"], "--pddl writes a final-state goal"),
    ],
)  # fmt: skip
def test_bad_specs_are_refused_with_the_reason_and_nothing_written(
    command, words, tmp_path, capsys
):
    out = tmp_path / "plan.json"
    assert main([*command, "--json", str(out)]) == 2
    assert words in capsys.readouterr().err and not out.exists()


def test_a_run_with_a_spec_has_its_own_identity_and_the_others_keep_theirs():
    plain = TrainConfig(preset="paper", scene="hard")
    assert "spec" not in plain.overrides()
    ordered = TrainConfig(preset="paper", scene="hard", spec=ORDERED).check()
    assert ordered.run_id != plain.run_id and ordered.run_name.startswith("hard-spec")
    with pytest.raises(ConfigError, match="not both"):
        TrainConfig(
            preset="paper", scene="hard", spec=ORDERED, task="put the apple on the table"
        ).check()
    with pytest.raises(ConfigError, match="optimal planner"):
        TrainConfig(preset="paper", scene="hard", spec=ORDERED, planner="q-learning").check()


def test_words_with_order_and_constraints_plan_as_a_spec_everywhere(tmp_path, capsys):
    out = tmp_path / "plan.json"
    said = "first put the key on the table, then the apple, without closing the fridge"
    assert main(["plan", "hard", said, "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "note: in the order said: the key, then the apple" in printed
    data = json.loads(out.read_text())
    assert data["spec"].startswith(
        "F(on(key, table) & on(apple, table) & at(living room)) & (!on(apple"
    )
    assert data["command"]["spec"] == data["spec"]
    # the same words for a training run and for a reward env
    config = TrainConfig(preset="paper", scene="hard", task=said).check()
    _, task, spec = config.scene_task_spec()
    assert spec is not None and spec.text == data["spec"] and task.object == "apple"
    from taskdecomp.reward import make_reward_env

    env = make_reward_env("hard", task=said)
    assert env.unwrapped.task_spec.text == data["spec"]
    assert [s.text for s in env.get_wrapper_attr("subtasks")][2] == "put key on table"


def _scene_with(tmp_path, line: str):
    from pathlib import Path

    import taskdecomp

    hard = Path(taskdecomp.__file__).parent / "scene" / "scenes" / "hard.yaml"
    kept = [row for row in hard.read_text().splitlines() if not row.startswith("task:")]
    text = "\n".join(kept)
    path = tmp_path / "house.yaml"
    path.write_text(text + "\n" + line + "\n")
    return path


def test_a_scene_file_spec_is_the_default_task_with_time(tmp_path, capsys):
    path = _scene_with(tmp_path, f'spec: "{ORDERED}"')
    assert main(["plan", str(path)]) == 0
    assert f"spec: {ORDERED}" in capsys.readouterr().out
    _, task, spec = TrainConfig(preset="paper", scene=str(path)).check().scene_task_spec()
    assert spec is not None and spec.text == ORDERED and task.object == "apple"


@pytest.mark.parametrize(
    ("line", "words"),
    [
        ('spec: "F(on(key, tabel))"', ["line 23, field 'spec'", "did you mean 'table'"]),
        ("spec: 3", ["spec", "must be an LTLf formula"]),
        ('spec: "F on(key, table)"\ntask: {object: apple, support: table, room: living room}',
         ["not both"]),
    ],
)  # fmt: skip
def test_a_bad_scene_file_spec_names_the_line_and_the_field(tmp_path, capsys, line, words):
    path = _scene_with(tmp_path, line)
    assert main(["verify", str(path)]) == 2
    err = capsys.readouterr().err
    assert all(w in err for w in words), err
