"""The console for someone on a keyboard or a screen reader, in a real browser: no serious or
critical axe-core violation on the page, the answer or the diagnosis; every value of D an edit
button named for what it is; the Gantt chart's bars reachable and read as a person says them;
the focus kept where the action was; messages beside what they report, in the flow, gone after
a few seconds and with their session; tooltips in the tables' names and units."""

from __future__ import annotations

import re
import time
from collections.abc import Iterator
from typing import Any

import pytest
from console_support import Live, fixture_browser, fixture_live
from screens import VIEWPORT, ConsolePage, new_session

FIXTURES = (fixture_browser, fixture_live)  # imported for pytest, which knows them as browser and live

SPEED = "robot_types.ambulance.speed"
FOIL = [("D1", "dumptruck1"), ("D1", "ambulance1"), ("D1", "firetruck1")]


@pytest.fixture
def ui(browser: Any, live: Live) -> Iterator[ConsolePage]:
    page = browser.new_page(viewport=VIEWPORT)
    console = ConsolePage(page, live.url)
    console.open(f"#s={new_session(page, live.url, 'sar-1')}")
    console.ready_for_foils()
    yield console
    assert console.errors == [], console.errors
    page.close()


def serious(page: Any) -> list[str]:
    """axe-core's violations of the serious or critical kind, one line each with where."""
    from axe_playwright_python.sync_playwright import Axe

    found = Axe().run(page).response["violations"]
    return [f"{v['impact']} {v['id']}: {v['help']} at {[n['target'] for n in v['nodes']][:4]}"
            for v in found if v["impact"] in ("serious", "critical")]


def test_axe_finds_nothing_serious_on_the_page_the_answer_or_the_diagnosis(ui: ConsolePage) -> None:
    page = ui.page
    assert page.viewport_size["width"] == 1280
    assert serious(page) == []
    ui.ask_by_clicking(FOIL)
    page.wait_for_selector("#explanation button.chip")
    assert serious(page) == []
    page.click("#diagnose")
    ui.expect(page.locator("#diagnosis li").first).to_be_visible(timeout=180_000)
    assert serious(page) == []


def test_each_value_of_d_is_edited_by_a_button_named_for_it(ui: ConsolePage) -> None:
    page = ui.page
    ui.expect(page.get_by_role("button", name="Edit D1 capacity requirement, 1150", exact=True)).to_have_count(1)
    ui.show_tab("types")
    ui.expect(page.get_by_role("button", name="Edit ambulance speed, 8 m/s", exact=True)).to_have_count(1)
    ui.expect(page.get_by_role("button", name="Edit ambulance stretcher, 1", exact=True)).to_have_count(1)
    names = page.evaluate("[...document.querySelectorAll('button.edit')].map(b => b.getAttribute('aria-label'))")
    assert len(set(names)) == len(names)  # no two alike
    assert not [n for n in names if re.search(r"\w\.\w", n)]  # no entry path read out
    page.locator(f'button.edit[data-entry="{SPEED}"]').click()
    ui.expect(page.get_by_role("spinbutton", name="New ambulance speed (m/s)")).to_be_focused()


def test_the_gantt_bars_are_reached_by_keyboard_and_read_as_robot_task_and_times(ui: ConsolePage) -> None:
    page = ui.page
    plan = page.request.get(f"{ui.base}/api/sessions/{page.url.split('#s=')[1]}/plan").json()["solution"]
    page.focus("#save")  # the header's last button: from there, along the page, S's map, then its chart
    for _ in range(80):
        page.keyboard.press("Tab")
        if page.evaluate("document.activeElement.matches('#gantt-s rect.bar')"):
            break
    else:
        pytest.fail("Tab never reaches a bar of the Gantt chart of S")
    first = page.evaluate("document.activeElement.getAttribute('aria-label')")
    assert re.fullmatch(r"\w+, (travel to |waits for )?\w+, \d+\.\d to \d+\.\d min", first), first
    page.keyboard.press("ArrowRight")
    second = page.evaluate("document.activeElement.getAttribute('aria-label')")
    assert second != first and page.evaluate("document.activeElement.matches('#gantt-s rect.bar')")
    ui.expect(page.locator("#tooltip")).to_contain_text(second)  # on focus as on hover
    d1 = plan["tasks"]["D1"]
    work = f"firetruck1, D1, {d1['start'] / 60:.1f} to {d1['finish'] / 60:.1f} min"
    ui.expect(page.locator(f'#gantt-s rect.bar.work[aria-label="{work}"]')).to_have_count(1)


