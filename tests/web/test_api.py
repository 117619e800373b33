"""The web page's API through FastAPI's TestClient (httpx): the home's routes, the command's,
the sessions kept apart, and nothing written for bad input."""

from __future__ import annotations

import json

import pytest

pytest.importorskip("fastapi")

from fastapi.testclient import TestClient  # noqa: E402

from taskdecomp.scene import load_scene, parse_scene  # noqa: E402
from taskdecomp.scene.loader import bundled_scenes, scene_text  # noqa: E402
from taskdecomp.web.app import create_app  # noqa: E402
from taskdecomp.web.scene_text import model_of_text, text_of_model  # noqa: E402

A, B = "a" * 32, "b" * 32


@pytest.fixture
def client(tmp_path):
    with TestClient(create_app(tmp_path, run_jobs=False)) as client:
        client.root = tmp_path
        yield client


def _model(client, name="medium", session=A):
    answer = client.get(f"/api/s/{session}/scene", params={"name": name}).json()
    assert answer["ok"], answer
    return answer["model"]


def _written(root) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file())


@pytest.mark.parametrize("name", bundled_scenes())
def test_a_bundled_scene_goes_to_the_page_and_back_to_the_same_scene(name):
    scene = load_scene(name)
    again = parse_scene(text_of_model(model_of_text(scene_text(name))))
    assert again.map_rows == scene.map_rows
    assert again.objects == scene.objects
    assert [r.name for r in again.rooms] == [r.name for r in scene.rooms]
    assert again.task == scene.task and again.agent_direction == scene.agent_direction


def test_the_page_lists_the_bundled_scenes_and_draws_one_as_show_does(client):
    listed = client.get(f"/api/s/{A}/scenes").json()
    assert [s["name"] for s in listed["bundled"]] == bundled_scenes()
    model = _model(client)
    answer = client.post(f"/api/s/{A}/validate", json=model).json()
    assert answer["ok"] and answer["scene"]["label"] and answer["error"] is None
    png = client.post(f"/api/s/{A}/render", params={"tile": 16}, json=model)
    assert png.headers["content-type"] == "image/png"
    from io import BytesIO

    from PIL import Image

    assert Image.open(BytesIO(png.content)).size == (6 * 16, 6 * 16)


def test_a_bad_edit_is_answered_with_the_loaders_field_and_nothing_is_written(client):
    model = _model(client)
    model["objects"]["T"]["name"] = "fridge"  # a name used twice
    before = _written(client.root)
    answer = client.post(f"/api/s/{A}/validate", json=model).json()
    assert not answer["ok"]
    assert answer["error"]["field"].startswith("objects.")
    assert "fridge" in answer["error"]["message"]
    saved = client.post(f"/api/s/{A}/save", json={"name": "bad", "model": model}).json()
    assert not saved["ok"] and saved["error"]["message"] == answer["error"]["message"]
    model["objects"]["T"]["name"] = "table"
    model["objects"]["T"]["color"] = "pink"
    answer = client.post(f"/api/s/{A}/validate", json=model).json()
    assert answer["error"]["field"] == "objects.T.color" and "Allowed" in answer["error"]["fix"]
    assert _written(client.root) == before


def test_a_map_error_names_the_row_and_column(client):
    model = _model(client)
    model["rows"][2] = model["rows"][2][:-1]  # a ragged row
    error = client.post(f"/api/s/{A}/validate", json=model).json()["error"]
    assert error["field"] == "map" and error["line"] is not None
    # the page's own text has no file name: "line N:", never "<text>:N:"
    assert error["message"].startswith(f"line {error['line']}: map:"), error["message"]
    assert "<text>" not in error["message"]


def test_uploads_are_checked_by_the_loader_size_limited_and_never_written(client):
    before = _written(client.root)
    good = client.post(f"/api/s/{A}/upload", files={"file": ("home.yaml", scene_text("hard"))})
    assert good.json()["ok"] and good.json()["model"]["name"] == "hard"
    bad_text = scene_text("medium").replace("kind: container", "kind: containr")
    bad = client.post(f"/api/s/{A}/upload", files={"file": ("mine.yaml", bad_text)}).json()
    assert not bad["ok"]
    assert bad["error"]["file"] == "mine.yaml" and bad["error"]["field"] == "objects.F.kind"
    assert "Did you mean 'container'" in bad["error"]["message"]
    big = client.post(f"/api/s/{A}/upload", files={"file": ("big.yaml", b"#" * 1_100_000)})
    assert big.status_code == 413  # the request itself is over the limit
    chunked = client.post(f"/api/s/{A}/validate", content=iter([b"{}"]))
    assert chunked.status_code == 411  # a body of no stated length is not read
    binary = client.post(f"/api/s/{A}/upload", files={"file": ("x.yaml", b"\xff\xfe\x00")}).json()
    assert not binary["ok"] and "UTF-8" in binary["error"]["message"]
    assert _written(client.root) == before


