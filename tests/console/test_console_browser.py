"""The console in a real browser (Debian's chromium through Playwright), as an operator uses it:
load sar-1, ask a foil by clicking, read the answer, edit a speed, undo it, save; the map and
the Gantt chart are drawn; the keyboard alone is enough; it fits 1280x800."""

from __future__ import annotations

import re
from collections.abc import Iterator
from typing import Any

import pytest
from console_support import Live, corrupt, fixture_browser, fixture_live
from screens import VIEWPORT, ConsolePage, new_session, not_blank

from cemrs_core.plugin import load_scenario, save_scenario

FIXTURES = (fixture_browser, fixture_live)  # imported for pytest, which knows them as browser and live

SPEED = "robot_types.ambulance.speed"


@pytest.fixture
def ui(browser: Any, live: Live) -> Iterator[ConsolePage]:
    """A fresh tab on a session of its own on sar-1."""
    page = browser.new_page(viewport=VIEWPORT)
    console = ConsolePage(page, live.url)
    console.open(f"#s={new_session(page, live.url, 'sar-1')}")
    yield console
    assert console.errors == [], console.errors  # no script error on the way
    page.close()


def test_an_operator_asks_a_foil_by_clicking_and_reads_the_answer(ui: ConsolePage) -> None:
    page = ui.page
    assert "sar-1" in page.inner_text("#s-side") and "makespan 40.4 min" in page.inner_text("#makespan")
    text = ui.ask_by_clicking([("D1", "dumptruck1"), ("D1", "ambulance1"), ("D1", "firetruck1")])
    assert "D1 needs capacity 1150" in text and "dumptruck1" in text  # traits by name, not a vector
    assert page.locator("#map-f .route").count() >= 3  # S' drawn along its routes, beside S
    assert page.locator('#gantt-f rect.bar.work[data-task="D1"]').count() == 2  # dumptruck1 and ambulance1
    assert page.locator('#gantt-s rect.bar.work[data-task="D1"]').count() == 1  # firetruck1 alone in S
    assert "makespan" in page.inner_text("#foil-makespan")
    assert page.locator("#history li").count() == 1 and "dumptruck1 -> D1" in page.inner_text("#history")
    assert "Why is dumptruck1 not assigned to D1?" in page.inner_text("#answer")


def test_an_operator_edits_a_speed_undoes_it_and_saves(ui: ConsolePage, live: Live) -> None:
    page = ui.page
    ui.show_tab("types")
    ui.edit(SPEED, 3)
    assert ui.value(SPEED).endswith("3") and page.locator("#stale").is_visible()
    assert not page.locator("#ask").is_enabled() or not page.locator("#builder .cell").first.is_enabled()
    page.click("#undo")
    ui.expect(page.locator("#stale")).to_be_hidden()
    assert ui.value(SPEED) == "8"
    ui.show_tab("edits")
    assert "(undone)" in page.inner_text("#pane-edits")
    ui.show_tab("types")
    ui.edit(SPEED, 9)
    page.click("#save")
    target = live.folder / "sar-1.yaml"  # a built-in scenario is saved beside the database
    ui.expect(page.locator("#message")).to_contain_text("Saved D to")
    assert load_scenario(target).robot_types["ambulance"].speed == 9
    ui.edit(SPEED, 10)
    asked: list[str] = []
    page.once("dialog", lambda d: (asked.append(d.message), d.accept()))
    page.click("#save")  # the file exists now: the page asks before overwriting it
    ui.expect(page.locator("#message")).to_contain_text("Saved D to")
    assert asked and "exists; confirm to overwrite it" in asked[0]
    assert load_scenario(target).robot_types["ambulance"].speed == 10


def test_the_map_and_the_gantt_charts_are_drawn(ui: ConsolePage) -> None:
    ui.ask_by_clicking([("H1", "firetruck2")])
    ui.page.mouse.move(0, 0)
    for selector in ("#map-s", "#gantt-s", "#map-f", "#gantt-f"):
        png = ui.page.locator(selector).screenshot()
        assert not_blank(png), selector


def test_hovering_shows_a_tasks_requirements_and_a_robots_type(ui: ConsolePage) -> None:
    page = ui.page
    page.hover('#map-s .task[data-task="D1"] circle')
    tip = page.locator("#tooltip")
    ui.expect(tip).to_be_visible()
    assert "requires: capacity 1150, arm 1, forklift 1" in tip.inner_text()  # the tables' names, no vector
    page.hover('#map-s .robot[data-robot="ambulance1"] polygon')
    ui.expect(tip).to_contain_text("speed 8 m/s")
    assert "traits: capacity 2500, stretcher 1, arm 1" in tip.inner_text()


