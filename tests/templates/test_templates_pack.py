"""The example pack in docs/ is a real distribution: installed, discovered, used by name."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT, run_cli

EXAMPLE = ROOT / "docs" / "examples" / "templates_de"
FOIL = "dumptruck1 -> D1"


@pytest.fixture(scope="module")
def de_env(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    """pip-install the example pack (from a copy, so the repo stays clean) into a folder."""
    work = tmp_path_factory.mktemp("de")
    source = work / "src"
    shutil.copytree(EXAMPLE, source, ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    site = work / "site"
    result = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-input", "--target", str(site),
         str(source)],
        capture_output=True, text=True, timeout=600,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    assert (site / "cemrs_templates_de" / "templates" / "cemrs_explanation.j2").is_file()
    return {"PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")])}


def test_the_installed_pack_is_discovered_through_its_entry_point(de_env: dict[str, str]) -> None:
    result = run_cli("plugins", "--format", "json", env=de_env)
    assert result.returncode == 0, result.stderr
    plugins = {p["name"]: p for p in json.loads(result.stdout)["plugins"]}
    de = plugins["templates_de"]
    assert de["distribution"] == "cemrs-templates-de" and de["version"] == "0.1.0" and de["error"] is None
    assert ("template pack", "de") in [(p["kind"], p["name"]) for p in de["provides"]]


def test_templates_de_words_the_same_factors_in_german(de_env: dict[str, str]) -> None:
    en = run_cli("explain", "sar-1", "--foil", FOIL, "--format", "json", "--no-timings", env=de_env)
    de = run_cli("--templates", "de", "explain", "sar-1", "--foil", FOIL, "--format", "json", "--no-timings",
                 env=de_env)
    assert en.returncode == 0 and de.returncode == 0, en.stderr + de.stderr
    a, b = json.loads(en.stdout), json.loads(de.stdout)
    assert a["factors"] == b["factors"] and a["foil_solution"] == b["foil_solution"]
    span = next(f for f in b["factors"] if f["kind"] == "makespan")
    minutes = f"{span['system'] / 60:.2f}".replace(".", ",")
    text = b["text"]
    assert text.startswith("Die Lösung des Nutzers braucht") and f"{minutes} Minuten ->" in text
    assert "Fähigkeiten (Vektoren: capacity, stretcher, arm, forklift):" in text
    assert "dumptruck([5000, 0, 0, 1])" in text and "D1([1150, 0, 1, 1]) bearbeiten" in text
    assert "User's solution" not in text and "User's solution" in a["text"]
    # the pack reorders: the schedule comes before the capabilities
    assert text.index("Fähigkeiten") > text.index("Die Lösung des Nutzers")


def test_templates_de_words_infeasibility_and_plain_text_output(de_env: dict[str, str]) -> None:
    result = run_cli("--templates", "de", "explain", "sar-1", "--foil", "D3: dumptruck1 => ambulance1", env=de_env)
    assert result.returncode == 0, result.stderr
    header = "Die Lösung des Nutzers ist nicht ausführbar (Vektoren: capacity, stretcher, arm, forklift):"
    assert header in result.stdout
    assert ("ambulance([2500, 1, 1, 0]) kann D3([4200, 0, 0, 1]) nicht bearbeiten: es fehlt capacity "
            "(nötig 4200, vorhanden 2500), forklift (nötig 1, vorhanden 0)") in result.stdout


def test_without_the_pack_installed_de_is_an_unknown_pack() -> None:
    result = run_cli("--templates", "de", "explain", "sar-1", "--foil", FOIL)
    assert result.returncode == 2
    assert "unknown template pack 'de'" in result.stderr and "en" in result.stderr


def test_the_example_is_documented(de_env: dict[str, str]) -> None:
    guide = (ROOT / "docs" / "template-packs.md").read_text()
    assert "docs/examples/templates_de" in guide or "examples/templates_de" in guide
    for name in sorted(p.name for p in (EXAMPLE / "cemrs_templates_de" / "templates").glob("*.j2")):
        assert name in guide, name
    assert Path(EXAMPLE / "pyproject.toml").read_text().count("[project.entry-points.cemrs]") == 1
