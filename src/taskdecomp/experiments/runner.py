"""Running a grid: local worker processes (one run per core) or Ray for a cluster.

Holds:
    plan_runs -- each config with its folder and what will happen: skip (finished), resume
        (a checkpoint), or start. A config's folder is the one whose config.json has the
        same identity (every setting resolved), whatever its name; a new run gets
        ``run_name``.
    run_grid -- run what is not finished; a stopped sweep resumes where it was.

No scheduler of our own beyond the local pool: Ray schedules on a cluster.
"""

from __future__ import annotations

import multiprocessing
import os
import threading
from pathlib import Path

from taskdecomp.errors import TaskdecompError
from taskdecomp.experiments.runs import RunsError, identity_key, index_runs
from taskdecomp.train.config import TrainConfig

__all__ = ["BACKENDS", "check_ray_address", "plan_runs", "run_grid", "run_one"]

BACKENDS = ("local", "ray")


def plan_runs(configs: list[TrainConfig], runs_dir: Path) -> list[tuple[TrainConfig, Path, str]]:
    planned = []
    index = index_runs(runs_dir)
    for config in configs:
        run_dir = index.get(identity_key(config))
        if run_dir is None:
            run_dir = Path(runs_dir) / config.run_name
            if (run_dir / "config.json").is_file():
                raise RunsError(
                    f"{run_dir} holds another run (its config.json differs from this one's); "
                    "move it away or choose another --runs-dir"
                )
        if (run_dir / "summary.json").is_file():
            action = "skip"
        elif (run_dir / "checkpoint.json").is_file():
            action = "resume"
        else:
            action = "start"
        planned.append((config, run_dir, action))
    return planned


def run_one(config_dict: dict, run_dir: str, action: str) -> dict:
    """One run in this process (a pool worker or a Ray task)."""
    from taskdecomp.train.trainer import train

    config = TrainConfig.from_dict(config_dict)
    return train(
        config, run_dir, resume=action == "resume", force=action == "start", progress=False
    )


def _run_one_star(job):
    return run_one(*job)


def run_grid(
    configs: list[TrainConfig],
    runs_dir: Path,
    backend: str = "local",
    workers: int | None = None,
    address: str | None = None,
    say=print,
) -> list[dict]:
    """Run every unfinished config; returns the summaries of the runs done now."""
    jobs = [
        (config.to_dict(), str(run_dir), action)
        for config, run_dir, action in plan_runs(configs, runs_dir)
        if action != "skip"
    ]
    if not jobs:
        say("every run of the grid is finished")
        return []
    if backend == "ray":
        return _run_ray(jobs, address, say)
    workers = workers or max(1, min(len(jobs), os.cpu_count() or 1))
    say(f"running {len(jobs)} run(s) on {workers} local worker(s)")
    with Progress(jobs, say):
        if workers == 1:
            return [_announce(run_one(*job), say) for job in jobs]
        context = multiprocessing.get_context("spawn")
        with context.Pool(workers, maxtasksperchild=1) as pool:
            return [_announce(s, say) for s in pool.imap_unordered(_run_one_star, jobs)]


#: seconds between two progress reports of a grid's local runs
PROGRESS_SECONDS = 30.0


class Progress:
    """While a grid runs on local workers (which train without a bar), every ``every``
    seconds a line per run that moved since the last: its frames of its budget and the
    success rate of its last update, read from its log.csv."""

    def __init__(self, jobs, say, every: float = PROGRESS_SECONDS) -> None:
        self.runs = [(Path(run_dir), config["frames"]) for config, run_dir, _ in jobs]
        self.say, self.every = say, every
        self.seen: dict[Path, float] = {}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, daemon=True)

    def __enter__(self) -> Progress:
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join()

    def _loop(self) -> None:
        while not self._stop.wait(self.every):
            for line in self.lines():
                self.say(line)

    def lines(self) -> list[str]:
        """The report of the runs that moved since the last call."""
        found = []
        for run_dir, budget in self.runs:
            last = _last_row(run_dir / "log.csv")
            if last is None or last.get("frames") is None:
                continue
            frames = last["frames"]
            if self.seen.get(run_dir) == frames:
                continue
            self.seen[run_dir] = frames
            success = last.get("success_rate")
            rate = "-" if success is None else f"{success:.2f}"
            found.append(f"  {run_dir.name}: {frames:,.0f} of {budget:,} frames "
                         f"({frames / budget:.0%}), success {rate}")  # fmt: skip
        return found


def _last_row(path: Path) -> dict | None:
    """The last whole row of a run's log.csv (its numbers), None while there is none."""
    try:
        with open(path, "rb") as handle:
            header = handle.readline().decode().strip().split(",")
            handle.seek(0, os.SEEK_END)
            handle.seek(max(0, handle.tell() - 4096))
            rows = handle.read().decode(errors="replace").split("\n")
    except OSError:
        return None
    whole = [r for r in rows[:-1] if r.count(",") == len(header) - 1]  # the last may be cut
    if not whole or whole[-1].split(",")[0] == header[0]:
        return None
    values = {}
    for name, value in zip(header, whole[-1].split(","), strict=True):
        try:
            values[name] = float(value) if value else None
        except ValueError:
            return None
    return values


def _announce(summary: dict, say) -> dict:
    solved = summary["frames_to_solve"]
    say(f"finished {summary['run']}: frames to solve {solved if solved is not None else 'never'}")
    return summary


#: seconds to wait for a Ray cluster's address to answer
RAY_CONNECT_SECONDS = 10.0


def check_ray_address(address: str | None, seconds: float = RAY_CONNECT_SECONDS) -> None:
    """Refuse (RunsError) an address of a Ray cluster that does not answer within
    ``seconds``: Ray itself retries for minutes. None and 'auto' are left to Ray."""
    import socket

    if address is None or address in ("auto", "local"):
        return
    where = address.split("://", 1)[-1].rsplit("/", 1)[0]
    host, sign, port = where.rpartition(":")
    if not sign or not port.isdigit() or not host:
        raise RunsError(f"--address {address!r}: write HOST:PORT of a Ray cluster's head node")
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=seconds).close()
    except (OSError, OverflowError, UnicodeError) as error:
        raise RunsError(
            f"--address {address}: no Ray cluster answers there within {seconds:.0f} s "
            f"({error}); check the head node's address, or leave --address out to start Ray "
            "on this machine"
        ) from None


def _run_ray(jobs, address: str | None, say) -> list[dict]:
    check_ray_address(address)
    try:
        import ray
    except ImportError:
        raise TaskdecompError(
            "the ray backend needs Ray, an optional extra: pip install 'taskdecomp[ray]'"
        ) from None

    ray.init(
        address=address, ignore_reinit_error=True, include_dashboard=False, log_to_driver=False
    )
    say(f"running {len(jobs)} run(s) on Ray ({ray.cluster_resources().get('CPU', 0):.0f} CPUs)")
    remote = ray.remote(num_cpus=1)(run_one)
    pending = [remote.remote(*job) for job in jobs]
    summaries = []
    while pending:
        done, pending = ray.wait(pending, num_returns=1)
        summaries.append(_announce(ray.get(done[0]), say))
    return summaries
