"""``taskdecomp serve``: the command line's side of the web page."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from taskdecomp.cli import main

SRC = Path(__file__).parents[2] / "src"


def test_serve_without_the_web_extra_says_how_to_install_it(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "uvicorn", None)  # as if not installed
    assert main(["serve", "--no-browser", "--dir", str(tmp_path / "web")]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "pip install taskdecomp[web]" in error
    assert not (tmp_path / "web").exists()


def test_serve_warns_for_an_address_beyond_this_machine_and_answers(tmp_path):
    pytest.importorskip("fastapi")
    import httpx

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    env = {**os.environ, "PYTHONPATH": f"{SRC}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}
    command = [sys.executable, "-m", "taskdecomp.cli", "serve", "--host", "0.0.0.0",
               "--port", str(port), "--no-browser", "--dir", str(tmp_path)]  # fmt: skip
    server = subprocess.Popen(command, stderr=subprocess.PIPE, text=True, env=env)
    try:
        warning = server.stderr.readline()
        assert "warning: listening on 0.0.0.0" in warning and "no login" in warning
        deadline = time.monotonic() + 60
        while True:
            try:
                answer = httpx.get(f"http://127.0.0.1:{port}/api/meta", timeout=2)
                break
            except httpx.TransportError:
                assert time.monotonic() < deadline, "serve did not answer"
                time.sleep(0.2)
        assert "container" in answer.json()["kinds"]
    finally:
        server.send_signal(signal.SIGINT)
        server.wait(timeout=30)
