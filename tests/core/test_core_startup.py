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


def test_options_and_planning_load_what_they_use() -> None:
    assert "pydantic" in loaded("plugins", "--options")  # the options models
    assert {"pydantic", "numpy"} <= loaded("plan", "sar-1")


def test_the_quick_scenario_listing_agrees_with_the_loaded_scenarios() -> None:
    from cemrs_core.catalog import builtin_names, summary
    from cemrs_core.loader import load_scenario

    for name in builtin_names():
        domain, listed = load_scenario(name), summary(name)
        assert (listed.title, listed.robots, listed.tasks) == (domain.name, len(domain.robots), len(domain.tasks))
