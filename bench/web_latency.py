"""How fast the web page's server answers each interaction (the issue's goal: under 200 ms;
training and verify show progress instead, so their figure is the time to the first event).

Starts ``taskdecomp serve``'s app with uvicorn on a free port in a temporary folder and asks
it over real HTTP (httpx), as the page does: each request REPEATS times after one warm-up,
the median, the 95th percentile and the slowest printed in milliseconds.

    PYTHONPATH=src python bench/web_latency.py [REPEATS]
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from pathlib import Path

import httpx

sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))

import browser  # noqa: E402
from taskdecomp.scene.loader import scene_text  # noqa: E402

SID = "0" * 32
GOAL_MS = 200.0


def _first_event(client: httpx.Client, url: str) -> None:
    with client.stream("GET", url) as response:
        for line in response.iter_lines():
            if line.startswith("event:"):
                return


def main(repeats: int = 30) -> int:
    root = Path(tempfile.mkdtemp(prefix="taskdecomp-web-bench-"))
    with browser.serving(root) as base, httpx.Client(timeout=60) as client:
        api = f"{base}/api/s/{SID}"
        model = client.get(f"{api}/scene", params={"name": "medium"}).json()["model"]
        bad = {**model, "objects": {**model["objects"], "T": {"name": "fridge", "kind": "support"}}}
        command = {"model": model, "command": "put the apple on the table"}
        near = {"model": model, "command": "put the appel on the tabel"}
        upload = scene_text("hard")

        def ticket() -> str:
            return client.post(f"{api}/plan", json=command).json()["ticket"]

        asks = {
            "open the page (GET /)": lambda: client.get(base + "/"),
            "the page's script": lambda: client.get(base + "/static/editor.js"),
            "list scenes": lambda: client.get(f"{api}/scenes"),
            "open a bundled scene": lambda: client.get(f"{api}/scene", params={"name": "hard"}),
            "check an edit (valid)": lambda: client.post(f"{api}/validate", json=model),
            "check an edit (bad)": lambda: client.post(f"{api}/validate", json=bad),
            "draw the map (PNG)": lambda: client.post(f"{api}/render?tile=48", json=model),
            "upload a scene file": lambda: client.post(
                f"{api}/upload", files={"file": ("h.yaml", upload)}
            ),
            "save": lambda: client.post(f"{api}/save", json={"name": "m", "model": model}),
            "read a command": lambda: client.post(f"{api}/read", json=command),
            "read a near miss": lambda: client.post(f"{api}/read", json=near),
            "plan: ticket": ticket,
            "plan: first event (progress)": lambda: _first_event(client, f"{api}/plan/{ticket()}"),
            "list runs": lambda: client.get(f"{api}/jobs"),
        }
        print(f"web page interactions, {repeats} each after a warm-up (ms): median / p95 / max")
        worst = 0.0
        for name, ask in asks.items():
            ask()
            times = []
            for _ in range(repeats):
                started = time.perf_counter()
                ask()
                times.append((time.perf_counter() - started) * 1000)
            times.sort()
            p95 = times[min(len(times) - 1, int(0.95 * len(times)))]
            worst = max(worst, p95)
            print(f"  {name:<30} {statistics.median(times):7.1f} {p95:7.1f} {times[-1]:7.1f}")
        started = time.perf_counter()
        with client.stream("GET", f"{api}/plan/{ticket()}") as response:
            lines = list(response.iter_lines())
        seconds = time.perf_counter() - started
        checks = sum(line == "event: check" for line in lines)
        print(f"  plan and verify to the end (a worker): {seconds:.2f} s, {checks} verdicts")
    verdict = "met" if worst < GOAL_MS else "NOT met"
    print(f"slowest p95 {worst:.1f} ms: the {GOAL_MS:.0f} ms goal {verdict}")
    return 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 30))
