"""The standard streams as Unix tools treat them: a reader that stops reading ends the command
quietly (141), and a closed standard output reads as /dev/null, never a traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

TASKDECOMP = str(Path(sys.executable).parent / "taskdecomp")


def _bash(command: str, cache: Path) -> subprocess.CompletedProcess:
    """``command`` run by bash with a bare PATH and ``cache`` as the cache folder."""
    return subprocess.run(
        command,
        shell=True,
        executable="/bin/bash",
        capture_output=True,
        text=True,
        env={"PATH": "/usr/bin:/bin", "TASKDECOMP_CACHE": str(cache)},
        timeout=120,
    )


@pytest.mark.slow
def test_a_reader_that_stops_reading_ends_the_command_quietly(tmp_path):
    # more lines than a pipe holds, so the command is still writing when head has gone
    for i in range(1500):
        (tmp_path / f"h{i}.yaml").symlink_to(
            Path(__file__).parent / "data" / "homes" / "two_doors_one_side.yaml"
        )
    paths = f"'{tmp_path}'/h*.yaml"
    listing = _bash(
        f"'{TASKDECOMP}' scenes {paths} | head -c 5; exit ${{PIPESTATUS[0]}}", tmp_path / "cache"
    )
    assert listing.returncode == 141 and listing.stderr == "" and len(listing.stdout) == 5


def test_a_closed_standard_output_is_no_traceback(tmp_path):
    closed = _bash(f"'{TASKDECOMP}' task medium 'put the apple on the table' >&-", tmp_path)
    assert closed.returncode == 0 and "Traceback" not in closed.stderr