def test_the_keyboard_alone_asks_and_corrects(ui: ConsolePage) -> None:
    page = ui.page
    ui.ready_for_foils()
    ui.cell("D2", "ambulance1").focus()
    page.keyboard.press("Enter")  # a cell is a button: the foil gets "ambulance1 -> D2"
    page.focus("#foil-text")
    page.keyboard.type("ambulanse1 -> D1")
    page.keyboard.press("Enter")
    ui.expect(page.locator(".typed-error")).to_contain_text("did you mean 'ambulance1'")
    page.fill("#foil-text", "why is H1 before H2")
    page.keyboard.press("Enter")
    ui.expect(page.locator("ol.draft li")).to_have_count(2)
    page.keyboard.press("Control+Enter")
    page.wait_for_selector("#explanation")
    assert page.locator("#history li").count() == 1
    ui.show_tab("types")
    page.focus(f'button.edit[data-entry="{SPEED}"]')
    page.keyboard.press("Enter")
    page.keyboard.type("5")
    page.keyboard.press("Enter")
    ui.expect(page.locator("#stale")).to_be_visible()
    page.focus("#history button")
    page.keyboard.press("Control+z")
    ui.expect(page.locator("#stale")).to_be_hidden()


def test_it_fits_1280_by_800_with_s_beside_s_prime(ui: ConsolePage) -> None:
    page = ui.page
    ui.ask_by_clicking([("D1", "ambulance1")])
    assert page.evaluate("document.documentElement.scrollWidth") <= VIEWPORT["width"]
    # where each part sits in its panel's content, whatever the panel has scrolled
    top = ("s => { const e = document.querySelector(s); const p = e.closest('.panel');"
           " return e.getBoundingClientRect().top - p.getBoundingClientRect().top + p.scrollTop; }")
    for left, right in (("#map-s", "#map-f"), ("#gantt-s", "#gantt-f")):
        assert abs(page.evaluate(top, left) - page.evaluate(top, right)) < 2, (left, right)  # S beside S'
    system, sandbox = page.locator("#system").bounding_box(), page.locator("#sandbox").bounding_box()
    assert system["x"] + system["width"] <= sandbox["x"] and sandbox["x"] + sandbox["width"] <= VIEWPORT["width"]
    assert page.evaluate(top, "#gantt-s") + page.locator("#gantt-s").bounding_box()["height"] < VIEWPORT["height"]
    matrix = page.locator("#builder table.matrix").bounding_box()
    assert matrix["x"] + matrix["width"] <= sandbox["x"] + sandbox["width"]  # the whole of A' in view
    assert page.locator("#explanation").is_visible()


def test_diagnose_shows_the_values_to_check_and_sets_one(browser: Any, live: Live) -> None:
    save_scenario(load_scenario("sar-1").with_speed("ambulance", 2), live.folder / "slow.yaml")
    page = browser.new_page(viewport=VIEWPORT)
    ui = ConsolePage(page, live.url)
    ui.open(f"#s={new_session(page, live.url, 'slow.yaml')}")
    ui.ready_for_foils()
    ui.cell("B1", "ambulance1").click()
    ui.cell("B1", "firetruck2").click()
    page.click("#diagnose")
    box = page.locator("#diagnosis")
    ui.expect(box).to_contain_text("Diagnosis of ambulance1 -> B1; firetruck2 -/-> B1", timeout=120_000)
    setter = box.locator("button.set").first
    entry = setter.get_attribute("data-entry") or ""
    # named for a screen reader and the eye: what it sets and to what, never an entry path
    name = setter.inner_text()
    assert re.fullmatch(r"Set \w+ [\w ]+ to [\d.]+( m/s)?", name) and "." not in name.split(" to ")[0], name
    assert setter.get_attribute("data-revision") not in (None, "")  # what the page compares with D's revision
    setter.click()
    ui.expect(page.locator("#stale")).to_be_visible()
    ui.show_tab("edits")
    log = page.inner_text("#pane-edits")  # the log names the value in words: "B1 stretcher requirement 0 → 1"
    assert entry.split(".")[1] in log and "→" in log and page.locator("#pane-edits li").count() == 1
    assert ui.errors == []
    page.close()


def test_study_mode_asks_before_and_after(browser: Any, live: Live) -> None:
    corrupt(live.folder, "study.yaml", errors=(1, 1, 1))
    page = browser.new_page(viewport=VIEWPORT)
    ui = ConsolePage(page, live.url)
    sid = page.request.post(f"{live.url}/api/sessions", data={"scenario": "study.yaml"}).json()["id"]
    ui.open(f"#s={sid}")
    page.wait_for_selector("#assess-yes")
    assert page.locator("#sandbox-body").is_hidden() and page.locator("#save").is_hidden()
    assert page.locator("#choice-explainer").is_disabled()
    page.click("#assess-no")
    ui.ready_for_foils()
    ui.ask_by_clicking([("D1", "ambulance1")])
    page.click("#finish")
    page.click("#finish-yes")
    ui.expect(page.locator("#study-gate")).to_contain_text("This scenario is finished")
    assert (live.folder / "console.runs.csv").read_text().count("\n") == 2  # the header and this run
    assert ui.errors == []
    page.close()
