"""The answer in the browser as an operator meets it: readable lines whose values of D are
chips opening their editors, the entries it reveals marked in the tables, nothing stale on
offer once D changed (marked out of date, Set and adopt off, S' cleared), an undo back to a
planned D with its S back, the history's revisions, and an S' better than S adopted."""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Iterator
from typing import Any

import pytest
from conftest import BETTER, WEAK
from console_support import Live, config, crane_scenario, fixture_browser, fixture_live, plugins
from screens import VIEWPORT, ConsolePage, new_session

from cemrs_console.app import create_app
from cemrs_console.server import Background
from cemrs_core.plugin import load_scenario, save_scenario

FIXTURES = (fixture_browser, fixture_live)  # imported for pytest, which knows them as browser and live

SPEED = "robot_types.ambulance.speed"


@pytest.fixture(scope="module", name="weak")
def fixture_weak(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Live]:
    """A server whose planner misses the better plan of crane.yaml."""
    folder = tmp_path_factory.mktemp("weak")
    crane_scenario(folder)
    app = create_app(dataclasses.replace(config(folder), planner_options=WEAK), plugins())
    with Background(app) as server:
        yield Live(server.url, folder)


def tab(browser: Any, live: Live, scenario: str) -> ConsolePage:
    page = browser.new_page(viewport=VIEWPORT)
    ui = ConsolePage(page, live.url)
    ui.open(f"#s={new_session(page, live.url, scenario)}")
    return ui


@pytest.fixture
def ui(browser: Any, live: Live) -> Iterator[ConsolePage]:
    console = tab(browser, live, "sar-1")
    yield console
    assert console.errors == [], console.errors
    console.page.close()


def test_the_answer_is_prose_and_its_values_are_chips_that_open_their_editors(ui: ConsolePage) -> None:
    page = ui.page
    ui.ask_by_clicking([("D1", "dumptruck1"), ("D1", "ambulance1"), ("D1", "firetruck1")])
    assert page.locator("#explanation pre").count() == 0 and page.locator("#explanation p").count() >= 1
    chips = page.locator("#explanation button.chip")
    assert chips.count() >= 3
    speed = page.locator('#explanation button.chip[data-chip$=".speed"]').first
    entry = speed.get_attribute("data-chip")
    kind = entry.split(".")[1]
    assert speed.get_attribute("aria-label") == f"Edit {kind} speed, {speed.inner_text().strip()}"
    speed.click()
    ui.expect(page.locator("#tab-types")).to_have_attribute("aria-selected", "true")
    field = page.locator(f'input.editor[data-entry="{entry}"]')
    ui.expect(field).to_be_focused()
    page.keyboard.press("Escape")
    requirement = page.locator('#explanation button.chip[data-chip^="tasks."]').first
    requirement.click()  # from the robot types back to the tasks
    ui.expect(page.locator("#tab-tasks")).to_have_attribute("aria-selected", "true")
    ui.expect(page.locator(f'input.editor[data-entry="{requirement.get_attribute("data-chip")}"]')).to_be_focused()


def test_the_entries_an_answer_reveals_are_marked_while_it_holds(ui: ConsolePage) -> None:
    page = ui.page
    ui.ask_by_clicking([("D1", "ambulance1")])
    marked = page.locator("#pane-tasks td.value.revealed button.edit")
    assert marked.count() >= 1
    assert "shown in the answer" in (marked.first.get_attribute("aria-label") or "")
    d1 = '#pane-tasks td.value.revealed button.edit[data-entry="tasks.D1.requires.capacity"]'
    assert page.locator(d1).count() == 1
    ui.show_tab("types")
    ui.edit(SPEED, 3)
    assert page.locator("td.value.revealed").count() == 0  # an answer for an earlier D marks nothing


def test_after_an_edit_the_answer_is_out_of_date_and_s_prime_is_cleared(ui: ConsolePage) -> None:
    page = ui.page
    ui.ask_by_clicking([("D1", "ambulance1")])
    routes = page.locator("#map-f svg.map-svg .route")  # the drawing's, not its legend's
    assert routes.count() >= 1 and page.locator("#gantt-f rect.bar").count() >= 1
    assert page.locator("#answer-outdated").count() == 0
    ui.show_tab("types")
    ui.edit(SPEED, 3)
    note = page.locator("#answer-outdated")
    ui.expect(note).to_contain_text("out of date")
    ui.expect(note).to_contain_text("computed for an earlier D")
    assert routes.count() == 0 and page.locator("#gantt-f rect.bar").count() == 0
    # its values are D's of then: no longer editors, so nothing offers the old 8 m/s as today's
    assert page.locator("#explanation button.chip").count() == 0 and page.locator("#explanation .chip.old").count() >= 1
    assert ui.cell("D2", "ambulance1").is_disabled()  # no foil on an S out of date
    page.click("#replan")
    ui.expect(page.locator("#stale")).to_be_hidden()
    ui.expect(page.locator("ol.draft li.empty")).to_have_count(1)  # the question chips were about the old S
    assert page.locator("#answer-outdated").is_visible()


