"""One writer for every output path: what a command may replace, and what it never touches
(issue 31's data-loss cases, and the same with --force)."""

from __future__ import annotations

import os

import pytest

from bad_input_cases import make_output_fixtures
from taskdecomp.cli import main
from taskdecomp.files import write_atomically
from taskdecomp.outputs import OutputError, Outputs


@pytest.fixture
def tmp(tmp_path, monkeypatch):
    make_output_fixtures(tmp_path)
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_a_report_with_force_in_a_users_folder_writes_its_files_and_touches_nothing_else(
    tmp, capsys
):
    assert main(["report", "runs", "--out", "docs", "--force"]) == 0
    assert (tmp / "docs" / "thesis.txt").read_text() == "a user's thesis\n"
    assert (tmp / "docs" / "report.md").is_file()
    # the folder is not a report's (thesis.txt): a second report needs --force again
    assert main(["report", "runs", "--out", "docs"]) == 2
    assert "thesis.txt" in capsys.readouterr().err


@pytest.mark.slow
def test_a_report_replaces_an_old_reports_files_only(tmp, capsys):
    assert main(["report", "runs", "--out", "out"]) == 0
    (tmp / "out" / "agent.gif").write_bytes(b"GIF89a an old report's")  # not made this time
    old = (tmp / "out" / "report.md").read_text()
    assert main(["report", "runs", "--out", "out", "--title", "again"]) == 0
    assert not (tmp / "out" / "agent.gif").exists()  # a stale file of the old report
    assert "# again" in (tmp / "out" / "report.md").read_text() != old
    assert not [p for p in tmp.iterdir() if p.name.startswith(".out.")]  # no temporary left


@pytest.mark.slow
def test_an_empty_folder_takes_a_report(tmp):
    (tmp / "empty-report").mkdir()
    assert main(["report", "runs", "--out", "empty-report"]) == 0
    assert (tmp / "empty-report" / "report.md").is_file()


@pytest.mark.slow
def test_a_report_leaves_damaged_runs_out_naming_their_files(tmp, capsys):
    import shutil

    shutil.copytree(tmp / "runs" / "run1", tmp / "damaged" / "good")
    assert main(["report", "damaged", "--out", "rep"]) == 0
    err = capsys.readouterr().err
    assert "left out of the report" in err and "cut/summary.json: not a readable summary" in err
    assert "words/log.csv: not a readable log" in err
    text = (tmp / "rep" / "report.md").read_text()
    assert "## Left out" in text and "(1 runs)" in text


@pytest.mark.slow
def test_a_truncated_model_is_named_and_the_report_is_built_without_its_gif(tmp, capsys):
    import json

    run = tmp / "runs" / "run1"
    config = json.loads((run / "config.json").read_text())
    assert config["reward"] == "dense"
    (run / "model.zip").write_bytes(b"PK\x03\x04 half a zip")
    assert main(["report", "runs", "--out", "rep"]) == 0
    assert "model.zip: not a readable model" in capsys.readouterr().err
    assert not (tmp / "rep" / "agent.gif").exists()


def test_plan_pddl_with_force_replaces_its_two_files_and_nothing_else(tmp, capsys):
    (tmp / "pddl" / "notes.txt").write_text("mine\n")
    assert main(["plan", "medium", "--pddl", "pddl", "--force"]) == 0
    assert "(define (domain" in (tmp / "pddl" / "domain.pddl").read_text()
    assert (tmp / "pddl" / "problem.pddl").is_file()
    assert (tmp / "pddl" / "notes.txt").read_text() == "mine\n"


def test_a_file_that_appears_after_the_check_is_not_replaced_without_force(tmp):
    target = tmp / "late.json"

    def write(path):
        target.write_text("someone else's")  # appears while ours is written
        path.write_text("ours")

    with pytest.raises(FileExistsError):
        write_atomically(target, write, overwrite=False)
    assert target.read_text() == "someone else's"
    assert sorted(p.name for p in tmp.iterdir() if p.name.startswith(".late")) == []


def test_a_link_is_written_through_and_a_special_file_never_replaced(tmp):
    (tmp / "real.txt").write_text("old")
    (tmp / "link.txt").symlink_to("real.txt")
    write_atomically(tmp / "link.txt", lambda path: path.write_text("new"))
    assert (tmp / "link.txt").is_symlink() and (tmp / "real.txt").read_text() == "new"
    with pytest.raises(OSError, match="fifo"):
        write_atomically(tmp / "fifo", lambda path: path.write_text("x"))
    assert not (tmp / "fifo").is_file()


def test_outputs_claim_each_path_once_across_files_and_folders(tmp):
    outputs = Outputs(force=True)
    outputs.folder("a", "--report")
    with pytest.raises(OutputError, match="--json a/b.json and --report name the same path"):
        outputs.file("a/b.json", "--json")
    outputs.file("c.json", "--json")
    with pytest.raises(OutputError, match="name the same path"):
        outputs.file(os.path.join(str(tmp), "c.json"), "--plot")


def test_demo_force_removes_its_own_runs_and_nothing_else_of_the_runs_folder(tmp, monkeypatch):
    import taskdecomp.cli.experiment_commands as commands

    ran = []
    monkeypatch.setattr(commands, "_run_experiment", lambda *args, **kw: ran.append(args) or 0)
    (tmp / "runs" / "notes.txt").write_text("mine\n")
    assert main(["demo", "--runs-dir", "runs", "--report", "demo-report", "--force"]) == 0
    assert ran and (tmp / "runs" / "notes.txt").is_file() and (tmp / "runs" / "run1").is_dir()
