"""The bad-input corpus: bad scene files (tests/data/bad/*.yaml, each saying what its error must
say) and bad command lines (tests/data/bad_commands.yaml), run in this process through
``taskdecomp.cli.main`` with a time limit. Used by tests/test_bad_inputs.py and
bench/bad_inputs.py."""

from __future__ import annotations

import contextlib
import io
import signal
import time
from dataclasses import dataclass
from pathlib import Path

import yaml

DATA = Path(__file__).parent / "data"
BAD = DATA / "bad"
SECONDS = 10


@dataclass(frozen=True)
class Case:
    name: str
    args: tuple[str, ...]
    exit: int
    says: str


@dataclass(frozen=True)
class Outcome:
    status: int | None  # None: it hung (ran past SECONDS)
    stderr: str
    seconds: float
    files_left: tuple[str, ...]

    @property
    def kind(self) -> str:
        if self.status is None:
            return "hang"
        if "Traceback" in self.stderr or "internal error" in self.stderr:
            return "traceback"
        if self.status == 0:
            return "accepted"
        return "refused"


def cases() -> list[Case]:
    found = []
    for path in sorted(BAD.glob("*.yaml")):
        first = path.read_bytes().split(b"\n", 1)[0].decode("utf-8", "replace")
        says = first.removeprefix("# expect:").strip()
        found.append(Case(f"scene:{path.stem}", ("scenes", str(path)), 2, says))
    for number, entry in enumerate(yaml.safe_load((DATA / "bad_commands.yaml").read_text())):
        args = tuple(str(a) for a in entry["args"])
        found.append(
            Case(f"cli{number:03d}:{' '.join(args)[:60]}", args, entry["exit"], entry["says"])
        )
    return found


def make_fixtures(tmp: Path) -> None:
    """The files the command lines' {tmp} names."""
    (tmp / "file.txt").write_text("not a scene, not a folder\n")
    (tmp / "existing.png").write_bytes(b"\x89PNG")
    (tmp / "empty").mkdir()
    broken = tmp / "broken" / "run1"
    broken.mkdir(parents=True)
    (broken / "config.json").write_text("{damaged")
    (broken / "log.csv").write_text("update,frames\n")
    medium = (Path(__file__).parents[1] / "src/taskdecomp/scene/scenes/medium.yaml").read_text()
    (tmp / "blocked.yaml").write_text(medium.replace("#..D.#\n  #.T#.#", "#.TD.#\n  #..#.#"))


def _files(tmp: Path) -> set[str]:
    return {str(p.relative_to(tmp)) for p in tmp.rglob("*")}


def run(case: Case, tmp: Path) -> Outcome:
    """Run one case in ``tmp`` (its fixtures made); what it printed and left behind."""
    from taskdecomp.cli import main

    args = [a.replace("{tmp}", str(tmp)).replace("{bad}", str(BAD)) for a in case.args]
    before = _files(tmp)
    stderr = io.StringIO()

    def expire(signum, frame):
        raise TimeoutError

    previous = signal.signal(signal.SIGALRM, expire)
    signal.alarm(SECONDS)
    started = time.perf_counter()
    status: int | None
    try:
        with contextlib.redirect_stderr(stderr), contextlib.redirect_stdout(io.StringIO()):
            try:
                status = main(args)
            except SystemExit as done:  # argparse
                status = done.code if isinstance(done.code, int) else 2
    except TimeoutError:
        status = None
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    left = tuple(sorted(_files(tmp) - before))
    return Outcome(status, stderr.getvalue(), time.perf_counter() - started, left)
