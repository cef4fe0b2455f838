"""Listing commands load no model, solver or plot library (issue 13: they answer in about 0.3 s).

The speed itself is measured by ``benchmarks/bench_startup.py``; this checks the reason it
holds, which a change of imports can break without any test of behaviour noticing.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

HEAVY = ("pydantic", "numpy", "jinja2", "ortools", "scipy", "pandas", "ompl", "networkx", "matplotlib",
         "fastapi", "uvicorn", "dask", "distributed", "copier", "PIL", "shapely")
PROBE = """
import contextlib, io, json, sys
from cemrs_core.cli.main import main
with contextlib.redirect_stdout(io.StringIO()):
    try:
        main(sys.argv[1:])
    except SystemExit:
        pass
print(json.dumps(sorted({m.split('.')[0] for m in sys.modules})))
"""


def loaded(*args: str) -> set[str]:
    out = subprocess.run([sys.executable, "-c", PROBE, *args], capture_output=True, text=True, check=True)
    return set(json.loads(out.stdout.splitlines()[-1]))


@pytest.mark.parametrize("args", [("--help",), ("scenarios",), ("plugins",), ("plan", "--help")])
def test_listing_commands_import_nothing_heavy(args: tuple[str, ...]) -> None:
    assert loaded(*args) & set(HEAVY) == set()


def test_scenarios_loads_no_plugin_and_help_loads_every_one() -> None:
    assert {m for m in loaded("scenarios") if m.startswith("cemrs")} == {"cemrs_core"}
    assert {"cemrs_itags", "cemrs_study", "cemrs_console"} <= loaded("--help")  # their commands are listed


def test_options_and_planning_load_what_they_use() -> None:
    assert "pydantic" in loaded("plugins", "--options")  # the options models
    planning = loaded("plan", "sar-1")
    assert {"pydantic", "numpy", "ortools"} <= planning
    assert "pandas" not in planning  # CP-SAT's pandas helpers are never called (kit/cpsat.py)


def test_the_quick_scenario_listing_agrees_with_the_loaded_scenarios() -> None:
    from cemrs_core.scenarios.catalog import builtin_names, summary
    from cemrs_core.scenarios.loader import load_scenario

    for name in builtin_names():
        domain, listed = load_scenario(name), summary(name)
        assert (listed.title, listed.robots, listed.tasks) == (domain.name, len(domain.robots), len(domain.tasks))


DEFERRED = """
import sys
from cemrs_core.base.lazy import deferred_module
with deferred_module("difflib", "SequenceMatcher"):
    import difflib
    Stand = difflib.SequenceMatcher  # what a module reads at import time, as cp_model reads pd.Index
print("during", type(difflib).__name__)
print("after", "difflib" in sys.modules)
print("isinstance before import", isinstance(1, Stand))
made = Stand(None, "ab", "ac")  # a call imports the real module
import difflib as real
print("real", type(made) is real.SequenceMatcher, isinstance(made, Stand), issubclass(real.SequenceMatcher, Stand))
print("attribute", difflib.Differ is real.Differ)
"""


def test_a_deferred_module_is_the_real_one_once_used() -> None:
    out = subprocess.run([sys.executable, "-c", DEFERRED], capture_output=True, text=True, check=True)
    assert out.stdout.splitlines() == ["during _Deferred", "after False", "isinstance before import False",
                                       "real True True True", "attribute True"]


EARLY = """
import sys
from cemrs_core.base.lazy import deferred_module
with deferred_module("difflib", "SequenceMatcher"):
    import difflib
    early = difflib.Differ  # a name it was not given: the real module is imported at once
    made = difflib.SequenceMatcher(None, "a", "b")
    inside = type(sys.modules["difflib"]).__name__
print(early.__module__, type(made).__module__, inside, sys.modules["difflib"] is not None)
"""


def test_a_deferred_module_used_inside_its_block_is_the_real_one_at_once() -> None:
    out = subprocess.run([sys.executable, "-c", EARLY], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["difflib", "difflib", "module", "True"]


def test_cp_sat_pandas_helpers_still_work_after_the_deferred_import() -> None:
    code = """
from cemrs_core.plugin import cp_model
import pandas as pd
model = cp_model.CpModel()
xs = model.new_int_var_series("x", pd.Index(range(3)), 0, 5)
model.maximize(sum(xs))
solver = cp_model.CpSolver()
print(type(xs).__name__, solver.solve(model) == cp_model.OPTIMAL, list(solver.values(xs)))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["Series", "True", "[5,", "5,", "5]"]


CORE_WITHOUT_CPSAT = """
import importlib, json, pkgutil, sys
import cemrs_core
names = sorted(m.name for m in pkgutil.walk_packages(cemrs_core.__path__, "cemrs_core.")
               if m.name != "cemrs_core.kit.cpsat" and not m.name.endswith(".__main__"))
for name in names:
    importlib.import_module(name)
print(json.dumps([len(names), "ortools" in sys.modules]))
import cemrs_core.plugin as door
door.routes_of  # the door's CP-SAT names load OR-tools on first use, for the planners that declare it
print(json.dumps("ortools" in sys.modules))
"""


def test_only_the_cp_sat_kit_needs_ortools_which_cemrs_core_does_not_declare() -> None:
    out = subprocess.run([sys.executable, "-c", CORE_WITHOUT_CPSAT], capture_output=True, text=True, check=True)
    count, loaded_ortools = json.loads(out.stdout.splitlines()[-2])
    assert count > 50 and loaded_ortools is False  # every other module of the core, imported
    assert json.loads(out.stdout.splitlines()[-1]) is True
