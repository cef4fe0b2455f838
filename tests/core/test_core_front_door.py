"""One front door: plugins import the core only through ``cemrs_core.plugin``."""

from __future__ import annotations

import ast
import pkgutil
import subprocess
import sys
import tomllib
from pathlib import Path

from conftest import ROOT

import cemrs_core
import cemrs_core.plugin as front

BUILTIN_PLUGINS = ["itags", "cemrs", "cmaoe", "templates_en", "operators", "study", "console", "exact"]


def _contract(name_start: str) -> dict:
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]
    return next(c for c in config["contracts"] if c["name"].startswith(name_start))


def test_the_contract_forbids_every_core_module_but_the_front_door():
    core = {f"cemrs_core.{m.name}" for m in pkgutil.iter_modules(cemrs_core.__path__)}
    forbidden = set(_contract("Plugins import the core only")["forbidden_modules"])
    assert core - forbidden == {"cemrs_core.plugin"}, "a new core module must be added to the contract"


def test_builtin_plugins_import_the_core_only_through_the_front_door():
    for plugin in BUILTIN_PLUGINS:
        for path in (ROOT / "plugins" / plugin).rglob("*.py"):
            for node in ast.walk(ast.parse(path.read_text())):
                names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                         else [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
                for name in names:
                    if name.startswith("cemrs_core"):
                        assert name == "cemrs_core.plugin", \
                            f"{path.relative_to(ROOT)}:{node.lineno} imports {name}"


def test_every_name_of_the_front_door_resolves():
    missing = [n for n in front.__all__ if not hasattr(front, n)]
    assert missing == []
    assert front.hookimpl.project_name == "cemrs"


def test_the_old_top_level_names_still_resolve_to_the_same_objects():
    from cemrs_core.plugin import PlannerSpec, Solution, hookimpl

    assert (PlannerSpec, Solution) == (front.PlannerSpec, front.Solution) and hookimpl is front.hookimpl


def test_import_linter_contracts_are_kept():
    result = subprocess.run([str(Path(sys.executable).parent / "lint-imports")], capture_output=True, text=True,
                            cwd=ROOT, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "broken" not in result.stdout.lower().replace("0 broken", "")
