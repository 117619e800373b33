"""The documentation site, opened page by page in headless Chromium (tests/browser.py).

`.ci/run` runs `make docs` (into `out/site`) before `make test`; a site built there after the
last change to `docs/` and `mkdocs.yml` is the one checked, else the test builds its own into
a temporary folder. Every page must render: no raw Markdown in its text (a code fence, a
snippet mark `--8<--`, a heading mark `#` at a line start, `**`), no console error, no broken
image, not empty. Screenshots of the main pages go to `out/artifacts` (`TASKDECOMP_ARTIFACTS`),
the folder `.ci/run` keeps as the run's artifacts.
"""

from __future__ import annotations

import functools
import os
import re
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest

import browser

ROOT = Path(__file__).parents[1]
BUILT = ROOT / "out" / "site"
MAIN_PAGES = ("", "getting-started/", "scenes/", "commands/", "rewards/", "training/",
              "experiments/", "results/")  # fmt: skip

# what the page shows the reader: the article's text outside code (text nodes, as written, so
# a line of the source is a line here), its code blocks apart, the images that did not load
READ_PAGE = """
const article = document.querySelector('article') || document.body;
const prose = [];
const walker = document.createTreeWalker(article, NodeFilter.SHOW_TEXT);
for (let node = walker.nextNode(); node; node = walker.nextNode()) {
  if (!node.parentElement.closest('pre, code, script, style')) prose.push(node.textContent);
}
const code = Array.from(article.querySelectorAll('pre')).map(e => e.textContent).join('\\n');
const broken = Array.from(document.images)
  .filter(i => !i.complete || i.naturalWidth === 0).map(i => i.getAttribute('src'));
return [prose.join(''), code, broken, document.readyState];
"""
FENCE = re.compile(r"^\s*(```|~~~)|--8<--", re.MULTILINE)
HEADING = re.compile(r"^\s*#{1,6}(\s|$)", re.MULTILINE)


def raw_markdown(prose: str, code: str) -> list[str]:
    """The lines of a rendered page that still read as Markdown source.

    >>> raw_markdown("Title\\n## Setup\\nsome **bold** text", "")
    ['## Setup', 'some **bold** text']
    >>> raw_markdown("plain", "x = 2 ** 3\\n# a comment\\n```python")
    ['```python']
    """
    lines = [line.strip() for line in prose.splitlines()
             if FENCE.search(line) or HEADING.match(line) or "**" in line]  # fmt: skip
    # inside code a comment or a power is fine; a fence there is a block that swallowed another
    return lines + [line.strip() for line in code.splitlines() if FENCE.search(line)]


def _newest_source() -> float:
    sources = [
        ROOT / "mkdocs.yml",
        *(ROOT / "docs").rglob("*"),
        *(ROOT / "bench/results").glob("*"),
    ]
    return max(path.stat().st_mtime for path in sources if path.is_file())


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    """`out/site` when `make docs` built it after the last change, else a fresh build."""
    if (BUILT / "sitemap.xml").exists() and (
        BUILT / "sitemap.xml"
    ).stat().st_mtime > _newest_source():
        return BUILT
    folder = tmp_path_factory.mktemp("site")
    env = {**os.environ, "DISABLE_MKDOCS_2_WARNING": "true", "NO_MKDOCS_2_WARNING": "1",
           "PYTHONPATH": os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")])}  # fmt: skip
    built = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--quiet", "-d", str(folder)],
        cwd=ROOT, env=env, capture_output=True, text=True,
    )  # fmt: skip
    assert built.returncode == 0, built.stderr
    return folder


@pytest.fixture(scope="module")
def served(site) -> Iterator[str]:
    """The site over HTTP on a free local port (the search's worker needs http://, not file://)."""

    class Quiet(SimpleHTTPRequestHandler):
        def log_message(self, *args) -> None:
            pass

    server = ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(site)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()


def _read(driver, seconds: float = 30.0):
    """READ_PAGE once the page has loaded (``get`` may return while a page still loads)."""
    deadline = time.monotonic() + seconds
    while (found := driver.execute_script(READ_PAGE))[
        3
    ] != "complete" and time.monotonic() < deadline:
        time.sleep(0.1)
    return found


def pages(site: Path) -> list[str]:
    return sorted(
        "" if page.parent == site else page.parent.relative_to(site).as_posix() + "/"
        for page in site.rglob("index.html")
    )


@pytest.mark.slow
@pytest.mark.skipif(not browser.available(), reason="chromium and chromedriver: `make browser`")
def test_every_page_renders_in_chromium(site, served):
    problems = []
    with browser.chromium() as driver:
        for page in pages(site):
            driver.get(served + page)
            prose, code, broken, state = _read(driver)
            assert state == "complete", page
            words = len(prose.split()) + len(code.split())
            for line in raw_markdown(prose, code):
                problems.append(f"{page}: raw Markdown {line[:80]!r}")
            problems += [f"{page}: console {error}" for error in browser.console_errors(driver)]
            problems += [f"{page}: broken image {src}" for src in broken]
            if words < 5:
                problems.append(f"{page}: empty ({words} words)")
            if page in MAIN_PAGES:
                browser.screenshot(driver, "site-" + (page.strip("/").replace("/", "-") or "index"))
    assert len(pages(site)) > 20
    assert not problems, "\n".join(problems)


@pytest.mark.skipif(not browser.available(), reason="chromium and chromedriver: `make browser`")
def test_the_check_sees_a_broken_page(tmp_path):
    """The page check itself: an unclosed fence, a heading mark and a missing image are seen."""
    (tmp_path / "index.html").write_text(
        "<html><body><article>\n<p>Command line:</p>\n<p>```bash taskdecomp plan</p>\n"
        "<p>## For any trainer</p>\n<pre>x = 1 ** 2\n# a comment\n```python\n</pre>\n"
        '<p>Fine <code>**kwargs</code></p>\n<img src="missing.png"></article></body></html>'
    )  # fmt: skip  (Markdown writes a newline between blocks, as here)
    with browser.chromium() as driver:
        driver.get(tmp_path.joinpath("index.html").as_uri())
        prose, code, broken, _ = driver.execute_script(READ_PAGE)
    assert raw_markdown(prose, code) == [
        "```bash taskdecomp plan",
        "## For any trainer",
        "```python",
    ]
    assert broken == ["missing.png"]


SOURCES = sorted([ROOT / "README.md", *(ROOT / "docs").rglob("*.md")])


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_fence_closes_and_lists_nest_at_four_spaces(path):
    """What the browser would show as raw text, found in the source: a fence left open
    swallows the rest of the page; Python-Markdown nests a list (or a fence) in a list item
    only at four spaces, so one at one to three spaces restarts the numbering."""
    fence = None
    for number, line in enumerate(path.read_text().splitlines(), 1):
        stripped = line.lstrip()
        if fence is None and re.match(r"(```|~~~)", stripped):
            fence = stripped[:3]
            assert (len(line) - len(stripped)) % 4 == 0, f"{path.name}:{number}: fence at {line!r}"
        elif fence is not None and stripped.startswith(fence) and not stripped[3:].strip():
            fence = None
        elif fence is not None:
            assert not re.match(r"(```|~~~)\w", stripped), (
                f"{path.name}:{number}: a fence in a fence"
            )
        elif fence is None:
            indent = len(line) - len(stripped)
            nested = re.match(r"([-*+]|\d+\.) ", stripped)
            assert not (nested and indent % 4), (
                f"{path.name}:{number}: list item at {indent} spaces"
            )
    assert fence is None, f"{path.name}: a {fence} fence never closes"
