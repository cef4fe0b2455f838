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
    minutes = {x: f"{span[x] / 60:.1f}".replace(".", ",") for x in ("system", "foil")}
    text = b["text"]
    # the lead first, in German numbers; then the teams, traits by name and amount
    assert text.splitlines()[0] == (f"Ihr Plan braucht 8,1 min (20 %) länger als der des Systems: {minutes['foil']} "
                                    f"gegen {minutes['system']} min.")
    assert "D1 braucht capacity 1150, arm und forklift." in text.splitlines()
    assert "  Sie schicken dumptruck1 (dumptruck): capacity 5000 und forklift;" in text.splitlines()
    assert "  dumptruck1 ist fertig 19,1 -> 48,6 min" in text.splitlines()
    assert "Your plan" not in text and "Your plan" in a["text"] and "[" not in text
    # the same values of D are marked, so the console's chips are the same in either language
    assert {(x["entry"]) for x in b["segments"] if "entry" in x} == {x["entry"] for x in a["segments"] if "entry" in x}
    assert "".join(x["text"] for x in b["segments"]) == text and b["revealed"] == a["revealed"]


def test_templates_de_words_infeasibility_and_plain_text_output(de_env: dict[str, str]) -> None:
    result = run_cli("--templates", "de", "explain", "sar-1", "--foil", "D3: dumptruck1 => ambulance1", env=de_env)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[1] == "Ihr Plan ist nicht ausführbar:"
    assert lines[2] == ("  D3 braucht capacity 4200 und forklift, aber Ihr Team bringt nur capacity 2500 und "
                        "kein forklift:")
    assert ("Der nächste ausführbare Plan, der Ihre Fragen hält, fügt firetruck1 und firetruck2 an D3 hinzu "
            "(2 Änderungen an Ihrem Plan).") in lines


def test_templates_de_translates_cemrs_plan_and_cmaoe(de_env: dict[str, str]) -> None:
    plan = run_cli("--templates", "de", "plan", "sar-1", env=de_env)
    assert plan.returncode == 0, plan.stderr
    lines = plan.stdout.splitlines()
    header = next(x for x in lines if x.startswith("Aufgabe"))
    assert header.split() == ["Aufgabe", "Team", "Beginn", "Ende", "min"]
    rows = lines[lines.index(header) + 1:lines.index("(Zeiten in Minuten ab dem Start)")]
    assert len(rows) == 7 and {len(r) for r in rows} == {len(header)}  # aligned: every row as wide as the header
    assert "  firetruck1: C1 (0,91 km) -> D1 (1,97 km); fertig nach 34,8 min" in lines
    assert lines[-1] == "Gesamtdauer: 40,44 Minuten (2426,5 s)"
    cmaoe = run_cli("--templates", "de", "--explainer", "cmaoe", "explain", "sar-1", "--foil", "C1 < H1", env=de_env)
    assert cmaoe.returncode == 0, cmaoe.stderr
    assert cmaoe.stdout.splitlines()[1].startswith("Kein ausführbarer Plan beantwortet diese Frage; CMAoE hat nichts")
    paper = run_cli("--templates", "de", "--explainer-opt", "style=paper", "explain", "sar-1", "--foil", FOIL,
                    env=de_env)
    assert paper.returncode == 0, paper.stderr  # Table III's wording in German, the pack's paper/
    assert paper.stdout.splitlines()[1].startswith("Die Lösung des Nutzers braucht 20 % mehr Zeit: 40,44 Minuten")
    assert "Fähigkeiten (Vektoren: capacity, stretcher, arm, forklift):" in paper.stdout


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
