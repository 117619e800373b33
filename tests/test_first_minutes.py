"""What a new user meets first: `python -m taskdecomp`, `--version`, a fast `--help`, Ray as an
extra, a train that shows progress to the end and says what to run next, greedy checks in
TensorBoard, and `taskdecomp watch`."""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import taskdecomp
from taskdecomp.cli import main

ROOT = Path(__file__).parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())


def _run(*args: str, **kwargs) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), **kwargs.pop("env", {})}
    return subprocess.run(
        [sys.executable, *args], capture_output=True, text=True, env=env, **kwargs
    )


def test_python_dash_m_taskdecomp_and_its_version():
    done = _run("-m", "taskdecomp", "--version")
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"taskdecomp {taskdecomp.__version__}"
    assert taskdecomp.__version__ == PYPROJECT["project"]["version"]
    usage = _run("-m", "taskdecomp")
    assert usage.returncode == 2 and "(see 'taskdecomp --help')" in usage.stderr


def test_help_loads_no_heavy_library():
    script = (
        "import sys\nfrom taskdecomp.cli import main\n"
        "try:\n    main(['--help'])\nexcept SystemExit:\n    pass\n"
        "print(sorted(m for m in ('torch', 'gymnasium', 'stable_baselines3', 'textworld', 'ray', "
        "'matplotlib', 'minigrid') if m in sys.modules))\n"
    )
    done = _run("-c", script)
    assert done.returncode == 0, done.stderr
    assert "watch" in done.stdout and "train" in done.stdout
    assert done.stdout.strip().splitlines()[-1] == "[]"


def test_ray_is_an_extra_not_a_dependency():
    names = [
        d.split(">")[0].split("=")[0].split("<")[0].strip()
        for d in PYPROJECT["project"]["dependencies"]
    ]
    assert "ray" not in names
    assert any(d.startswith("ray") for d in PYPROJECT["project"]["optional-dependencies"]["ray"])
    assert (
        "ray]" in (ROOT / "Makefile").read_text()
    )  # make install takes the extra: the suite runs Ray


def test_the_ray_backend_without_ray_says_how_to_get_it(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "ray", None)  # as if not installed: import fails, no spec
    assert importlib.util.find_spec("ray") is None
    runs = tmp_path / "runs"
    with pytest.raises(SystemExit) as stop:
        main(["experiment", "--scenes", "easy", "--backend", "ray", "--runs-dir", str(runs)])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert "--backend" in err and "pip install 'taskdecomp[ray]'" in err
    assert not runs.exists()
    from taskdecomp.errors import TaskdecompError
    from taskdecomp.experiments.runner import _run_ray

    with pytest.raises(TaskdecompError, match=r"taskdecomp\[ray\]"):
        _run_ray([("config", "dir", "new")], None, print)


