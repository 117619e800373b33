"""Headless Chromium for the browser tests (the documentation site, the web page).

Debian's ``chromium`` and ``chromedriver`` packages, installed by ``make browser`` (which
``make test`` runs first), driven through Selenium. :func:`chromium` starts one, with the
browser's console log readable (``console_errors``); screenshots go to ``ARTIFACTS``
(``TASKDECOMP_ARTIFACTS``, else ``out/artifacts``), kept by CI.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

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
