"""The bad-input corpus: bad scene files (tests/data/bad/*.yaml and tests/data/bad/*/*.yaml
beside grids/ and plans/, each saying on its first line what its error must say, or, after
``# accept:``, what a rightly accepted file prints) and command lines
(tests/data/bad_commands*.yaml; exit 0 for a case that must be accepted) and output paths
(tests/data/bad_outputs.yaml, issue 31's), run in this process
through ``taskdecomp.cli.main`` with a time limit. Used by tests/test_bad_inputs.py and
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
SECONDS = 20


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
    stdout: str = ""
    files_lost: tuple[str, ...] = ()  # changed or removed
    tmp: str = ""  # the folder it ran in: a case's {tmp}

    @property
    def kind(self) -> str:
        if self.status is None:
            return "hang"
        if "Traceback" in self.stderr:
            return "traceback"
        if self.status == 1 or "internal error" in self.stderr:
            return "internal error"
        if self.status == 0:
            return "accepted"
        return "refused"

    def verdict(self, case: Case) -> str:
        """The outcome as bench/bad_inputs.py counts it, against what the case expects."""
        kind = self.kind
        if kind in ("hang", "traceback", "internal error"):
            return kind
        says = case.says.replace("{tmp}", self.tmp)
        if case.exit == 0 and kind == "accepted":
            said = says in self.stdout + self.stderr
            return "accepted rightly" if said else "accepted, other output"
        if case.exit == 0:
            return "false refusal"
        if kind == "accepted":
            return "silent accept"
        # a step that ran past a second says so first ("planning (...) ..."): not the refusal
        said = [
            line
            for line in self.stderr.strip().splitlines()
            if not (line.endswith(" ...") and not line.startswith("taskdecomp: error:"))
        ]
        if len(said) != 1:
            return "multi-line refusal"
        if self.status != case.exit or says not in self.stderr:
            return "refused, other message"
        if self.files_lost:
            return "refused, lost files"
        return "refused, left files" if self.files_left else "refused cleanly"


#: the folders of scene files beside tests/data/bad/*.yaml (grids and plans are not scenes)
NOT_SCENES = ("grids", "plans")


def _scene_cases() -> list[Case]:
    found = []
    paths = [*BAD.glob("*.yaml")]
    paths += [p for p in BAD.glob("*/*.yaml") if p.parent.name not in NOT_SCENES]
    for path in sorted(paths):
        first = path.read_bytes().split(b"\n", 1)[0].decode("utf-8", "replace").lstrip("\ufeff")
        accept = first.startswith("# accept:")
        says = first.removeprefix("# accept:" if accept else "# expect:").strip()
        name = str(path.relative_to(BAD).with_suffix(""))
        found.append(Case(f"scene:{name}", ("scenes", str(path)), 0 if accept else 2, says))
    return found


def cases() -> list[Case]:
    found = _scene_cases()
    for listing in sorted(DATA.glob("bad_commands*.yaml")):
        tag = listing.stem.removeprefix("bad_commands").lstrip("_")
        for number, entry in enumerate(yaml.safe_load(listing.read_text())):
            args = tuple(str(a) for a in entry["args"])
            name = f"cli{tag}{number:03d}:{' '.join(args)[:60]}"
            found.append(Case(name, args, entry["exit"], entry["says"]))
    # issue 31's output paths and faults (their own file)
    for number, entry in enumerate(yaml.safe_load((DATA / "bad_outputs.yaml").read_text())):
        args = tuple(str(a) for a in entry["args"])
        found.append(
            Case(f"out{number:03d}:{' '.join(args)[:60]}", args, entry["exit"], entry["says"])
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
    make_output_fixtures(tmp)


LOG = "update,frames,fps,seconds,episodes,return_mean,success_rate\n1,2048,900,2.2,4,50,0.5\n"


def _fake_run(run: Path, log: str = LOG) -> None:
    import json

    from taskdecomp.train.config import TrainConfig

    run.mkdir(parents=True)
    (run / "config.json").write_text(json.dumps(TrainConfig(scene="medium").to_dict()))
    (run / "log.csv").write_text(log)


def make_output_fixtures(tmp: Path) -> None:
    """The fixtures of bad_outputs.yaml: runs, a project, a user's folders, a FIFO, a link."""
    import os

    _fake_run(tmp / "runs" / "run1")
    _fake_run(tmp / "project" / "runs" / "run1")
    (tmp / "project" / "notes.txt").write_text("a user's notes\n")
    (tmp / "docs").mkdir()
    (tmp / "docs" / "thesis.txt").write_text("a user's thesis\n")
    (tmp / "pddl").mkdir()
    (tmp / "pddl" / "domain.pddl").write_text("(define (domain mine))\n")
    os.mkfifo(tmp / "fifo")
    (tmp / "dangling").symlink_to("nowhere")
    medium = (Path(__file__).parents[1] / "src/taskdecomp/scene/scenes/medium.yaml").read_text()
    (tmp / "scene.yaml").write_text(medium)
    _fake_run(tmp / "damaged" / "cut")
    (tmp / "damaged" / "cut" / "summary.json").write_text('{"run": "cut", "fra')
    _fake_run(tmp / "damaged" / "words", LOG.replace("2048,900", "many,fast"))


class _Expired(BaseException):
    """A case ran past SECONDS (a BaseException: no handler of main() can take it)."""


def _fill(arg: str, tmp: Path) -> str:
    """{tmp}, {bad}, and the generated inputs' placeholders (tests/bad_input_generated.py)."""
    from bad_input_generated import fill

    return fill(arg.replace("{tmp}", str(tmp)).replace("{bad}", str(BAD)))


def _files(tmp: Path) -> set[str]:
    return {str(p.relative_to(tmp)) for p in tmp.rglob("*")}


def _contents(tmp: Path) -> dict[str, bytes]:
    """Every regular file under ``tmp`` with its bytes (a FIFO is never opened)."""
    return {str(p.relative_to(tmp)): p.read_bytes() for p in tmp.rglob("*")
            if p.is_file() and not p.is_symlink()}  # fmt: skip


def run(case: Case, tmp: Path) -> Outcome:
    """Run one case in ``tmp`` (its fixtures made); what it printed and left behind."""
    from taskdecomp.cli import main

    args = [_fill(a, tmp) for a in case.args]
    before = _files(tmp)
    contents = _contents(tmp)
    stderr, stdout = io.StringIO(), io.StringIO()

    def expire(signum, frame):
        raise _Expired  # not TimeoutError: an OSError, which main() reports as a refusal

    previous = signal.signal(signal.SIGALRM, expire)
    signal.alarm(SECONDS)
    started = time.perf_counter()
    status: int | None
    try:
        with contextlib.redirect_stderr(stderr), contextlib.redirect_stdout(stdout):
            try:
                status = main(args)
            except SystemExit as done:  # argparse
                status = done.code if isinstance(done.code, int) else 2
    except _Expired:
        status = None
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    left = tuple(sorted(_files(tmp) - before))
    seconds = time.perf_counter() - started
    now = _contents(tmp)
    lost = tuple(sorted(name for name, data in contents.items() if now.get(name) != data))
    return Outcome(status, stderr.getvalue(), seconds, left, stdout.getvalue(), lost, str(tmp))
