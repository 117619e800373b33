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
    if workers == 1:
        return [_announce(run_one(*job), say) for job in jobs]
    context = multiprocessing.get_context("spawn")
    with context.Pool(workers, maxtasksperchild=1) as pool:
        return [_announce(summary, say) for summary in pool.imap_unordered(_run_one_star, jobs)]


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
