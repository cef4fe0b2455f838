"""The server's shared parts: plugins, warm engines, the database and the open sessions."""

from __future__ import annotations

import threading
from typing import Any

from cemrs_console.config import Choices, ConsoleConfig
from cemrs_console.engines import Engines
from cemrs_console.errors import ConsoleError, NotFound, one_line
from cemrs_console.scenarios import Scenarios, restore
from cemrs_console.store import Store
from cemrs_console.views import state
from cemrs_console.workspace import Workspace
from cemrs_core.app import Plugins
from cemrs_core.plugin import CemrsError, parse_question

FALLBACK_SCENARIO = "sar-1"


class Console:
    def __init__(self, config: ConsoleConfig, plugins: Plugins | None = None, store: Store | None = None) -> None:
        self.config = config
        self.plugins = plugins if plugins is not None else Plugins.load()
        self.engines = Engines(self.plugins, config)
        self.store = store if store is not None else Store(config.db)
        self.scenarios = Scenarios(config, self.plugins)
        self._open: dict[str, Workspace] = {}
        self._lock = threading.Lock()

    @property
    def diagnose_available(self) -> bool:
        """The core's diagnosis (``cemrs diagnose``) behind the page's button."""
        return True

    # --- sessions ------------------------------------------------------------------
    def workspace(self, sid: str) -> Workspace:
        """An open session, reopened from its events when this process has not seen it yet."""
        with self._lock:
            ws = self._open.get(sid)
            if ws is not None:
                return ws
            row = self.store.session(sid)
            if row is None:
                raise NotFound(f"no session '{sid}'")
            domain, truth = restore(row.scenario, row.source, row.base_dir)
            ws = Workspace(row, domain, truth, self.store, self.engines)
            ws.replay(self.store.events(sid))
            self._open[sid] = ws
        if ws.system is None:  # created, but its first plan never finished
            ws.plan()
        return ws

    def create(self, scenario: str | None, label: str, resume: bool, **choices: Any) -> Workspace:
        ref = scenario or self.config.scenario or FALLBACK_SCENARIO
        try:
            loaded = self.scenarios.load(ref)
        except CemrsError as exc:
            raise ConsoleError(one_line(exc)) from None
        if resume:
            for s in self.store.sessions():
                if s["scenario"] == loaded.ref and not s["finished"]:
                    return self.workspace(s["id"])
        picked = self.config.defaults.updated(**choices)
        self.check_choices(picked)
        row = self.store.create(loaded.ref, label, loaded.source,
                                str(loaded.base_dir) if loaded.base_dir is not None else None,
                                picked.to_json(), loaded.truth is not None)
        ws = Workspace(row, loaded.domain, loaded.truth, self.store, self.engines)
        with self._lock:
            self._open[row.id] = ws
        ws.plan()
        return ws

    def check_choices(self, choices: Choices) -> None:
        try:
            self.engines.engine(choices)
        except CemrsError as exc:
            raise ConsoleError(one_line(exc)) from None

    def state(self, ws: Workspace) -> dict[str, Any]:
        return state(ws, str(self.scenarios.target(ws.row.scenario)), self.diagnose_available)

    # --- start-up ------------------------------------------------------------------
    def warm(self) -> None:
        """Plan the served scenario and answer one foil, so the first page's answer is as
        fast as the hundredth (imports, the scheduler's set-up, the path cache)."""
        ref = self.config.scenario or FALLBACK_SCENARIO
        try:
            loaded = self.scenarios.load(ref)
            choices = self.config.defaults
            system = self.engines.plan(choices, loaded.domain)
            if system.feasible:
                task = loaded.domain.tasks[0].name
                outside = [r.name for r in loaded.domain.robots if r.name not in system.allocation[task]]
                if outside:
                    foil = parse_question(f"{outside[0]} -> {task}", loaded.domain)
                    self.engines.explain(choices, loaded.domain, system, [foil])
        except CemrsError:
            pass  # a scenario or plugin that fails here fails again, with its message, on the page
