"""Two doors: providers import the core through ``cemrs_core.plugin``, applications through it
and ``cemrs_core.app``; the import-linter contracts hold every core sub-package to its layer."""

from __future__ import annotations

import ast
import importlib
import pkgutil
import subprocess
import sys
import tomllib
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest
from conftest import ROOT

import cemrs_core
import cemrs_core.app as app_door
import cemrs_core.plugin as plugin_door

# the folder under plugins/ of each built-in plugin (its package is cemrs_<folder>)
PROVIDERS = ["itags", "explain", "cmaoe", "templates_en", "operators", "exact"]
APPLICATIONS = ["study", "console", "scaffold", "bench"]
DOORS = {"cemrs_core.plugin": plugin_door, "cemrs_core.app": app_door}


def packages(folders: list[str]) -> set[str]:
    return {f"cemrs_{folder}" for folder in folders}


def contract(name_start: str) -> dict[str, Any]:
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]
    found = [c for c in config["contracts"] if c["name"].startswith(name_start)]
    assert len(found) == 1, f"no single contract named {name_start!r}..."
    return found[0]


def where(door: ModuleType) -> dict[str, str]:
    """Each name of the door's ``if TYPE_CHECKING:`` block and the module it comes from."""
    tree = ast.parse(Path(door.__file__ or "").read_text())
    block = next(n for n in tree.body if isinstance(n, ast.If) and getattr(n.test, "id", "") == "TYPE_CHECKING")
    return {a.asname or a.name: node.module or "" for node in block.body if isinstance(node, ast.ImportFrom)
            for a in node.names}


def sub_modules(package: ModuleType) -> set[str]:
    return {f"{package.__name__}.{m.name}" for m in pkgutil.iter_modules(package.__path__)}


@pytest.mark.parametrize("name", DOORS)
def test_every_name_of_a_door_resolves_to_the_object_its_module_defines(name: str) -> None:
    door = DOORS[name]
    listed = where(door)
    assert set(listed) <= set(door.__all__) and sorted(dir(door)) == sorted(door.__all__)
    for export in door.__all__:
        module = listed.get(export)
        obj = getattr(door, export)
        if module is not None:
            assert obj is getattr(importlib.import_module(module), export), f"{name}.{export}"


def test_hookimpl_is_the_cemrs_marker() -> None:
    assert plugin_door.hookimpl.project_name == "cemrs"


HOOK_MODULE = """
import sys
from cemrs_core.plugin import PlannerSpec, SubcommandSpec, hookimpl

@hookimpl
def cemrs_planners():
    return [PlannerSpec(name="Greedy", description="one robot per task", factory=lambda options, seed: None)]

assert cemrs_planners()[0].name == "greedy"
print("\\n".join(sorted(sys.modules)))
"""


def test_a_hook_module_importing_hookimpl_and_descriptors_loads_no_model() -> None:
    out = subprocess.run([sys.executable, "-c", HOOK_MODULE], capture_output=True, text=True, check=True,
                         cwd=ROOT, timeout=60)
    loaded = set(out.stdout.split())
    assert "cemrs_core.plugin.descriptors" in loaded
    heavy = sorted(m for m in loaded if m.split(".")[0] in ("pydantic", "numpy", "jinja2", "click", "yaml")
                   or m.startswith(("cemrs_core.model", "cemrs_core.app", "cemrs_core.kit", "cemrs_core.space")))
    assert heavy == []


@pytest.mark.parametrize(("door", "other"), [
    (plugin_door, ["Plugins", "Pipeline", "diagnose", "run_operator", "plan_json", "global_options", "Truth"]),
    (app_door, ["hookimpl", "PlannerSpec", "Domain", "Solution", "Question", "load_scenario", "CemrsError"]),
])
def test_a_name_of_the_other_door_is_not_exported_by_this_one(door: ModuleType, other: list[str]) -> None:
    for name in other:
        assert name not in door.__all__
        with pytest.raises(AttributeError, match=f"module '{door.__name__}' has no attribute '{name}'"):
            getattr(door, name)


def test_no_name_is_exported_by_both_doors() -> None:
    assert sorted(set(plugin_door.__all__) & set(app_door.__all__)) == []


def test_the_layers_contract_places_every_core_sub_package() -> None:
    layers = contract("The core's sub-packages are layers")
    assert layers["type"] == "layers" and layers["containers"] == ["cemrs_core"] and layers["exhaustive"]
    placed = {name.strip() for layer in layers["layers"] for name in layer.split("|")}
    assert {f"cemrs_core.{p}" for p in placed} == sub_modules(cemrs_core)


def test_the_doors_contract_forbids_every_module_behind_the_two_doors() -> None:
    doors = contract("Plugins enter the core by its two doors")
    # every other sub-package whole, and whatever stands behind a door ("door.*": its modules and their own)
    behind = (sub_modules(cemrs_core) - set(DOORS)) | {f"{door}.*" for door in DOORS}
    assert set(doors["forbidden_modules"]) == behind
    assert set(doors["source_modules"]) == packages(PROVIDERS + APPLICATIONS)


def test_the_contracts_name_every_plugin_and_providers_keep_off_the_applications_door() -> None:
    providers = contract("Providers enter by theirs alone")
    assert set(providers["source_modules"]) == packages(PROVIDERS)
    assert providers["forbidden_modules"] == ["cemrs_core.app"]
    assert set(contract("No plugin imports another")["modules"]) == packages(PROVIDERS + APPLICATIONS)
    assert set(contract("The core imports no plugin")["forbidden_modules"]) == packages(PROVIDERS + APPLICATIONS)


def imports_of_the_core(folder: str) -> list[tuple[str, str]]:
    """(file:line, module) for every import of cemrs_core in a plugin's folder."""
    files = sorted((ROOT / "plugins" / folder).rglob("*.py"))
    assert files, f"plugins/{folder} holds no Python file"
    found = []
    for path in files:
        for node in ast.walk(ast.parse(path.read_text())):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                     else [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            found += [(f"{path.relative_to(ROOT)}:{node.lineno}", n) for n in names if n.startswith("cemrs_core")]
    return found


def test_every_plugin_folder_is_a_provider_or_an_application() -> None:
    folders = {p.name for p in (ROOT / "plugins").iterdir() if (p / "pyproject.toml").is_file()}
    assert folders == set(PROVIDERS + APPLICATIONS)


@pytest.mark.parametrize("folder", PROVIDERS + APPLICATIONS)
def test_a_builtin_plugin_imports_the_core_only_through_its_doors(folder: str) -> None:
    allowed = {"cemrs_core.plugin"} if folder in PROVIDERS else set(DOORS)
    wrong = [f"{at} imports {module}" for at, module in imports_of_the_core(folder) if module not in allowed]
    assert wrong == []


def test_import_linter_contracts_are_kept() -> None:
    result = subprocess.run([str(Path(sys.executable).parent / "lint-imports")], capture_output=True, text=True,
                            cwd=ROOT, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "broken" not in result.stdout.lower().replace("0 broken", "")
