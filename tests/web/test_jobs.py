"""The job queue of the web page: real worker processes, queued one training at a time,
cancelled, and taken back by a new server (a training resumed from its checkpoint)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

import pytest

pytest.importorskip("fastapi")

from taskdecomp.web.jobs import Job, Jobs  # noqa: E402
from taskdecomp.web.sessions import Workspace  # noqa: E402

SID = "c" * 32
#: a worker that waits (its command line names taskdecomp, as the queue's processes do)
SLEEPER = ["-c", "import sys, time; time.sleep(float(sys.argv[1]))", "30", "taskdecomp"]


def _until(jobs, session, job_id, states, seconds=30.0):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        jobs.step()
        job = jobs.read(session, job_id)
        if job.state in states:
            return job
        time.sleep(0.1)
    raise AssertionError(f"{job_id} still {jobs.read(session, job_id).state}")


@pytest.fixture
def queue(tmp_path):
    jobs = Jobs(Workspace(tmp_path))
    session = jobs.workspace.session(SID)
    yield jobs, session
    for job in jobs.all(session):
        jobs.cancel(session, job.id)


def test_a_job_runs_in_its_own_process_and_its_output_is_kept(queue):
    jobs, session = queue
    job = jobs.submit(session, "report", ["-m", "taskdecomp.cli", "scenes"], "list")
    done = _until(jobs, session, job.id, ("finished", "failed"))
    assert done.state == "finished" and done.returncode == 0
    assert "medium" in jobs.output(session, done)


def test_one_training_at_a_time_the_next_queued_and_cancel_stops_a_running_one(queue):
    jobs, session = queue
    first = jobs.submit(session, "train", SLEEPER, "first")
    second = jobs.submit(session, "train", SLEEPER, "second")
    jobs.step()
    assert jobs.read(session, first.id).state == "running"
    assert jobs.read(session, second.id).state == "queued"
    pid = jobs.read(session, first.id).pid
    stopped = jobs.cancel(session, first.id)
    assert stopped.state == "stopped"
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)
    assert _until(jobs, session, second.id, ("running",)).state == "running"
    assert jobs.cancel(session, second.id).state == "stopped"


def test_a_failing_job_is_failed_with_its_last_words(queue):
    jobs, session = queue
    job = jobs.submit(
        session, "report", ["-m", "taskdecomp.cli", "report", "nowhere", "--out", "x"]
    )
    done = _until(jobs, session, job.id, ("finished", "failed"))
    assert done.state == "failed" and done.returncode == 2
    assert "nowhere: not a folder of runs" in jobs.output(session, done)


def test_a_new_server_resumes_the_trainings_the_last_one_left(tmp_path):
    workspace = Workspace(tmp_path)
    session = workspace.session(SID)
    dead = [sys.executable, "-c", "pass"]
    gone = subprocess.Popen(dead)
    gone.wait()
    run = tmp_path / "runs" / "killed" / "scene__dense__seed1__abc"
    run.mkdir(parents=True)
    (run / "config.json").write_text("{}")  # train wrote its run folder before it was killed
    records = {
        "killed": Job(
            "killed",
            "train",
            SLEEPER,
            state="running",
            pid=gone.pid,
            info={"runs": str(run.parent)},
        ),  # fmt: skip
        "interrupted": Job("interrupted", "train", SLEEPER, state="interrupted"),
        "stopped": Job("stopped", "train", SLEEPER, state="stopped"),
        "episode": Job("episode", "episode", SLEEPER, state="running", pid=gone.pid),
    }
    for job in records.values():
        (session.jobs / f"{job.id}.json").write_text(json.dumps(job.__dict__))
    jobs = Jobs(workspace)
    jobs.recover()
    after = {job.id: job for job in jobs.all(session)}
    assert after["killed"].state == "queued" and after["killed"].resume
    assert after["interrupted"].state == "queued" and after["interrupted"].resume
    assert after["stopped"].state == "stopped"  # the user stopped it: stays stopped
    assert after["episode"].state == "failed"
    jobs.step()  # the first starts, with --resume: it has a run to resume
    running = [job for job in jobs.all(session) if job.state == "running"]
    assert [job.id for job in running] == ["killed"]
    assert jobs.output(session, running[0]).splitlines()[0].endswith("--resume")
    jobs.shutdown()
    assert jobs.read(session, "killed").state == "interrupted"
    jobs = Jobs(workspace)
    jobs.recover()
    jobs.cancel(session, "killed")
    jobs.step()  # stopped before train wrote a run: it starts afresh, not with --resume
    assert jobs.read(session, "interrupted").state == "running"
    assert not jobs.output(session, jobs.read(session, "interrupted")).strip().endswith("--resume")
    jobs.shutdown()
