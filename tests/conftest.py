"""Shared fixtures: a minimal valid scenario, and a way to install a plugin distribution."""

from __future__ import annotations

import copy
import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parents[1]
CEMRS = [sys.executable, "-m", "cemrs_core.cli"]

TINY: dict[str, Any] = {
    "format": 1,
    "name": "tiny",
    "traits": ["capacity", "arm"],
    "map": {"bounds": [0, 0, 100, 100], "obstacles": [{"rect": [40, 40, 20, 20]}]},
    "robot_types": {
        "truck": {"speed": 2, "traits": {"capacity": 10}},
        "arm": {"speed": 4, "traits": {"arm": 1}},
    },
    "robots": [
        {"name": "truck1", "type": "truck", "start": [5, 5]},
        {"name": "arm1", "type": "arm", "start": [5, 10]},
    ],
    "tasks": [
        {"name": "A", "kind": "lift", "origin": [20, 20], "destination": [80, 20], "duration": 10,
         "requires": {"capacity": 5}},
        {"name": "B", "kind": "fix", "origin": [80, 80], "duration": 5, "requires": {"arm": 1}},
    ],
    "precedence": [["A", "B"]],
}


# One lift that a slow crane covers alone and two fast vans together, much quicker: with WEAK
# (coverage-only, first-goal ITAGS) the planner takes the crane, so the vans' foil beats S
# whatever default ITAGS does on the scenarios.
CRANE: dict[str, Any] = {
    "name": "crane", "traits": ["capacity"], "map": {"bounds": [0, 0, 1000, 1000]},
    "robot_types": {"crane": {"speed": 1, "traits": {"capacity": 10}},
                    "van": {"speed": 10, "traits": {"capacity": 5}}},
    "robots": [{"name": "crane1", "type": "crane", "start": [0, 0]},
               {"name": "van1", "type": "van", "start": [10, 0]},
               {"name": "van2", "type": "van", "start": [20, 0]}],
    "tasks": [{"name": "L1", "origin": [500, 500], "destination": [900, 900], "duration": 60,
               "requires": {"capacity": 10}}],
}
WEAK = {"w_apr": "1", "w_nsq": "0", "goal_nodes": "0", "improve_seconds": "0"}
BETTER = ["crane1 -/-> L1", "van1 -> L1", "van2 -> L1"]  # the foil WEAK's plan of CRANE is worse than

VERIFIED = "cemrs,cmaoe"  # the built-in explainers declare every number they state


@pytest.fixture(scope="session", autouse=True)
def verify_every_explanation():
    """Every explanation the built-in explainers give in the tests is verified
    (``cemrs_core.app.verify``); one that does not is an error naming the first mismatch.
    Set in the environment, so the command-line runs of the tests are verified too."""
    before = os.environ.get("CEMRS_VERIFY")
    os.environ["CEMRS_VERIFY"] = VERIFIED
    yield
    if before is None:
        del os.environ["CEMRS_VERIFY"]
    else:
        os.environ["CEMRS_VERIFY"] = before


@pytest.fixture
def tiny() -> dict[str, Any]:
    return copy.deepcopy(TINY)


def run_cli(*args: str, env: dict[str, str] | None = None, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """Run ``cemrs`` as a user would, in a fresh process."""
    full_env = {**os.environ, **(env or {})}
    return subprocess.run([*CEMRS, *args], capture_output=True, text=True, env=full_env, cwd=cwd, timeout=600)


@pytest.fixture
def cli():
    return run_cli


def install_dist(site: Path, dist: str, modules: dict[str, str], entry_points: dict[str, str],
                 version: str = "0.1") -> Path:
    """Write a real installed distribution (modules + .dist-info with entry points) into
    ``site``; put ``site`` on PYTHONPATH (or sys.path) for importlib.metadata to find it."""
    site.mkdir(parents=True, exist_ok=True)
    for name, source in modules.items():
        target = site / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(textwrap.dedent(source))
    info = site / f"{dist.replace('-', '_')}-{version}.dist-info"
    info.mkdir(exist_ok=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: {version}\n")
    lines = "\n".join(f"{k} = {v}" for k, v in entry_points.items())
    (info / "entry_points.txt").write_text(f"[cemrs]\n{lines}\n")
    return site


@pytest.fixture
def plugin_site(tmp_path: Path):
    """Install throw-away plugin distributions; returns (install, env for the CLI)."""
    site = tmp_path / "site"

    def install(dist: str, modules: dict[str, str], entry_points: dict[str, str],
                version: str = "0.1") -> dict[str, str]:
        install_dist(site, dist, modules, entry_points, version)
        return {"PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")])}

    return install


class SlowPlanner:
    """``inner``, whose completions after the first ``quick`` ones sleep ``delay`` seconds
    and then meet the caller's deadline in their path search, as a huge map's would (for
    the explainers' time-limit tests)."""

    def __init__(self, inner: Any, quick: int, delay: float) -> None:
        self.inner, self.quick, self.delay, self.calls = inner, quick, delay, 0

    def plan(self, domain: Any) -> Any:
        return self.inner.plan(domain)

    def complete(self, domain: Any, allocation: Any, orders: Any = None) -> Any:
        from cemrs_core.kit.deadline import check_deadline

        self.calls += 1
        if self.calls > self.quick:
            time.sleep(self.delay)
            check_deadline()  # PathsTimeout: the explainer's deadline reached into the planner
        return self.inner.complete(domain, allocation, orders)
