"""Regenerate docs/web.png, the README's screenshot of the web page (``taskdecomp serve``).

Starts the app on a free port in a temporary folder, opens it in headless Chromium (Debian's,
``make browser``), paints nothing: opens the bundled medium scene, types a command, plans it
and waits for verify's verdicts, then saves the window.

    PYTHONPATH=src .venv/bin/python docs/web_screenshot.py [OUT.png]
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).parents[1]
sys.path.insert(0, str(ROOT / "tests"))

import browser  # noqa: E402


def main(out: Path) -> int:
    with (
        browser.serving(Path(tempfile.mkdtemp(prefix="taskdecomp-web-shot-"))) as address,
        browser.chromium(1280, 1000) as page,
    ):
        page.get(f"{address}/")
        browser.wait(page, lambda: "accepts" in page.find_element("id", "scene-status").text, 90)
        page.find_element("id", "command").send_keys(
            "take the apple out of the fridge and put it on the table"
        )
        page.find_element("id", "plan-button").click()
        browser.wait(page, lambda: len(page.find_elements("css selector", "#verdicts li")) == 5,
                     90)  # fmt: skip
        page.save_screenshot(str(out))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs" / "web.png"))
