"""The console's layout and maps as an operator sees them, in a real browser: map labels that
never overlap (sar-1 .. sar-6, both maps), drop-offs labelled, a legend, the map at least half
its panel and growing with the window, a route picked out on hover, S′'s differences from S
drawn, S beside S′ when wide and one above the other when narrow, nothing clipped at 800 px."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest
from console_support import Live, fixture_browser, fixture_live
from screens import ConsolePage, new_session

FIXTURES = (fixture_browser, fixture_live)  # imported for pytest, which knows them as browser and live

WIDTHS = (800, 1280, 1920)
SAR_1_FOIL = [("D1", "dumptruck1"), ("D1", "ambulance1"), ("D1", "firetruck1")]

# Every label's box, and every marker's, on each map (screen pixels).
BOXES = """() => {
  const box = (n) => { const r = n.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; };
  const out = {};
  for (const id of ["map-s", "map-f"]) {
    const svg = document.querySelector(`#${id} svg.map-svg`);
    out[id] = {
      svg: box(svg),
      labels: [...svg.querySelectorAll("text.label")].map((n) => ({ text: n.textContent, box: box(n) })),
      robots: [...svg.querySelectorAll(".robot .start")]
        .map((n) => ({ name: n.closest(".robot").dataset.robot, box: box(n) })),
      markers: [...svg.querySelectorAll(".origin, .destination, .start")].map((n) => box(n)),
    };
  }
  return out;
}"""

# Elements of the header and the panels that lie outside the window or outside the box that
# clips them (an ancestor whose overflow is not visible), horizontally.
CLIPPED = """() => {
  const width = document.documentElement.clientWidth;
  const clipper = (n) => {
    for (let p = n.parentElement; p; p = p.parentElement) if (getComputedStyle(p).overflowX !== "visible") return p;
    return null;
  };
  const name = (n) => `${n.tagName.toLowerCase()}${n.id ? "#" + n.id : ""}.${[...n.classList].join(".")} ` +
    `"${(n.textContent || n.getAttribute("aria-label") || "").trim().slice(0, 30)}"`;
  const bad = [];
  for (const n of document.querySelectorAll("header.bar *, .panels *")) {
    if ((n.closest("svg") && n.tagName.toLowerCase() !== "svg") || n.closest(".sr-only")) continue;
    const r = n.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) continue; // not drawn
    if (getComputedStyle(n).visibility === "hidden") continue;
    if (r.left < -0.5 || r.right > width + 0.5) { bad.push(`${name(n)} outside the window`); continue; }
    const c = clipper(n);
    if (!c) continue;
    const cr = c.getBoundingClientRect();
    const left = cr.left + c.clientLeft;
    if (r.left < left - 0.5 || r.right > left + c.clientWidth + 0.5) bad.push(`${name(n)} clipped by ${name(c)}`);
  }
  return bad;
}"""


@pytest.fixture(name="open_page")
def fixture_open_page(browser: Any, live: Live) -> Iterator[Any]:
    """open_page(width, scenario): a fresh tab of that width on a session of its own."""
    pages: list[ConsolePage] = []

    def open_page(width: int, scenario: str = "sar-1", height: int = 800) -> ConsolePage:
        page = browser.new_page(viewport={"width": width, "height": height})
        ui = ConsolePage(page, live.url)
        ui.open(f"#s={new_session(page, live.url, scenario)}")
        ui.ready_for_foils()
        pages.append(ui)
        return ui

    yield open_page
    for ui in pages:
        assert ui.errors == [], ui.errors  # no script error on the way
        ui.page.close()


def some_foil(ui: ConsolePage) -> list[tuple[str, str]]:
    """The first robot put on a task it does not do in S: a question for any scenario."""
    cell = ui.page.locator("#builder button.cell.none").first
    return [(str(cell.get_attribute("data-task")), str(cell.get_attribute("data-robot")))]


def overlap(a: list[float], b: list[float]) -> float:
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    return w * h if w > 0 and h > 0 else 0.0


def box(ui: ConsolePage, selector: str) -> dict[str, float]:
    b = ui.page.locator(selector).bounding_box()
    assert b is not None, f"{selector} is not drawn"
    return dict(b)


@pytest.mark.parametrize("scenario", [f"sar-{i}" for i in range(1, 7)])
def test_no_map_label_covers_another_or_a_marker(open_page: Any, scenario: str) -> None:
    for width in (1280, 800):
        ui = open_page(width, scenario)
        ui.ask_by_clicking(SAR_1_FOIL if scenario == "sar-1" else some_foil(ui))
        ui.page.mouse.move(0, 0)
        for figure, drawn in ui.page.evaluate(BOXES).items():
            labels = drawn["labels"]
            for i, a in enumerate(labels):
                assert a["box"][3] - a["box"][1] >= 11, (figure, a)  # readable at every width
                x0, y0, x1, y1 = drawn["svg"]
                assert x0 <= a["box"][0] and a["box"][2] <= x1 and y0 <= a["box"][1] and a["box"][3] <= y1, (figure, a)
                for b in labels[i + 1:]:
                    assert overlap(a["box"], b["box"]) < 0.5, (scenario, width, figure, a["text"], b["text"])
                for robot in drawn["robots"]:
                    assert overlap(a["box"], robot["box"]) < 0.5, (scenario, width, figure, a["text"], robot["name"])
                for marker in drawn["markers"]:
                    assert overlap(a["box"], marker) < 0.5, (scenario, width, figure, a["text"], "covers a marker")
            assert len(labels) >= 7 + 4 + 2, (figure, [lab["text"] for lab in labels])  # tasks, robots, drop-offs
        ui.page.close()


def test_drop_offs_are_labelled_with_their_tasks_and_the_map_has_a_legend(open_page: Any) -> None:
    ui = open_page(1280)
    drops = ui.page.locator("#map-s .drop-off")
    assert drops.count() == 2  # sar-1: D1, D2 and D3 go to one place, H1 and H2 to another
    texts = sorted(drops.locator("text.label").all_text_contents())
    assert texts == ["D1, D2, D3 drop-off", "H1, H2 drop-off"]
    legend = ui.page.inner_text("#map-s .map-legend")
    for item in ("task", "drop-off", "robot start", "route", "obstacle", "leg new in S′", "leg of S that S′ drops"):
        assert item in legend, item


def test_the_map_is_over_half_its_panel_and_grows_with_the_window(open_page: Any) -> None:
    widths = {}
    for width in (1280, 1920):
        ui = open_page(width, height=1080 if width == 1920 else 800)
        inner = ui.page.evaluate("""() => { const p = document.querySelector("#system"); const st = getComputedStyle(p);
          return p.clientWidth - parseFloat(st.paddingLeft) - parseFloat(st.paddingRight); }""")
        for figure in ("#map-s", "#map-f"):
            assert box(ui, figure)["width"] >= inner / 2, (width, figure, box(ui, figure)["width"], inner)
        widths[width] = box(ui, "#map-s")["width"]
    assert widths[1920] > widths[1280] * 1.3


def test_s_beside_s_prime_when_wide_one_above_the_other_below_1100(open_page: Any) -> None:
    ui = open_page(1280)
    ui.ask_by_clicking(SAR_1_FOIL)
    system, sandbox = box(ui, "#system"), box(ui, "#sandbox")
    assert sandbox["x"] >= system["x"] + system["width"] and abs(sandbox["y"] - system["y"]) < 1
    for left, right in (("#map-s", "#map-f"), ("#gantt-s", "#gantt-f")):  # on the same rows
        assert abs(box(ui, left)["y"] - box(ui, right)["y"]) < 2, (left, right)
    # no empty band between a map's row and its Gantt chart: the taller part of each row ends
    # right above the chart, in both panels
    gap = """(panel) => {
      const p = document.querySelector(panel);
      const chart = p.querySelector(".gantt").getBoundingClientRect();
      const parts = [...p.querySelectorAll(".top > *, #builder > *")].map((n) => n.getBoundingClientRect())
        .filter((r) => r.height);
      return chart.top - Math.max(...parts.map((r) => r.bottom));
    }"""
    for panel in ("#system", "#sandbox"):
        assert ui.page.evaluate(gap, panel) < 40, panel
    narrow = open_page(1000)
    system, sandbox = box(narrow, "#system"), box(narrow, "#sandbox")
    assert sandbox["y"] >= system["y"] + system["height"] and abs(sandbox["x"] - system["x"]) < 1


@pytest.mark.parametrize("width", WIDTHS)
def test_nothing_is_clipped_and_the_page_never_scrolls_sideways(open_page: Any, width: int) -> None:
    ui = open_page(width, height=1080 if width == 1920 else 800)
    ui.ask_by_clicking(SAR_1_FOIL)
    page = ui.page
    for tab in ("tasks", "types", "edits"):
        ui.show_tab(tab)
        assert page.evaluate(CLIPPED) == [], (width, tab)
        assert page.evaluate("document.documentElement.scrollWidth") <= width
    # the question field and Ask in full view once scrolled to, covered by nothing
    for selector in ("#foil-text", "#ask"):
        page.locator(selector).scroll_into_view_if_needed()
        b = box(ui, selector)
        assert b["x"] >= 0 and b["x"] + b["width"] <= width
        hit = page.evaluate("([s, x, y]) => document.elementFromPoint(x, y) === document.querySelector(s)",
                            [selector, b["x"] + b["width"] / 2, b["y"] + b["height"] / 2])
        assert hit, f"{selector} is covered at {width} px"
    assert box(ui, "#foil-text")["width"] >= 120
    # every column of the foil matrix A′ in view, inside its own box
    wrap = box(ui, "#builder .matrix-wrap")
    heads = page.locator("#builder table.matrix thead th")
    assert heads.count() == 5
    for i in range(heads.count()):
        b = heads.nth(i).bounding_box()
        assert b is not None and wrap["x"] - 0.5 <= b["x"] and b["x"] + b["width"] <= wrap["x"] + wrap["width"] + 0.5


def test_pointing_at_a_robot_picks_out_its_route_on_both_maps(open_page: Any) -> None:
    ui = open_page(1280)
    ui.ask_by_clicking(SAR_1_FOIL)
    page = ui.page
    for target in ('#map-s .robot[data-robot="ambulance1"] polygon', '#s-side li[data-robot="ambulance1"]'):
        page.hover(target)
        for figure in ("#map-s", "#map-f"):
            mine = page.locator(f'{figure} .routes .route[data-robot="ambulance1"]')
            others = page.locator(f'{figure} .routes .route:not([data-robot="ambulance1"])')
            assert mine.count() >= 1 and others.count() >= 1
            ui.expect(mine.first).to_have_css("opacity", "1")
            ui.expect(others.first).to_have_css("opacity", "0.12")
        page.mouse.move(0, 0)
        ui.expect(page.locator("#map-s .routes .route").first).not_to_have_css("opacity", "0.12")


def test_the_map_of_s_prime_shows_what_differs_from_s(open_page: Any) -> None:
    ui = open_page(1280)
    ui.ask_by_clicking(SAR_1_FOIL)
    page = ui.page
    # S sends firetruck1 to D1; the foil sends dumptruck1 and ambulance1 instead
    assert page.locator('#map-f .route.new[data-robot="dumptruck1"][data-task="D1"]').count() == 1
    assert page.locator('#map-f .route.new[data-robot="ambulance1"][data-task="D1"]').count() == 1
    assert page.locator('#map-f .route.ghost[data-robot="firetruck1"][data-task="D1"]').count() == 1
    assert page.locator("#map-f .routes .route.same").count() >= 1  # what S′ keeps of S is drawn too, quieter
    # S is drawn as it is (its legend explains the marks of S′ too, the routes have none)
    assert page.locator("#map-s .routes .route.new, #map-s .routes .route.ghost").count() == 0
    assert page.locator("#map-s .routes .route").count() >= 4
