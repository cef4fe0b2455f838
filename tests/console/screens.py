"""Driving the console page as an operator does, and the documentation's screenshots.

The browser tests use ``ConsolePage``. ``python tests/console/screens.py docs/images`` starts a
real server (sar-1, and a study scenario written by ``cemrs corrupt``) and takes the
screenshots that docs/console.md shows: the console after a foil at 800, 1280 and 1920 px wide,
and its parts at 1280x800. ``python tests/console/screens.py OUT --url URL --prefix NAME-``
takes only the three widths from a server already running at URL (an older checkout's, say),
so that two versions can be compared picture by picture.
"""

from __future__ import annotations

import io
import sys
import tempfile
from pathlib import Path
from typing import Any

from PIL import Image, ImageStat

VIEWPORT = {"width": 1280, "height": 800}
# The windows an operator uses: a narrow one (the page scrolls), a laptop's, a full HD screen.
WIDTHS = {800: 800, 1280: 800, 1920: 1080}
SAR_1_FOIL = [("D1", "dumptruck1"), ("D1", "ambulance1"), ("D1", "firetruck1")]


def spread(png: bytes) -> tuple[int, float]:
    """How much an image varies: its number of distinct colours and the deviation of its grey."""
    with Image.open(io.BytesIO(png)) as im:
        rgb = im.convert("RGB")
        colours = len(rgb.getcolors(maxcolors=1 << 20) or [])
        deviation = ImageStat.Stat(rgb.convert("L")).stddev[0]
    return colours, deviation


def not_blank(png: bytes) -> bool:
    """Drawn, not one flat colour: many colours and a real spread of brightness."""
    colours, deviation = spread(png)
    return colours >= 8 and deviation >= 8.0


class ConsolePage:
    def __init__(self, page: Any, base: str) -> None:
        from playwright.sync_api import expect

        self.page = page
        self.base = base
        self.expect = expect
        self.errors: list[str] = []
        page.on("pageerror", lambda e: self.errors.append(str(e)))
        # a 4xx the page handles (a save to confirm) is logged by the browser, and is no script error
        page.on("console", lambda m: self.errors.append(m.text)
                if m.type == "error" and not m.text.startswith("Failed to load resource") else None)

    def open(self, fragment: str = "") -> None:
        self.page.goto(f"{self.base}/{fragment}")
        self.page.wait_for_selector("#map-s svg .task", timeout=30_000)

    def ready_for_foils(self) -> None:
        self.page.wait_for_selector("#builder table.matrix button.cell", timeout=30_000)

    def cell(self, task: str, robot: str) -> Any:
        return self.page.locator(f'button.cell[data-task="{task}"][data-robot="{robot}"]')

    def ask_by_clicking(self, cells: list[tuple[str, str]]) -> str:
        self.ready_for_foils()
        for task, robot in cells:
            self.cell(task, robot).click()
        self.page.click("#ask")
        self.page.wait_for_selector("#explanation", timeout=30_000)
        return str(self.page.inner_text("#explanation"))

    def edit(self, entry: str, value: float) -> None:
        self.page.click(f'button.edit[data-entry="{entry}"]')
        field = self.page.locator(f'input.editor[data-entry="{entry}"]')
        field.fill(str(value))
        field.press("Enter")
        self.expect(self.page.locator("#stale")).to_be_visible()

    def value(self, entry: str) -> str:
        return str(self.page.inner_text(f'button.edit[data-entry="{entry}"]'))

    def show_tab(self, name: str) -> None:
        self.page.click(f"#tab-{name}")


