"""Shared fixtures: compiled games go to one temporary cache per test session."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session", autouse=True)
def game_cache(tmp_path_factory):
    """Keep compiled games out of the user's ~/.cache during tests."""
    folder = tmp_path_factory.mktemp("taskdecomp-cache")
    patch = pytest.MonkeyPatch()
    patch.setenv("TASKDECOMP_CACHE", str(folder))
    yield folder
    patch.undo()