def test_watch_refuses_a_folder_without_a_policy(tmp_path, capsys):
    assert main(["watch", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no model.zip" in err and "taskdecomp train" in err


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    """A tiny run of `taskdecomp train` with greedy checks, as a user starts it."""
    runs = tmp_path_factory.mktemp("runs")
    done = _run(
        "-m", "taskdecomp", "train", "--preset", "paper", "--scene", "easy", "--seed", "2",
        "--n-envs", "2", "--n-steps", "128", "--batch-size", "128", "--frames", "768",
        "--eval-interval", "1", "--eval-episodes", "2", "--max-steps", "100", "--runs-dir", str(runs),
        env={"OMP_NUM_THREADS": "1"},
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    (run,) = runs.iterdir()
    return run, done


@pytest.mark.slow
def test_train_shows_the_final_evaluation_and_the_next_commands(small_run):
    run, done = small_run
    # a bar through the final evaluation, not only the training's
    assert "evaluation of model.zip" in done.stderr and "4/4" in done.stderr
    lines = done.stdout.splitlines()
    assert lines[lines.index("next:") + 1 :] == [
        f"  taskdecomp report {run.parent} --out {run.parent}/report   # the table, the plots, a GIF",
        f"  tensorboard --logdir {run.parent}   # return, success and greedy checks per update",
        f"  taskdecomp watch {run}   # the trained policy: a window, a GIF or --ascii",
    ]


@pytest.mark.slow
def test_greedy_checks_are_in_tensorboard(small_run):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    run, _ = small_run
    events = EventAccumulator(str(run / "tensorboard"))
    events.Reload()
    checks = [e.step for e in events.Scalars("greedy/success_rate")]
    rows = (run / "eval.csv").read_text().splitlines()[1:]
    # one scalar per check of eval.csv (each update's, the last one's after learn included)
    assert len(checks) == len(rows) == 3
    assert checks == [int(row.split(",")[1]) for row in rows]


@pytest.mark.slow
def test_watch_replays_as_text_and_writes_a_gif_without_a_display(small_run, tmp_path):
    run, _ = small_run
    text = _run("-m", "taskdecomp", "watch", str(run), "--ascii", "--delay", "0", "--episodes", "2")
    assert text.returncode == 0, text.stderr
    assert "step 1 " in text.stdout and "sub-task 0/" in text.stdout
    assert text.stdout.count("step 0  start") == 2 and "episode 2:" in text.stdout
    grid = text.stdout.split("step 0  start", 1)[1].splitlines()[1:]
    assert grid[0] and set(grid[0]) == {"#"}  # the top wall
    gif = _run("-m", "taskdecomp", "watch", str(run), env={"DISPLAY": "", "WAYLAND_DISPLAY": ""})
    assert gif.returncode == 0, gif.stderr
    assert (run / "watch.gif").read_bytes()[:6] == b"GIF89a" and "--ascii" in gif.stdout


@pytest.mark.slow
def test_the_wheel_pulls_no_ray_and_holds_the_entry_points(tmp_path):
    """What `pip install` of the wheel (docs/getting-started.md) installs: Ray only with the
    extra; the package's `__main__`, its wrappers and its data files inside."""
    import shutil
    import zipfile

    source = tmp_path / "source"  # built from a copy: setuptools writes build/ beside the sources
    source.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, source / name)
    shutil.copytree(
        ROOT / "src", source / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info")
    )
    built = _run(
        "-m",
        "pip",
        "wheel",
        "--no-deps",
        "--no-build-isolation",
        "-q",
        "-w",
        str(tmp_path / "dist"),
        str(source),
    )
    assert built.returncode == 0, built.stderr
    (wheel,) = (tmp_path / "dist").glob("taskdecomp-*.whl")
    with zipfile.ZipFile(wheel) as archive:
        names = set(archive.namelist())
        metadata = archive.read(next(n for n in names if n.endswith("METADATA"))).decode()
    requires = [line for line in metadata.splitlines() if line.startswith("Requires-Dist: ray")]
    assert requires == ['Requires-Dist: ray<3,>=2.60; extra == "ray"']
    assert {
        "taskdecomp/__main__.py",
        "taskdecomp/wrappers.py",
        "taskdecomp/scene/scenes/medium.yaml",
    } <= names


def test_a_step_of_more_than_a_second_says_so_and_a_quick_one_says_nothing(capsys):
    import time

    from taskdecomp.cli.common import working

    with working("quick", after=0.5):
        pass
    assert capsys.readouterr().err == ""
    with working("slow step", after=0.05):
        time.sleep(0.3)
    err = capsys.readouterr().err  # not a terminal: a line when shown, one at the end
    assert err.startswith("slow step ...\n") and err.splitlines()[-1].startswith("slow step: ")
    with pytest.raises(ValueError), working("failing", after=0.05):
        time.sleep(0.2)
        raise ValueError("bad")
    assert capsys.readouterr().err == "failing ...\n"  # the error's line is the last word