def width_screenshots(browser: Any, url: str, out: Path, prefix: str = "console-",
                      widths: dict[int, int] = WIDTHS, whole: bool = True) -> list[Path]:
    """The console on sar-1 after the foil of docs/console.md, as a window of each width (and
    height) shows it: PREFIX800.png, ...; with ``whole``, below 1100 px also the whole page
    (PREFIX800-page.png), which scrolls there."""
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for width, height in widths.items():
        page = browser.new_page(viewport={"width": width, "height": height})
        ui = ConsolePage(page, url.rstrip("/"))
        ui.open(f"#s={new_session(page, ui.base, 'sar-1')}")
        ui.ask_by_clicking(SAR_1_FOIL)
        page.mouse.move(0, 0)
        page.wait_for_timeout(300)  # the maps redrawn to their width, the transitions over
        written.append(out / f"{prefix}{width}.png")
        page.screenshot(path=str(written[-1]))
        if whole and width < 1100:
            written.append(out / f"{prefix}{width}-page.png")
            page.screenshot(path=str(written[-1]), full_page=True)
        page.close()
    return written


def docs_screenshots(out: Path) -> list[Path]:
    """The screenshots of docs/console.md, from a real server on loopback."""
    sys.path.insert(0, str(Path(__file__).parent))
    from console_support import CHROMIUM, CHROMIUM_ARGS, config, corrupt, plugins
    from playwright.sync_api import sync_playwright

    from cemrs_console.app import create_app
    from cemrs_console.server import Background
    from cemrs_core.plugin import load_scenario, save_scenario

    out.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as p:
        folder = Path(tmp)
        corrupt(folder, "study-2.yaml", base="sar-2", errors=(3, 1, 1), seed=7)
        app = create_app(config(folder, "sar-1"), plugins(), warm=True)
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        with Background(app) as server:
            page = browser.new_page(viewport=VIEWPORT)
            ui = ConsolePage(page, server.url)
            ui.open()

            def shot(name: str, selector: str | None = None) -> None:
                path = out / name
                (page.locator(selector).screenshot(path=str(path)) if selector else page.screenshot(path=str(path)))
                written.append(path)

            shot("console-start.png")
            ui.ask_by_clicking(SAR_1_FOIL)
            page.mouse.move(0, 0)
            shot("console-answer.png")
            shot("console-map.png", "#map-s")
            shot("console-gantt.png", "#gantt-s")
            page.hover('#map-s .task[data-task="D1"] circle')
            shot("console-tooltip.png", "#system")
            page.mouse.move(0, 0)
            ui.show_tab("types")
            ui.edit("robot_types.ambulance.speed", 4)
            shot("console-repair.png")
            save_scenario(load_scenario("sar-1").with_speed("ambulance", 2), folder / "slow.yaml")
            page.goto(server.url + "/#s=" + new_session(page, server.url, str(folder / "slow.yaml")))
            ui.ready_for_foils()
            ui.cell("B1", "ambulance1").click()
            ui.cell("B1", "firetruck2").click()
            page.click("#diagnose")
            ui.expect(page.locator("#diagnosis li").first).to_be_visible(timeout=180_000)
            page.locator("#diagnosis").scroll_into_view_if_needed()
            shot("console-diagnose.png")
            study = server.url + "/#s=" + new_session(page, server.url, str(folder / "study-2.yaml"))
            page.goto(study)
            page.wait_for_selector("#assess-yes", timeout=30_000)
            shot("console-study.png")
            page.close()
            # 1280x800 is console-answer.png
            written += width_screenshots(browser, server.url, out, widths={800: 800, 1920: 1080}, whole=False)
        browser.close()
    return written


def new_session(page: Any, base: str, scenario: str) -> str:
    response = page.request.post(f"{base}/api/sessions", data={"scenario": scenario, "label": "P01"})
    assert response.ok, response.text()
    return str(response.json()["id"])


def main(argv: list[str]) -> None:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[1] if __doc__ else None)
    parser.add_argument("out", nargs="?", default="docs/images", type=Path, help="folder of the PNG files")
    parser.add_argument("--url", help="a console already running: only the three widths, from it")
    parser.add_argument("--prefix", default="console-", help="name of the width shots before the width")
    args = parser.parse_args(argv)
    if args.url is None:
        paths = docs_screenshots(args.out)
    else:
        sys.path.insert(0, str(Path(__file__).parent))
        from console_support import chromium

        with chromium() as browser:
            paths = width_screenshots(browser, args.url, args.out, args.prefix)
    for path in paths:
        print(path)


if __name__ == "__main__":
    main(sys.argv[1:])