def test_undo_back_to_a_planned_d_restores_its_plan_without_replan(ui: ConsolePage) -> None:
    page = ui.page
    ui.show_tab("types")
    ui.edit(SPEED, 2)
    page.click("#replan")
    ui.expect(page.locator("#stale")).to_be_hidden()
    replanned = page.inner_text("#makespan")
    assert "40.4 min" not in replanned
    page.click("#undo")
    ui.expect(page.locator("#makespan")).to_contain_text("makespan 40.4 min")
    assert page.locator("#stale").is_hidden() and page.locator("#replan").is_disabled()
    page.click("#redo")
    ui.expect(page.locator("#makespan")).to_have_text(replanned)
    assert page.locator("#stale").is_hidden()


def test_history_shows_each_answers_revision_and_an_old_one_replayed_is_marked(ui: ConsolePage) -> None:
    page = ui.page
    ui.ask_by_clicking([("D1", "ambulance1")])
    ui.show_tab("types")
    ui.edit(SPEED, 3)
    page.click("#replan")
    ui.expect(page.locator("#stale")).to_be_hidden()
    ui.ask_by_clicking([("D2", "ambulance1")])
    ui.expect(page.locator("#history li")).to_have_count(2)
    items = page.locator("#history button.history-item")
    assert "D rev 1" in items.nth(0).inner_text() and "earlier" not in items.nth(0).inner_text()  # newest first
    assert "D rev 0 (an earlier D)" in items.nth(1).inner_text()
    assert page.locator("#answer-outdated").count() == 0
    items.nth(1).click()
    ui.expect(page.locator("#answer-outdated")).to_contain_text("computed for an earlier D (D rev 0; D is now rev 1)")
    assert "D rev 0" in page.inner_text("#answer h3")


def test_a_diagnosis_for_an_earlier_d_has_its_set_buttons_off(browser: Any, live: Live) -> None:
    save_scenario(load_scenario("sar-1").with_speed("ambulance", 2), live.folder / "slow.yaml")
    ui = tab(browser, live, "slow.yaml")
    page = ui.page
    ui.ready_for_foils()
    ui.cell("B1", "ambulance1").click()
    ui.cell("B1", "firetruck2").click()
    page.click("#diagnose")
    setters = page.locator("#diagnosis li button")
    ui.expect(setters.first).to_be_enabled(timeout=120_000)
    ui.edit("tasks.D1.requires.capacity", 1000)
    ui.expect(page.locator("#diagnosis")).to_contain_text("computed for an earlier D")
    for i in range(setters.count()):
        assert setters.nth(i).is_disabled()
    page.click("#undo")  # D as diagnosed again: its values may be set again
    ui.expect(setters.first).to_be_enabled()
    assert ui.errors == []
    page.close()


def test_an_infeasible_foil_draws_the_nearest_feasible_plan_so_captioned(ui: ConsolePage) -> None:
    page = ui.page
    ui.ask_by_clicking([("D1", "firetruck1")])  # nobody left on D1
    ui.expect(page.locator("#foil-makespan")).to_contain_text("nearest feasible plan")
    for figure in ("#map-f", "#gantt-f"):
        ui.expect(page.locator(f"{figure} .plan-caption")).to_contain_text("nearest feasible plan to your foil, not S′")
    assert page.locator("#map-f svg.map-svg .route").count() >= 1
    assert page.locator('#gantt-f rect.bar.work[data-task="D1"]').count() == 1  # firetruck2 on D1, as the answer says


def test_an_s_prime_better_than_s_is_adopted_from_the_answer(browser: Any, weak: Live) -> None:
    ui = tab(browser, weak, "crane.yaml")
    page = ui.page
    ui.ready_for_foils()
    for question in BETTER:
        page.fill("#foil-text", question)
        page.keyboard.press("Enter")
    ui.expect(page.locator("ol.draft li")).to_have_count(3)
    page.click("#ask")
    adopt = page.locator("#adopt")
    ui.expect(adopt).to_be_enabled()
    assert adopt.inner_text() == "Use this plan as S"
    ui.show_tab("types")
    ui.edit("robot_types.van.speed", 9)
    ui.expect(adopt).to_be_disabled()  # computed for an earlier D
    page.click("#undo")
    ui.expect(adopt).to_be_enabled()
    adopt.click()
    ui.expect(page.locator("#s-side")).to_contain_text("adopted")
    page.reload()
    page.wait_for_selector("#map-s svg .task")
    ui.expect(page.locator("#s-side")).to_contain_text("itags (S′ of answer 1 adopted)")
    assert re.search(r"makespan 3\.1 min", page.inner_text("#makespan"))
    assert ui.errors == []
    page.close()
