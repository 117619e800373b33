"""Long jobs (training, reports, episodes) in worker processes, with a queue and cancel, their
state on disk so that they outlive the page and the server.

Holds:
    Jobs -- the queue: ``submit`` writes ``jobs/<id>.json`` in the page's folder (queued), a
        thread starts queued jobs as slots free up (one training at a time and one other
        job: the project's machines have few cores), ``cancel`` stops one (its process group
        gets SIGTERM; a training keeps its last checkpoint), ``resume`` queues a stopped
        training again with ``--resume``. ``recover`` (at start) takes back what the last
        server left: a job whose process still runs is watched again, a training whose
        process is gone is queued to resume from its checkpoint. ``shutdown`` stops the
        running jobs as "interrupted", which the next start resumes.
    Job -- one job's record.

Each job is ``python -m taskdecomp.cli ARGS`` (or one of this package's workers) in its own
process group, its output in ``jobs/<id>.out``; the page reads only the records.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
import uuid
from dataclasses import asdict, dataclass, field
from pathlib import Path

from taskdecomp.files import write_atomically
from taskdecomp.web.sessions import Session, Workspace

__all__ = ["Job", "Jobs"]

#: concurrent jobs per pool: a training's cores, and one for reports and episodes beside it
SLOTS = {"train": 1, "other": 1}
ACTIVE = ("queued", "running")


@dataclass
class Job:
    id: str
    kind: str  # train, report, episode
    argv: list[str]  # after the interpreter
    label: str = ""
    state: str = "queued"  # queued, running, stopped, finished, failed, interrupted
    pid: int | None = None
    returncode: int | None = None
    created: float = field(default_factory=time.time)
    started: float | None = None
    ended: float | None = None
    resume: bool = False
    #: what the page needs to find its results (a training's runs folder, a report's folder)
    info: dict = field(default_factory=dict)

    @property
    def pool(self) -> str:
        return "train" if self.kind == "train" else "other"


class Jobs:
    def __init__(self, workspace: Workspace, poll: float = 0.3) -> None:
        self.workspace = workspace
        self.poll = poll
        self.lock = threading.RLock()
        self.processes: dict[str, subprocess.Popen] = {}
        self.stopping = threading.Event()
        self.thread: threading.Thread | None = None

    # -- records ---------------------------------------------------------------------------

    def _path(self, session: Session, job_id: str) -> Path:
        return session.inside(session.jobs, f"{job_id}.json")

    def _write(self, session: Session, job: Job) -> None:
        text = json.dumps(asdict(job), indent=1)
        write_atomically(self._path(session, job.id), lambda tmp: tmp.write_text(text))

    def read(self, session: Session, job_id: str) -> Job | None:
        path = self._path(session, job_id)
        if not path.is_file():
            return None
        return Job(**json.loads(path.read_text()))

    def all(self, session: Session) -> list[Job]:
        jobs = [Job(**json.loads(p.read_text())) for p in session.jobs.glob("*.json")]
        return sorted(jobs, key=lambda job: job.created)

    def output(self, session: Session, job: Job, tail: int = 4000) -> str:
        path = session.jobs / f"{job.id}.out"
        if not path.is_file():
            return ""
        with path.open("rb") as handle:
            handle.seek(max(0, path.stat().st_size - tail))
            return handle.read().decode("utf-8", "replace")

    # -- the page's requests ---------------------------------------------------------------

    def submit(self, session: Session, kind: str, argv: list[str], label: str = "",
               info: dict | None = None, job_id: str | None = None) -> Job:  # fmt: skip
        job = Job(job_id or uuid.uuid4().hex[:12], kind, argv, label, info=info or {})
        with self.lock:
            self._write(session, job)
        self.wake()
        return job

    def cancel(self, session: Session, job_id: str) -> Job | None:
        with self.lock:
            job = self.read(session, job_id)
            if job is None or job.state not in ACTIVE:
                return job
            if job.state == "running":
                self._signal(job)
            job.state, job.ended = "stopped", time.time()
            self._write(session, job)
            return job

    def resume(self, session: Session, job_id: str) -> Job | None:
        with self.lock:
            job = self.read(session, job_id)
            if job is None or job.kind != "train" or job.state not in ("stopped", "interrupted",
                                                                       "failed"):  # fmt: skip
                return job
            job.state, job.resume, job.pid, job.returncode = "queued", True, None, None
            self._write(session, job)
        self.wake()
        return job

    # -- the worker thread -----------------------------------------------------------------

    def start(self) -> None:
        self.recover()
        self.thread = threading.Thread(target=self._loop, name="taskdecomp-jobs", daemon=True)
        self.thread.start()

    def wake(self) -> None:
        if self.thread is None:  # no thread (a test's app without its lifespan): step now
            self.step()

    def _loop(self) -> None:
        while not self.stopping.wait(self.poll):
            try:
                self.step()
            except OSError as error:  # a full disk: keep going, say it on the console
                print(f"taskdecomp serve: jobs: {error}", file=sys.stderr)

    def step(self) -> None:
        """Note the jobs that ended, and start queued ones where a slot is free."""
        with self.lock:
            busy = {pool: 0 for pool in SLOTS}
            queued: list[tuple[Session, Job]] = []
            for session in self.workspace.sessions():
                for job in self.all(session):
                    if job.state == "running":
                        if self._ended(session, job):
                            continue
                        busy[job.pool] += 1
                    elif job.state == "queued":
                        queued.append((session, job))
            for session, job in sorted(queued, key=lambda pair: pair[1].created):
                if busy[job.pool] < SLOTS[job.pool]:
                    self._launch(session, job)
                    busy[job.pool] += 1

    def _ended(self, session: Session, job: Job) -> bool:
        process = self.processes.get(job.id)
        if process is not None:
            code = process.poll()
            if code is None:
                return False
            self.processes.pop(job.id)
        elif job.pid is not None and _alive(job.pid):
            return False  # a process the last server started, still running
        else:
            code = None
        job.returncode, job.ended = code, time.time()
        job.state = "finished" if code == 0 or (code is None and self._done(job)) else "failed"
        self._write(session, job)
        return True

    @staticmethod
    def _done(job: Job) -> bool:
        runs = Path(job.info.get("runs", ""))
        return job.kind == "train" and any(runs.glob("*/summary.json"))

    @staticmethod
    def _resumable(job: Job) -> bool:
        """Whether the training has a run to resume: one stopped before ``train`` wrote its
        run folder's config.json (while it planned and checked the task) starts afresh."""
        runs = Path(job.info.get("runs", ""))
        return runs.is_dir() and any(runs.glob("*/config.json"))

    def _launch(self, session: Session, job: Job) -> None:
        again = job.resume and self._resumable(job)
        argv = [sys.executable, *job.argv, *(["--resume"] if again else [])]
        out = (session.jobs / f"{job.id}.out").open("ab")
        out.write(f"$ {' '.join(argv[1:])}\n".encode())
        out.flush()
        process = subprocess.Popen(argv, cwd=session.folder, stdout=out, stderr=subprocess.STDOUT,
                                   stdin=subprocess.DEVNULL, start_new_session=True)  # fmt: skip
        out.close()
        self.processes[job.id] = process
        job.state, job.pid, job.started = "running", process.pid, time.time()
        self._write(session, job)

    def _signal(self, job: Job) -> None:
        if job.pid is None:
            return
        try:
            os.killpg(job.pid, signal.SIGTERM)
        except (ProcessLookupError, PermissionError):
            return
        process = self.processes.pop(job.id, None)
        if process is not None:
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(job.pid, signal.SIGKILL)
                process.wait()

    # -- the server's start and end --------------------------------------------------------

    def recover(self) -> None:
        """What the last server left: running jobs whose process is gone become queued (a
        training resumes from its checkpoint) or failed; interrupted trainings resume."""
        with self.lock:
            for session in self.workspace.sessions():
                for job in self.all(session):
                    gone = job.state == "running" and not (job.pid and _alive(job.pid))
                    if job.state == "interrupted" or gone:
                        if job.kind == "train" and not self._done(job):
                            job.state, job.resume, job.pid = "queued", True, None
                        else:
                            job.state = "finished" if self._done(job) else "failed"
                        self._write(session, job)

    def shutdown(self) -> None:
        """Stop the loop and the running jobs ("interrupted": the next server resumes them)."""
        self.stopping.set()
        if self.thread is not None:
            self.thread.join(timeout=5)
        with self.lock:
            for session in self.workspace.sessions():
                for job in self.all(session):
                    if job.state == "running":
                        self._signal(job)
                        job.state, job.ended = "interrupted", time.time()
                        self._write(session, job)


def _alive(pid: int) -> bool:
    """Whether ``pid`` runs and is one of taskdecomp's processes (a reused pid is not)."""
    try:
        os.kill(pid, 0)
        cmdline = Path(f"/proc/{pid}/cmdline").read_bytes()
    except (ProcessLookupError, PermissionError, FileNotFoundError):
        return False
    except OSError:
        return True
    status = Path(f"/proc/{pid}/stat").read_text().split(") ")[-1][:1]
    return b"taskdecomp" in cmdline and status != "Z"
