"""Headless Chromium and the web app for the browser tests (the documentation site, the web
page) and the scripts that drive the page (bench/web_*latency.py, docs/web_screenshot.py).

Debian's ``chromium`` and ``chromedriver`` packages, installed by ``make browser`` (which
``make test`` runs first), driven through Selenium. :func:`chromium` starts one, with the
browser's console log readable (``console_errors``); screenshots go to ``ARTIFACTS``
(``TASKDECOMP_ARTIFACTS``, else ``out/artifacts``), kept by CI. :func:`serving` runs
``taskdecomp serve``'s app on a free port; :func:`wait` waits for the page (or anything).
"""

from __future__ import annotations

import os
import shutil
import socket
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

ROOT = Path(__file__).parents[1]
ARTIFACTS = Path(os.environ.get("TASKDECOMP_ARTIFACTS", ROOT / "out" / "artifacts"))


def available() -> bool:
    """Whether chromium and its driver are installed (``make browser``)."""
    return bool(shutil.which("chromium") and shutil.which("chromedriver"))


@contextmanager
def chromium(width: int = 1200, height: int = 900) -> Iterator:
    """A headless Chromium (a Selenium ``WebDriver``) of the given window size."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium") or "chromium"
    for argument in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
                     f"--window-size={width},{height}"):  # fmt: skip
        options.add_argument(argument)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)
    try:
        yield driver
    finally:
        driver.quit()


def console_errors(driver) -> list[str]:
    """The browser console's errors since the last call (SEVERE entries)."""
    return [entry["message"] for entry in driver.get_log("browser") if entry["level"] == "SEVERE"]


def screenshot(driver, name: str) -> Path:
    """Save the window as ``ARTIFACTS/name.png``."""
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    path = ARTIFACTS / f"{name}.png"
    driver.save_screenshot(str(path))
    return path


@contextmanager
def serving(root: Path) -> Iterator[str]:
    """``taskdecomp serve``'s app over the folder ``root``, served by uvicorn in a thread on a
    free port of 127.0.0.1 until the block ends: its address (``http://127.0.0.1:PORT``)."""
    import uvicorn

    from taskdecomp.web.app import create_app

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    config = uvicorn.Config(create_app(root), host="127.0.0.1", port=port, log_level="warning")
    server = uvicorn.Server(config)
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    while not server.started:
        time.sleep(0.05)
    try:
        yield f"http://127.0.0.1:{port}"
    finally:
        server.should_exit = True
        thread.join(timeout=20)


def wait(driver, condition: Callable[[], Any], seconds: float = 30.0, every: float = 0.1) -> Any:
    """Call ``condition`` every ``every`` seconds until it returns something true (an
    exception counts as not yet: an element not there, a server not up) and return that.
    Past ``seconds``, AssertionError; with a ``driver`` (else None) its window is saved first,
    as ``ARTIFACTS/timeout.png``."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        try:
            value = condition()
        except Exception:  # not there yet
            value = None
        if value:
            return value
        time.sleep(every)
    if driver is None:
        raise AssertionError(f"not in time ({seconds:g} s)")
    path = screenshot(driver, "timeout")
    raise AssertionError(f"the page did not get there in time ({path})")
