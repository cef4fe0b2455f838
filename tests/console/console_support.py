"""Helpers of the console tests: an app on a fresh database, a server on loopback, a browser.

(Not a conftest.py: tests elsewhere import ``conftest`` by name, so this folder must not
shadow it. Test modules import the fixtures they use from here.)
"""

from __future__ import annotations

import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import pytest
from conftest import CRANE

from cemrs_console.app import create_app
from cemrs_console.config import Choices, ConsoleConfig
from cemrs_console.server import Background
from cemrs_core.app import Plugins
from cemrs_core.cli.main import main
from cemrs_core.plugin import Domain, save_scenario

with warnings.catch_warnings():  # Starlette asks for httpx2; httpx is what FastAPI's TestClient documents
    warnings.filterwarnings("ignore", message="Using `httpx` with `starlette.testclient` is deprecated")
    from fastapi.testclient import TestClient

CHROMIUM = Path("/usr/bin/chromium")
# Debian's chromium, no browser download; these keep a headless run quiet and offline.
CHROMIUM_ARGS = ["--no-sandbox", "--headless=new", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]


@cache
def plugins() -> Plugins:
    """The installed plugins, loaded once for the whole run (as one server loads them)."""
    return Plugins.load()


def config(folder: Path, scenario: str | None = None, **defaults: Any) -> ConsoleConfig:
    return ConsoleConfig(db=folder / "console.db", scenario=scenario, folder=folder,
                         defaults=Choices().updated(**defaults))


def client(folder: Path, scenario: str | None = None, **defaults: Any) -> TestClient:
    return TestClient(create_app(config(folder, scenario, **defaults), plugins()))


def session(c: TestClient, scenario: str = "sar-1", **body: Any) -> dict[str, Any]:
    r = c.post("/api/sessions", json={"scenario": scenario, **body})
    assert r.status_code == 200, r.text
    data: dict[str, Any] = r.json()
    return data


def post(c: TestClient, sid: str, tail: str, body: dict[str, Any] | None = None, status: int = 200) -> dict[str, Any]:
    """POST to one of a session's endpoints; the answer's JSON, after checking its status."""
    r = c.post(f"/api/sessions/{sid}/{tail}", json=body or {})
    assert r.status_code == status, r.text
    data: dict[str, Any] = r.json()
    return data


def corrupt(folder: Path, name: str = "wrong.yaml", base: str = "sar-1", errors: tuple[int, int, int] = (1, 1, 1),
            seed: int = 3) -> Path:
    """A scenario with injected errors and its truth block, written by ``cemrs corrupt``."""
    out = folder / name
    args = ["corrupt", base, "--robot-errors", str(errors[0]), "--task-errors", str(errors[1]),
            "--speed-errors", str(errors[2]), "--seed", str(seed), "-o", str(out)]
    try:
        main(args)
    except SystemExit as exc:
        assert exc.code in (0, None), f"cemrs {' '.join(args)} exited {exc.code}"
    return out


def crane_scenario(folder: Path) -> Path:
    """crane.yaml: one lift that a slow crane covers alone and two fast vans together."""
    path = folder / "crane.yaml"
    save_scenario(Domain.model_validate(CRANE), path)
    return path


@dataclass(frozen=True)
class Live:
    url: str
    folder: Path  # the server's folder: its database, its scenarios, where sar-1 is saved


@contextmanager
def live_server(folder: Path) -> Iterator[Live]:
    """The console on a free loopback port, with sar-1 served, warm (test modules make it a
    module fixture: one server serves many operators, each test opening its own session)."""
    app = create_app(config(folder, "sar-1"), plugins(), warm=True)
    with Background(app) as server:
        yield Live(server.url, folder)


@contextmanager
def chromium() -> Iterator[Any]:
    from playwright.sync_api import sync_playwright

    assert CHROMIUM.exists(), "install Debian's chromium: apt-get install -y chromium (make test does)"
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        try:
            yield b
        finally:
            b.close()


# Module fixtures of the browser tests: a module imports them by these names (pytest knows them
# as ``live`` and ``browser``), so each test file has its server and browser, shared by its tests.
@pytest.fixture(scope="module", name="live")
def fixture_live(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Live]:
    with live_server(tmp_path_factory.mktemp("console")) as server:
        yield server


@pytest.fixture(scope="module", name="browser")
def fixture_browser() -> Iterator[Any]:
    with chromium() as b:
        yield b