def test_ctrl_enter_keeps_the_focus_where_the_question_was_typed(ui: ConsolePage) -> None:
    page = ui.page
    page.focus("#foil-text")
    page.keyboard.type("ambulance1 -> D1")
    page.keyboard.press("Enter")
    ui.expect(page.locator("ol.draft li code")).to_have_count(1)
    page.keyboard.press("Control+Enter")
    page.wait_for_selector("#explanation")
    ui.expect(page.locator("#history li")).to_have_count(1)
    ui.expect(page.locator("#foil-text")).to_be_focused()
    ui.cell("D2", "ambulance1").click()
    page.keyboard.press("Control+Enter")
    ui.expect(page.locator("#history li")).to_have_count(2)
    ui.expect(ui.cell("D2", "ambulance1")).to_be_focused()


def test_a_button_the_action_turns_off_hands_the_focus_to_its_neighbour(ui: ConsolePage) -> None:
    page = ui.page
    ui.show_tab("types")
    ui.edit(SPEED, 4)
    page.focus("#replan")
    page.keyboard.press("Enter")
    ui.expect(page.locator("#stale")).to_be_hidden()
    ui.expect(page.locator("#replan")).to_be_disabled()
    ui.expect(page.locator("#diagnose")).to_be_focused()  # not the top of the page
    page.focus("#undo")
    page.keyboard.press("Enter")  # back to D as loaded: nothing left to undo
    ui.expect(page.locator("#undo")).to_be_disabled()
    ui.expect(page.locator("#redo")).to_be_focused()


def overlaps(page: Any, selector: str) -> list[str]:
    """The visible elements of the panels whose box the message's box covers (its own row's aside)."""
    return list(page.evaluate("""(sel) => {
      const t = document.querySelector(sel).getBoundingClientRect();
      const mine = (e) => e.closest('.toast, .toast-row');
      return [...document.querySelectorAll('.panel td, .panel th, .panel p, .panel button, .panel h3')]
        .filter((e) => !mine(e) && !e.contains(document.querySelector(sel)) && e.getClientRects().length)
        .filter((e) => { const b = e.getBoundingClientRect();
          return b.width && b.height && b.left < t.right - 1 && t.left < b.right - 1
            && b.top < t.bottom - 1 && t.top < b.bottom - 1; })
        .map((e) => e.tagName + ' ' + e.textContent.trim().slice(0, 30));
    }""", selector))


def test_a_message_sits_beside_what_it_reports_covers_nothing_and_leaves(ui: ConsolePage, live: Live) -> None:
    page = ui.page
    ui.show_tab("types")
    ui.edit(SPEED, 5)
    toast = page.locator('#pane-types tr[data-type="ambulance"] + tr.toast-row .toast')
    ui.expect(toast).to_contain_text("ambulance speed set to 5 m/s")
    assert page.locator(".toast").count() == 1 and overlaps(page, ".toast") == []
    started = time.monotonic()
    ui.expect(page.locator(".toast")).to_have_count(0, timeout=10_000)  # gone by itself
    assert 2 < time.monotonic() - started < 9
    assert "ambulance speed set to 5 m/s" in page.inner_text("#message")  # a screen reader heard it
    # a refused value: the reason beside its field
    page.click('button.edit[data-entry="robot_types.firetruck.speed"]')
    field = page.locator('input.editor[data-entry="robot_types.firetruck.speed"]')
    field.fill("-3")
    field.press("Enter")
    refused = page.locator('#pane-types tr[data-type="firetruck"] + tr.toast-row .toast.error')
    ui.expect(refused).to_be_visible()
    assert "firetruck" in refused.inner_text() and overlaps(page, ".toast") == []
    ui.expect(refused).to_have_count(0, timeout=15_000)  # an error too, after a little longer
    ui.edit(SPEED, 6)
    ui.expect(page.locator(".toast")).to_have_count(1)
    page.goto(f"{live.url}/#s={new_session(page, live.url, 'sar-1')}")  # another session: not its message
    page.wait_for_selector("#map-s svg .task")
    ui.expect(page.locator("#stale")).to_be_hidden()
    assert page.locator(".toast").count() == 0 and page.inner_text("#message") == ""


def test_tooltips_speak_the_tables_names_and_units(ui: ConsolePage) -> None:
    page = ui.page
    page.hover('#map-s .task[data-task="H2"] circle')
    tip = page.locator("#tooltip")
    ui.expect(tip).to_be_visible()
    text = tip.inner_text()
    assert "rescue_human" not in text and not re.search(r"\(\s*\d+(\.\d+)?,\s*\d", text), text  # no raw coordinates
    row = page.locator('#pane-tasks tr[data-task="H2"] td.num')
    start, finish, duration = (row.nth(i).inner_text() for i in range(3))
    assert f"start {start} min, finish {finish} min, duration {duration} min" in text
    headers = page.locator("#pane-tasks thead th").all_inner_texts()
    assert [h.replace("\n", " ") for h in headers[:5]] == ["task", "coalition", "start (min)", "finish (min)",
                                                          "duration (min)"]  # every time column says min
