"""A damaged file of each kind the project writes, read back by what reads it: left out and
named (a report's runs), refused in one line (a resume, a plan), never a bug."""

from __future__ import annotations

import json

import pytest

from bad_input_cases import LOG, _fake_run
from taskdecomp.cli import main
from taskdecomp.experiments.aggregate import collect
from taskdecomp.experiments.runs import RunsError

DAMAGES = {
    "config.json cut": ("config.json", lambda b: b[: len(b) // 2]),
    "config.json a list": ("config.json", lambda b: b"[1, 2]"),
    "summary.json cut": ("summary.json", lambda b: b'{"run": "x", "fra'),
    "summary.json a number": ("summary.json", lambda b: b"3"),
    "log.csv words": ("log.csv", lambda b: b.replace(b"2048", b"many")),
    "log.csv binary": ("log.csv", lambda b: b"\xff\xfe\x00garbage"),
    "log.csv no header": ("log.csv", lambda b: b"1,2,3\n"),
    "log.csv extra values": ("log.csv", lambda b: b + b"2,4096,1,2,3,4,5,6,7,8\n"),
    "eval.csv words": ("eval.csv", lambda b: b.replace(b"2048,0.5", b"x,y")),
    "eval.csv no columns": ("eval.csv", lambda b: b"update,frames\n1,2048\n"),
}


@pytest.mark.parametrize("damage", DAMAGES, ids=list(DAMAGES))
def test_a_report_leaves_out_a_run_with_a_damaged_file_naming_it(tmp_path, damage):
    name, change = DAMAGES[damage]
    runs = tmp_path / "runs"
    _fake_run(runs / "good")
    _fake_run(runs / "bad")
    (runs / "bad" / "summary.json").write_text(json.dumps({"run": "bad"}))
    (runs / "bad" / "eval.csv").write_text(
        "update,frames,success_rate,length_over_optimum,longest_over_optimum,best\n"
        "1,2048,0.5,1.2,1.4,1\n"
    )
    path = runs / "bad" / name
    path.write_bytes(change(path.read_bytes()))
    skipped: list[str] = []
    assert [r.path.name for r in collect(runs, skipped)] == ["good"]
    assert len(skipped) == 1 and str(path) in skipped[0]
    with pytest.raises(RunsError, match=str(path)):  # the strict reader (publish) refuses
        collect(runs)


def test_the_fake_logs_are_read_whole(tmp_path):
    _fake_run(tmp_path / "runs" / "good", LOG)
    (record,) = collect(tmp_path / "runs")
    assert record.rows[0]["success_rate"] == 0.5


@pytest.mark.parametrize(
    "content",
    [b"", b"{", b"\xff\xfe", b'{"format": "taskdecomp-plan/1", "subtasks": null}', b"[]"],
)
def test_a_damaged_plan_json_is_refused_in_one_line(tmp_path, capsys, content):
    path = tmp_path / "plan.json"
    path.write_bytes(content)
    assert main(["verify", "medium", "--plan", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(path) in err and "internal error" not in err


def test_a_resume_of_a_run_whose_config_is_damaged_is_refused_in_one_line(tmp_path, capsys):
    from taskdecomp.train.config import TrainConfig

    config = TrainConfig(scene="easy", frames=2048)
    run = tmp_path / "runs" / config.run_name
    _fake_run(run)
    (run / "config.json").write_text('{"scene": "easy", "fra')
    assert main(["train", "--scene", "easy", "--frames", "2048", "--resume",
                 "--runs-dir", str(tmp_path / "runs")]) == 2  # fmt: skip
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "config.json" in err and "internal error" not in err