def test_save_writes_the_scene_file_inside_the_pages_folder_only(client):
    model = _model(client, "easy")
    answer = client.post(f"/api/s/{A}/save", json={"name": "../../escape", "model": model}).json()
    assert answer["ok"] and answer["file"] == "scenes/escape.yaml"
    path = client.root / "sessions" / A / "scenes" / "escape.yaml"
    assert load_scene(path).objects == load_scene("easy").objects
    assert not (client.root.parent / "escape.yaml").exists()
    assert client.get(f"/api/s/{A}/saved/escape").text == path.read_text()
    assert client.get(f"/api/s/{A}/reports/x/..%2F..%2Fjobs").status_code == 404


def test_two_pages_do_not_see_each_others_work(client):
    model = _model(client, "easy")
    client.post(f"/api/s/{A}/save", json={"name": "mine", "model": model})
    assert client.get(f"/api/s/{A}/scenes").json()["saved"] == ["mine"]
    assert client.get(f"/api/s/{B}/scenes").json()["saved"] == []
    assert client.get(f"/api/s/{B}/saved/mine").status_code == 404
    assert (
        client.get(f"/api/s/{B}/scene", params={"name": "mine", "source": "saved"}).status_code
        == 404
    )
    assert client.get("/api/s/not-an-id/scenes").status_code == 404


def test_a_command_is_read_with_its_near_misses_offered(client):
    model = _model(client)
    answer = client.post(
        f"/api/s/{A}/read", json={"model": model, "command": "put the appel on the table"}
    ).json()
    assert not answer["ok"] and answer["suggestions"] == {"appel": "apple"}
    assert "unknown word 'appel'" in answer["message"]
    # the command line's flag is no use in the page: the page offers its suggestions to click
    assert "--yes" not in answer["message"] and "Click a suggestion" in answer["message"]
    answer = client.post(
        f"/api/s/{A}/read", json={"model": model, "command": "put the apple on the table"}
    ).json()
    assert answer["ok"] and answer["understood"] == "put the apple on the table in the living room"
    refused = client.post(
        f"/api/s/{A}/plan", json={"model": model, "command": "fly to the moon"}
    ).json()
    assert not refused["ok"] and "ticket" not in refused


def _events(text: str) -> list[tuple[str, dict]]:
    events, name = [], None
    for line in text.splitlines():
        if line.startswith("event:"):
            name = line.split(":", 1)[1].strip()
        elif line.startswith("data:") and name:
            events.append((name, json.loads(line.split(":", 1)[1])))
    return events


def test_the_plan_and_verifys_verdicts_stream_from_a_worker(client):
    model = _model(client)
    ticket = client.post(
        f"/api/s/{A}/plan", json={"model": model, "command": "put the apple on the table"}
    ).json()
    assert client.get(f"/api/s/{B}/plan/{ticket['ticket']}").status_code == 404  # not B's
    with client.stream("GET", f"/api/s/{A}/plan/{ticket['ticket']}") as response:
        events = _events("".join(response.iter_text()))
    names = [name for name, _ in events]
    assert names[:3] == ["started", "reading", "plan"] and names[-2:] == ["done", "end"]
    plan = dict(events)["plan"]
    assert [s["text"] for s in plan["subtasks"]][-1] == "put apple on table"
    assert [s["command"] for s in plan["steps"]] == plan["commands"]
    (x, y), (tx, ty) = plan["steps"][-1]["cells"][-1], plan["subtasks"][-1]["cells"][0]
    assert abs(x - tx) + abs(y - ty) == 1  # the route ends beside the table
    checks = [data for name, data in events if name == "check"]
    assert len(checks) == 5 and all(c["passed"] for c in checks)


def test_a_runs_curve_is_read_from_its_log_an_update_without_episodes_too(tmp_path):
    from taskdecomp.web.run_routes import progress

    run = tmp_path / "run"
    run.mkdir()
    (run / "config.json").write_text(json.dumps({"frames": 6144}))
    (run / "log.csv").write_text(
        "update,frames,fps,seconds,episodes,return_mean,return_std,return_min,return_max,"
        "length_mean,success_rate,subtasks_mean\n"
        "1,2048,1159.6,1.77,0,,,,,,,\n"
        "2,4096,1000.0,3.5,2,99.5,1.0,98.0,101.0,104.0,0.5,2.0\n"
        "3,61"  # a row being written
    )
    curve = progress(run)
    assert curve["points"] == [[2048, None, None], [4096, 0.5, 99.5]]
    assert curve["frames"] == 4096 and curve["total"] == 6144 and not curve["finished"]
    assert progress(None)["points"] == []
