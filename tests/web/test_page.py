"""The web page in headless Chromium (Debian's, ``make browser``): bad input shown inline with
nothing written, a bundled scene from command to verified plan, and a home painted in the
page planned, trained and watched. Screenshots of each step go to out/artifacts."""

from __future__ import annotations

import time

import pytest

pytest.importorskip("fastapi")
pytest.importorskip("selenium")

import browser  # noqa: E402

pytestmark = pytest.mark.skipif(not browser.available(), reason="make browser: no chromium")

T = 48  # the page's pixels per cell


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    root = tmp_path_factory.mktemp("web")
    with browser.serving(root) as address:
        yield f"{address}/", root


@pytest.fixture
def page(server):
    url, root = server
    with browser.chromium(1300, 1400) as driver:
        driver.get(url)
        driver.session_url = url
        browser.wait(
            driver, lambda: driver.find_element("tag name", "body").get_attribute("data-ready")
        )
        browser.wait(driver, lambda: "accepts" in _text(driver, "scene-status"))
        driver.session_folder = (
            root
            / "sessions"
            / driver.execute_script("return sessionStorage.getItem('taskdecomp-session')")
        )
        yield driver
        assert browser.console_errors(driver) == []


def _text(driver, element_id: str) -> str:
    return driver.find_element("id", element_id).text


def _written(folder) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file())


def test_a_bad_upload_a_bad_edit_and_a_bad_command_are_shown_inline_nothing_written(page, tmp_path):
    bad = tmp_path / "mine.yaml"
    from taskdecomp.scene.loader import scene_text

    bad.write_text(scene_text("medium").replace("kind: container", "kind: containr"))
    page.find_element("id", "upload").send_keys(str(bad))
    browser.wait(page, lambda: "objects.F.kind" in _text(page, "upload-error"))
    assert "Did you mean 'container'" in _text(page, "upload-error")
    browser.screenshot(page, "web-bad-upload")

    name = page.find_element("css selector", '[data-field="objects.T.name"]')
    name.clear()
    name.send_keys("fridge")  # a name used twice
    browser.wait(page, lambda: "fridge" in _text(page, "scene-error"))
    beside = page.find_element("css selector", '[data-field="objects.T.name"] + .field-error')
    assert "twice" in beside.text or "fridge" in beside.text
    page.find_element("id", "save").click()  # the loader's refusal shown, no file written
    browser.wait(page, lambda: _text(page, "save-status").startswith("not saved: line "))
    assert "<text>" not in _text(page, "save-status") + _text(page, "scene-error")
    browser.screenshot(page, "web-bad-edit")
    name.clear()
    name.send_keys("table")
    browser.wait(page, lambda: "accepts" in _text(page, "scene-status"))

    page.find_element("id", "command").send_keys("put the appel on the tabel")
    browser.wait(page, lambda: "unknown words 'appel'" in _text(page, "command-error"))
    suggestions = [b.text for b in page.find_elements("css selector", "#suggestions button")]
    assert suggestions == ["apple (for 'appel')", "table (for 'tabel')"]
    browser.screenshot(page, "web-bad-command")
    assert _written(page.session_folder) == []


