"""Regenerate docs/web.png, the README's screenshot of the web page (``taskdecomp serve``).

Starts the app on a free port in a temporary folder, opens it in headless Chromium (Debian's,
``make browser``), paints nothing: opens the bundled medium scene, types a command, plans it
and waits for verify's verdicts, then saves the window.

    PYTHONPATH=src .venv/bin/python docs/web_screenshot.py [OUT.png]
"""

from __future__ import annotations

import socket
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).parents[1]
sys.path.insert(0, str(ROOT / "tests"))

import uvicorn  # noqa: E402

import browser  # noqa: E402
from taskdecomp.web.app import create_app  # noqa: E402


def _wait(condition, seconds: float = 90.0):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        try:
            if condition():
                return
        except Exception:  # not there yet
            pass
        time.sleep(0.1)
    raise SystemExit("the page did not get there in time")


def main(out: Path) -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    app = create_app(Path(tempfile.mkdtemp(prefix="taskdecomp-web-shot-")))
    server = uvicorn.Server(uvicorn.Config(app, port=port, log_level="warning"))
    threading.Thread(target=server.run, daemon=True).start()
    while not server.started:
        time.sleep(0.05)
    with browser.chromium(1280, 1000) as page:
        page.get(f"http://127.0.0.1:{port}/")
        _wait(lambda: "accepts" in page.find_element("id", "scene-status").text)
        page.find_element("id", "command").send_keys(
            "take the apple out of the fridge and put it on the table"
        )
        page.find_element("id", "plan-button").click()
        _wait(lambda: len(page.find_elements("css selector", "#verdicts li")) == 5)
        page.save_screenshot(str(out))
    server.should_exit = True
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs" / "web.png"))
