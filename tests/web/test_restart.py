"""A training started from the page outlives the server: ``taskdecomp serve`` stopped while it
trains, started again on the same folder, resumes it from its checkpoint to the end."""

from __future__ import annotations

import csv
import os
import signal
import socket
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("fastapi")

import browser  # noqa: E402

SRC = Path(__file__).parents[2] / "src"
SID = "d" * 32


def _serve(folder: Path, port: int) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": f"{SRC}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}
    command = [sys.executable, "-m", "taskdecomp.cli", "serve", "--port", str(port),
               "--no-browser", "--dir", str(folder)]  # fmt: skip
    return subprocess.Popen(command, env=env, stdout=subprocess.DEVNULL)


@pytest.mark.slow
def test_a_training_resumes_from_its_checkpoint_after_the_server_restarts(tmp_path):
    import httpx

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    api = f"http://127.0.0.1:{port}/api/s/{SID}"
    server = _serve(tmp_path, port)
    try:
        model = browser.wait(
            None, lambda: httpx.get(f"{api}/scene", params={"name": "easy"}).json(), 60, every=0.5
        )
        started = httpx.post(f"{api}/train", timeout=30, json={
            "model": model["model"], "preset": "paper", "frames": 8 * 2048,
            "save_interval": 1, "eval_episodes": 1,
        }).json()  # fmt: skip
        job = started["job"]["id"]

        def updates() -> int:
            (listed,) = httpx.get(f"{api}/jobs").json()["jobs"]
            return len(listed["progress"]["points"])

        browser.wait(None, lambda: updates() >= 2, 300, every=0.5)
    finally:
        server.send_signal(signal.SIGINT)  # the server's end interrupts the training
        server.wait(timeout=60)
    record = (tmp_path / "sessions" / SID / "jobs" / f"{job}.json").read_text()
    assert '"state": "interrupted"' in record
    (run,) = (tmp_path / "sessions" / SID / "runs" / job).iterdir()
    assert (run / "checkpoint.json").is_file() and not (run / "summary.json").exists()

    server = _serve(tmp_path, port)
    try:
        browser.wait(
            None,
            lambda: httpx.get(f"{api}/jobs").json()["jobs"][0]["state"] == "finished",
            400,
            every=0.5,
        )
        (listed,) = httpx.get(f"{api}/jobs").json()["jobs"]
        assert listed["resume"] and listed["progress"]["finished"]
    finally:
        server.send_signal(signal.SIGINT)
        server.wait(timeout=60)
    output = (tmp_path / "sessions" / SID / "jobs" / f"{job}.out").read_text()
    launches = [line for line in output.splitlines() if line.startswith("$ ")]
    assert len(launches) == 2 and launches[1].endswith("--resume")
    with (run / "log.csv").open() as handle:
        frames = [int(row["frames"]) for row in csv.DictReader(handle)]
    assert frames == [2048 * n for n in range(1, 9)]  # every update once, in order