def test_unsaved_work_is_kept_unless_the_user_agrees_to_discard_it(page):
    from selenium.webdriver.common.action_chains import ActionChains

    def rows():
        return page.execute_script("return state.model.rows.join('\\n')")

    def confirm(accept):
        alert = browser.wait(page, lambda: page.switch_to.alert, 5)
        assert "unsaved" in alert.text.lower()
        alert.accept() if accept else alert.dismiss()

    page.find_element("id", "command").send_keys("put the apple on the table")
    browser.wait(page, lambda: _text(page, "understood").startswith("understood:"))
    page.find_element("id", "save").click()  # saved: New asks nothing
    browser.wait(page, lambda: "saved scenes/medium.yaml" in _text(page, "save-status"))
    canvas = page.find_element("id", "map")
    offset = (T + T // 2 - canvas.size["width"] // 2, 2 * T + T // 2 - canvas.size["height"] // 2)
    page.find_element("css selector", '.tool[data-tool="wall"]').click()
    ActionChains(page).move_to_element_with_offset(canvas, *offset).click().perform()
    browser.wait(page, lambda: _text(page, "save-status") == "unsaved changes")
    painted = rows()
    page.find_element("id", "new-scene").click()
    confirm(accept=False)
    page.find_element("id", "load-scene").click()
    confirm(accept=False)
    time.sleep(0.5)
    assert rows() == painted and "my-home" not in _text(page, "scene-status")
    page.find_element("id", "new-scene").click()
    confirm(accept=True)
    browser.wait(page, lambda: "my-home" in _text(page, "scene-status"))
    assert rows() != painted
    # the command is read again in the new home: the old reading does not stay
    browser.wait(page, lambda: "apple" in _text(page, "command-error"))
    assert _text(page, "understood") == ""
    page.find_element("css selector", '.tool[data-tool="support"]').click()
    ActionChains(page).move_to_element_with_offset(canvas, *offset).click().perform()
    browser.wait(page, lambda: page.execute_script("return state.valid && state.valid.label"))
    page.find_element("id", "add-thing").click()
    thing = page.execute_script("return state.model.objects.thing")
    assert thing.get("on") == "table" and "in" not in thing  # on a support, not in it
    browser.wait(page, lambda: "accepts" in _text(page, "scene-status"))
    page.find_element("id", "command").clear()
    page.find_element("id", "command").send_keys(" ")
    page.find_element("id", "command").clear()
    page.execute_script("document.getElementById('command').dispatchEvent(new Event('input'))")
    browser.wait(page, lambda: not page.find_element("id", "command-error").is_displayed())

    page.find_element("id", "load-scene").click()  # medium again; the table taken away
    confirm(accept=True)
    browser.wait(page, lambda: "medium" in _text(page, "scene-status"))
    page.find_element("id", "command").send_keys("put the apple on the table")
    browser.wait(page, lambda: _text(page, "understood").startswith("understood:"))
    page.execute_script(
        "[...document.querySelectorAll('#objects tr')].find((tr) =>"
        " tr.querySelector('[data-field=\"objects.T.name\"]'))"
        ".querySelector('button[title=remove]').click()"
    )
    browser.wait(page, lambda: _text(page, "understood") == "")


def test_a_report_is_shown_as_tables_and_text_and_no_broken_frame_before_an_episode(page):
    assert not page.find_element("id", "ep-frame").is_displayed()  # no frame yet: no icon
    markdown = (
        "# taskdecomp experiment\n\nRuns: `logs` (2 runs), **seeded**.\n\n"
        "| scene | solved |\n|---|---|\n| easy | 3/3 |\n| <b>x</b> | 0/3 |\n"
    )
    page.execute_script(
        "document.getElementById('report').replaceChildren(...reportNodes('r1', arguments[0], []));"
        "document.getElementById('report').hidden = false;",
        markdown,
    )
    cells = [c.text for c in page.find_elements("css selector", "#report table td")]
    assert [h.text for h in page.find_elements("css selector", "#report table th")] == [
        "scene",
        "solved",
    ]
    assert cells == ["easy", "3/3", "<b>x</b>", "0/3"]  # text, never read as HTML
    assert page.find_element("css selector", "#report p code").text == "logs"
    assert "|" not in _text(page, "report") and "`" not in _text(page, "report")


def test_two_tabs_keep_their_own_work(page):
    first = page.current_window_handle
    page.find_element("id", "save").click()
    browser.wait(page, lambda: "saved scenes/medium.yaml" in _text(page, "save-status"))
    page.switch_to.new_window("tab")  # a tab of its own: its own session storage
    page.get(page.session_url)
    browser.wait(page, lambda: "accepts" in _text(page, "scene-status"))
    assert [o.text for o in page.find_elements("css selector", "#saved-pick option")] == []
    other = page.execute_script("return sessionStorage.getItem('taskdecomp-session')")
    assert other != page.session_folder.name
    page.find_element("id", "scene-name").send_keys("-other")
    page.find_element("id", "save-name").clear()
    page.find_element("id", "save-name").send_keys("theirs")
    page.find_element("id", "save").click()
    browser.wait(page, lambda: "saved scenes/theirs.yaml" in _text(page, "save-status"))
    assert _written(page.session_folder) == ["scenes/medium.yaml"]
    assert _written(page.session_folder.parent / other) == ["scenes/theirs.yaml"]
    page.switch_to.window(first)
    page.find_element("id", "save").click()  # the first tab's list, again from its server
    browser.wait(
        page,
        lambda: (
            [o.text for o in page.find_elements("css selector", "#saved-pick option")] == ["medium"]
        ),
    )


@pytest.mark.slow
def test_a_bundled_scene_from_the_command_to_the_verified_plan(page):
    from selenium.webdriver.support.ui import Select

    Select(page.find_element("id", "scene-pick")).select_by_visible_text("hard")
    page.find_element("id", "load-scene").click()
    browser.wait(page, lambda: "hard" in _text(page, "scene-status"))
    browser.screenshot(page, "web-1-bundled-scene")
    page.find_element("id", "command").send_keys("put the appel on the table")
    # found and clicked in one go: the list is drawn again as the reading arrives (stale)
    browser.wait(
        page, lambda: page.find_element("css selector", "#suggestions button").click() or True
    )
    browser.wait(page, lambda: _text(page, "understood").startswith("understood: put the apple"))
    page.find_element("id", "plan-button").click()
    browser.wait(
        page, lambda: len(page.find_elements("css selector", "#verdicts li.pass")) == 5, 90
    )
    subtasks = [li.text for li in page.find_elements("css selector", "#subtasks li")]
    assert subtasks[0].startswith("take key") and subtasks[-1].startswith("put apple on table")
    browser.screenshot(page, "web-2-plan-verified")
    page.find_element("id", "step-prev").click()
    assert _text(page, "step-label") == f"sub-task {len(subtasks) - 1} of {len(subtasks)}"
    page.find_element("css selector", "#subtasks li.current")
    browser.screenshot(page, "web-3-plan-step")
    page.find_element("id", "command").send_keys(" now")  # another command: the plan goes
    browser.wait(page, lambda: "plan again" in _text(page, "plan-status"))
    assert page.find_elements("css selector", "#verdicts li, #subtasks li") == []
    assert _text(page, "step-label") == ""
    page.find_element("id", "command").send_keys(" to the moon")
    page.find_element("id", "plan-button").click()  # refused: no label of a plan stays
    browser.wait(page, lambda: _text(page, "command-error"))
    assert _text(page, "plan-status") == "" and _text(page, "step-label") == ""


def _paint(page):
    from selenium.webdriver.common.action_chains import ActionChains

    page.find_element("id", "new-scene").click()
    browser.wait(page, lambda: "my-home" in _text(page, "scene-status"))
    canvas = page.find_element("id", "map")
    width, height = canvas.size["width"], canvas.size["height"]

    def at(x, y):
        return x * T + T // 2 - width // 2, y * T + T // 2 - height // 2

    def tool(name):
        page.find_element("css selector", f'.tool[data-tool="{name}"]').click()

    def click(x, y):
        ActionChains(page).move_to_element_with_offset(canvas, *at(x, y)).click().perform()

    tool("wall")
    drag = ActionChains(page).move_to_element_with_offset(canvas, *at(4, 1)).click_and_hold()
    for y in range(2, 6):
        drag = drag.move_to_element_with_offset(canvas, *at(4, y))
    drag.release().perform()
    tool("door")
    click(4, 3)
    tool("support")
    click(2, 4)
    tool("movable")
    click(6, 2)
    tool("room")
    click(6, 1)
    browser.wait(page, lambda: "2 room(s)" in _text(page, "scene-status"))


@pytest.mark.slow
def test_a_home_painted_in_the_page_planned_trained_and_watched(page):
    _paint(page)
    browser.screenshot(page, "web-4-painted-home")
    page.find_element("id", "save").click()
    browser.wait(page, lambda: "saved scenes/my-home.yaml" in _text(page, "save-status"))
    from taskdecomp.scene import load_scene

    saved = load_scene(page.session_folder / "scenes" / "my-home.yaml")
    assert {o.kind for o in saved.objects} == {"door", "support", "movable"}
    assert len(saved.rooms) == 2 and len(saved.doors) == 1

    page.find_element("id", "command").send_keys("put the ball on the table")
    browser.wait(page, lambda: "understood: put the ball on the table" in _text(page, "understood"))
    page.find_element("id", "plan-button").click()
    browser.wait(
        page, lambda: len(page.find_elements("css selector", "#verdicts li.pass")) == 5, 90
    )
    browser.screenshot(page, "web-5-painted-plan")

    for element_id, value in (("frames", "2048"), ("eval-episodes", "1")):
        field = page.find_element("id", element_id)
        field.clear()
        field.send_keys(value)
    page.find_element("id", "train-button").click()
    browser.wait(page, lambda: page.find_element("css selector", ".job[data-state='running']"), 60)
    browser.wait(page, lambda: _text(page, "train-status") == "")  # "queued" goes when it runs
    page.find_element("css selector", ".job button.stop").click()
    browser.wait(page, lambda: page.find_element("css selector", ".job[data-state='stopped']"))
    page.find_element("css selector", ".job button.resume").click()
    browser.wait(page, lambda: page.find_element("css selector", ".job[data-state='running']"), 60)
    page.refresh()  # the page finds its run again, and the home it was drawing
    browser.wait(page, lambda: page.find_element("css selector", ".job"))
    browser.wait(page, lambda: "my-home, 2 room(s)" in _text(page, "scene-status"))
    browser.wait(
        page, lambda: page.find_element("css selector", ".job[data-state='finished']"), 400
    )
    browser.screenshot(page, "web-6-trained")
    assert "2,048 of 2,048 frames" in page.find_element("css selector", ".job").text

    page.find_element("css selector", ".job button.episode").click()
    browser.wait(page, lambda: page.find_element("id", "ep-frame").get_attribute("src"), 300)
    assert page.find_element("id", "ep-frame").is_displayed()
    page.find_element("id", "ep-next").click()
    assert "step 1 of" in _text(page, "ep-status")
    info = _text(page, "ep-info")
    assert "sub-task" in info
    assert any(a in info for a in ("left", "right", "forward", "pickup", "drop", "toggle", "done"))
    page.find_element("id", "ep-play").click()
    time.sleep(1.0)
    browser.screenshot(page, "web-7-episode")
    assert int(page.find_element("id", "ep-slider").get_attribute("value")) > 1

    page.find_element("css selector", ".job button.report").click()
    browser.wait(page, lambda: page.find_element("css selector", "#report img"), 400)
    assert "Frames to solve" in _text(page, "report")
    browser.screenshot(page, "web-8-report")
