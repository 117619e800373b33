"""How long the web page takes, in headless Chromium, from an interaction to its answer on the
screen (the issue's goal: under 200 ms), the page's own wait for a pause in typing included.

Each interaction is made in the page by a script and timed there (``performance.now()`` from
the event to the change in the element that answers it, seen by a MutationObserver), so the
figure is the user's wait without Selenium's round trips. REPEATS each, after one warm-up;
median, 95th percentile and slowest in milliseconds.

    PYTHONPATH=src python bench/web_page_latency.py [REPEATS]
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))

import browser  # noqa: E402

GOAL_MS = 200.0

#: times the script ``arguments[0]`` to the first change in the element ``arguments[1]``
TIMER = """
const [act, target, done] = [arguments[0], arguments[1], arguments[arguments.length - 1]];
const node = document.getElementById(target);
const started = performance.now();
const observer = new MutationObserver(() => {
  observer.disconnect();
  done(performance.now() - started);
});
observer.observe(node, { childList: true, subtree: true, characterData: true });
new Function(act)();
"""

#: what the user does -> (the script that does it, the element whose change answers it)
ASKS = {
    "step through the plan": (
        "document.getElementById(document.getElementById('step-label').textContent"
        ".startsWith('the whole') ? 'step-prev' : 'step-all').click();",
        "step-label",
    ),
    "type a command -> its reading": (
        "const c = document.getElementById('command');"
        "c.value = c.value === 'put the apple on the table' ? 'put the apple on the table "
        "in the living room' : 'put the apple on the table';"
        "c.dispatchEvent(new Event('input'));",
        "understood",
    ),
    "a near miss -> its suggestion": (
        "const c = document.getElementById('command');"
        "c.value = c.value === 'put the appel on the table' ? 'put the appel on the table "
        "now' : 'put the appel on the table';"
        "c.dispatchEvent(new Event('input'));",
        "suggestions",
    ),
    "edit a name -> the loader's check": (
        "const n = document.getElementById('scene-name');"
        "n.value = 'home' + Math.floor(Math.random() * 1e6);"
        "n.dispatchEvent(new Event('input'));",
        "scene-status",
    ),
    "paint a cell -> the loader's check": (
        "state.tool = state.model.rows[2][2] === '#' ? 'floor' : 'wall'; paint(2, 2, true);",
        "scene-status",
    ),
    "a bad edit -> the loader's message": (
        "const n = document.querySelector('[data-field=\"objects.T.name\"]');"
        "n.value = n.value === 'fridge' ? 'table' : 'fridge';"
        "n.dispatchEvent(new Event('input'));",
        "scene-error",
    ),
}


def main(repeats: int = 20) -> int:
    worst = 0.0
    with (
        browser.serving(Path(tempfile.mkdtemp(prefix="taskdecomp-web-bench-"))) as address,
        browser.chromium() as page,
    ):
        page.set_script_timeout(30)
        page.get(f"{address}/")
        browser.wait(page, lambda: "accepts" in page.find_element("id", "scene-status").text)
        page.find_element("id", "command").send_keys("put the apple on the table")
        page.find_element("id", "plan-button").click()
        browser.wait(page, lambda: len(page.find_elements("css selector", "#verdicts li")) >= 5,
                     every=0.2)  # fmt: skip
        print(f"the page in headless Chromium, {repeats} each after a warm-up (ms): "
              "median / p95 / max")  # fmt: skip
        for name, (act, target) in ASKS.items():
            page.execute_async_script(TIMER, act, target)
            times = []
            for _ in range(repeats):
                times.append(page.execute_async_script(TIMER, act, target))
                time.sleep(0.3)  # the next interaction after the page has settled
            times.sort()
            p95 = times[min(len(times) - 1, int(0.95 * len(times)))]
            worst = max(worst, p95)
            print(f"  {name:<36} {statistics.median(times):7.1f} {p95:7.1f} {times[-1]:7.1f}")
        errors = browser.console_errors(page)
    verdict = "met" if worst < GOAL_MS else "NOT met"
    print(f"slowest p95 {worst:.1f} ms: the {GOAL_MS:.0f} ms goal {verdict}; "
          f"{len(errors)} console errors")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 20))
