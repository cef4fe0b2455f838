"""Distributions: the core is light, each plugin is its own, and none warns when built."""

from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from conftest import ROOT

DISTS = {
    "cemrs": ROOT,
    "cemrs_core": ROOT / "cemrs_core",
    "cemrs_itags": ROOT / "plugins" / "itags",
    "cemrs_explain": ROOT / "plugins" / "explain",
    "cemrs_cmaoe": ROOT / "plugins" / "cmaoe",
    "cemrs_templates_en": ROOT / "plugins" / "templates_en",
    "cemrs_operators": ROOT / "plugins" / "operators",
    "cemrs_study": ROOT / "plugins" / "study",
    "cemrs_console": ROOT / "plugins" / "console",
    "cemrs_exact": ROOT / "plugins" / "exact",
    "cemrs_scaffold": ROOT / "plugins" / "scaffold",
    "cemrs_bench": ROOT / "plugins" / "bench",
    "cemrs_templates_de": ROOT / "docs" / "examples" / "templates_de",
}


def _requires(wheel: Path) -> list[str]:
    with zipfile.ZipFile(wheel) as z:
        meta = next(n for n in z.namelist() if n.endswith(".dist-info/METADATA"))
        lines = z.read(meta).decode().splitlines()
    return [ln.split(":", 1)[1].strip().split(";")[0] for ln in lines if ln.startswith("Requires-Dist:")]


@pytest.fixture(scope="module")
def wheels(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("wheels")
    # Build from copies, so that no build/ or egg-info folder is left in the repository.
    # The core's pyproject sits inside its package (its package root is the folder above).
    copies = []
    ignore = shutil.ignore_patterns("build", "*.egg-info", "__pycache__", ".venv", ".git", "site")
    for name, source in DISTS.items():
        if name == "cemrs":
            target = out / "src" / name
            target.mkdir(parents=True)
            for f in ("pyproject.toml", "README.md"):
                shutil.copy(source / f, target / f)
        else:
            target = out / "src" / name / source.name
            shutil.copytree(source, target, ignore=ignore)
        copies.append(target)
    result = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-w", str(out), *map(str, copies)],
        capture_output=True, text=True, timeout=600, cwd=out,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    noise = [ln for ln in (result.stdout + result.stderr).splitlines()
             if "warn" in ln.lower() and "Location 'file:" not in ln]  # the machine's pip index config
    assert noise == [], "\n".join(noise)
    return {w.name.split("-")[0]: w for w in out.glob("*.whl")}


def test_every_distribution_builds_without_a_warning(wheels: dict[str, Path]) -> None:
    assert set(wheels) == set(DISTS)


def test_the_core_is_light_and_the_planner_brings_ompl_and_ortools(wheels: dict[str, Path]) -> None:
    core = [r.lower() for r in _requires(wheels["cemrs_core"])]
    assert not any(r.startswith(("ompl", "ortools")) for r in core), core
    itags = " ".join(_requires(wheels["cemrs_itags"])).lower()
    assert "ompl" in itags and "ortools" in itags and "cemrs-core" in itags


def test_cemrs_gathers_the_core_and_every_builtin_plugin(wheels: dict[str, Path]) -> None:
    names = {r.split("=")[0].strip().lower() for r in _requires(wheels["cemrs"]) if "extra" not in r}
    assert {"cemrs-core", "cemrs-itags", "cemrs-explain", "cemrs-cmaoe", "cemrs-templates-en", "cemrs-scaffold",
            "cemrs-operators", "cemrs-study", "cemrs-console", "cemrs-exact", "cemrs-bench"} <= names
    with zipfile.ZipFile(wheels["cemrs_templates_en"]) as z:
        assert "cemrs_templates_en/templates/cemrs_explanation.j2" in z.namelist()
    with zipfile.ZipFile(wheels["cemrs_scaffold"]) as z:  # the skeletons ship with the command
        assert "cemrs_scaffold/templates/planner/pyproject.toml.jinja" in z.namelist()
