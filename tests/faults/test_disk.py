"""The disk fails: full (a small tmpfs made by the test, or ``prlimit --fsize``), read-only,
the working folder deleted, the cache folder a file or unwritable. Each ends in one line
naming the path (and for the cache, TASKDECOMP_CACHE), exit 2, no partial file."""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from taskdecomp.cli import main

ROOT = Path(__file__).parents[2]


def _taskdecomp(*args: str, cwd: Path, env: dict | None = None, prefix=()):
    environment = {**os.environ, "PYTHONPATH": str(ROOT / "src"), **(env or {})}
    return subprocess.run([*prefix, sys.executable, "-m", "taskdecomp.cli", *args], cwd=cwd,
                          env=environment, capture_output=True, text=True, timeout=300)  # fmt: skip


@contextlib.contextmanager
def _tmpfs(folder: Path, options: str):
    """A tmpfs mounted on ``folder`` for a while (root with CAP_SYS_ADMIN; else skip)."""
    folder.mkdir(parents=True, exist_ok=True)
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(folder)],
                          capture_output=True)  # fmt: skip
    if done.returncode != 0:
        pytest.skip("cannot mount a tmpfs here (needs root)")
    try:
        yield folder
    finally:
        subprocess.run(["umount", "-l", str(folder)], check=False)


def _one_line(stderr: str) -> str:
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("taskdecomp: error: "), stderr
    assert "Traceback" not in stderr and "internal error" not in stderr
    return lines[0]


@pytest.mark.skipif(shutil.which("prlimit") is None, reason="no prlimit")
def test_a_file_size_limit_names_the_file_and_leaves_none(tmp_path):
    done = _taskdecomp("generate", "--out", "house.yaml", cwd=tmp_path,
                       prefix=("prlimit", "--fsize=200"))  # fmt: skip
    assert done.returncode == 2
    line = _one_line(done.stderr)
    assert "house.yaml: File too large" in line and "size limit" in line
    assert list(tmp_path.iterdir()) == []  # no partial file, no temporary


def test_a_full_disk_names_the_file_and_leaves_none(tmp_path, capsys):
    with _tmpfs(tmp_path / "small", "size=16k") as small:
        with contextlib.suppress(OSError), open(small / "filler", "wb", buffering=0) as filler:
            while True:  # until the disk is full
                filler.write(b"x" * 1024)
        assert main(["generate", "--rooms", "16", "--out", str(small / "house.yaml")]) == 2
        line = _one_line(capsys.readouterr().err)
        assert f"{small / 'house.yaml'}: No space left on device (the disk is full)" in line
        assert sorted(p.name for p in small.iterdir()) == ["filler"]


def test_a_read_only_folder_is_refused_before_any_work(tmp_path, capsys):
    with _tmpfs(tmp_path / "ro", "ro,size=16k") as read_only:
        assert main(["plan", "medium", "--json", str(read_only / "plan.json")]) == 2
        assert f"cannot write in {read_only}" in _one_line(capsys.readouterr().err)
        assert main(["report", str(tmp_path), "--out", str(read_only / "report")]) == 2
        assert "cannot write in" in _one_line(capsys.readouterr().err)


def test_a_cache_on_a_read_only_disk_is_named_with_its_setting(tmp_path, monkeypatch, capsys):
    from taskdecomp.abstraction.game import compile_game
    from taskdecomp.errors import TaskdecompError
    from taskdecomp.scene import load_scene
    from taskdecomp.task import default_task

    with _tmpfs(tmp_path / "ro", "ro,size=16k") as read_only:
        monkeypatch.setenv("TASKDECOMP_CACHE", str(read_only))
        scene = load_scene("easy")
        with pytest.raises(OSError) as caught:
            compile_game(scene, [default_task(scene)])
        from taskdecomp.cachefile import describe_os_error

        line = describe_os_error(caught.value)
        assert str(read_only) in line and "TASKDECOMP_CACHE" in line
        assert not isinstance(caught.value, TaskdecompError)
        # the plan cache is only skipped: the plan is still made
        assert main(["plan", "easy"]) == 0


def test_a_cache_folder_that_is_a_file_is_named_with_its_setting(tmp_path, monkeypatch, capsys):
    (tmp_path / "cache").write_text("not a folder")
    monkeypatch.setenv("TASKDECOMP_CACHE", str(tmp_path / "cache"))
    assert main(["plan", "medium"]) == 2
    line = _one_line(capsys.readouterr().err)
    assert f"the cache folder {tmp_path / 'cache'} is a file; set TASKDECOMP_CACHE" in line


def test_a_deleted_working_folder_is_said_so(tmp_path):
    gone = tmp_path / "gone"
    gone.mkdir()
    code = (
        "import os, sys; os.chdir(sys.argv[1]); os.rmdir(sys.argv[1]); "
        "from taskdecomp.cli import main; sys.exit(main(['plan', 'medium', '--json', 'p.json']))"
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    done = subprocess.run([sys.executable, "-c", code, str(gone)], capture_output=True,
                          text=True, env=env, cwd=tmp_path, timeout=300)  # fmt: skip
    assert done.returncode == 2
    assert "the working folder was deleted" in _one_line(done.stderr)


def test_an_injected_write_error_without_a_file_name_is_named(tmp_path, monkeypatch, capsys):
    import errno

    real = Path.write_text

    def full(self, *args, **kwargs):
        if self.name.startswith(".house.yaml."):
            raise OSError(errno.EFBIG, "File too large")  # as write(2) says it: no file
        return real(self, *args, **kwargs)

    monkeypatch.setattr(Path, "write_text", full)
    assert main(["generate", "--out", str(tmp_path / "house.yaml")]) == 2
    assert f"{tmp_path / 'house.yaml'}: File too large" in _one_line(capsys.readouterr().err)
    assert list(tmp_path.iterdir()) == []


def test_an_immutable_cache_folder_is_named_with_its_setting(tmp_path):
    folder = tmp_path / "cache"
    folder.mkdir()
    if subprocess.run(["chattr", "+i", str(folder)], capture_output=True).returncode != 0:
        pytest.skip("chattr +i is not available here")
    try:
        done = _taskdecomp("play", "easy", cwd=tmp_path,
                           env={"TASKDECOMP_CACHE": str(folder / "inner")})  # fmt: skip
        assert done.returncode == 2
        line = _one_line(done.stderr)
        assert str(folder / "inner") in line and "set TASKDECOMP_CACHE" in line
    finally:
        subprocess.run(["chattr", "-i", str(folder)], check=False)
