"""The documentation site builds strictly, its API page is generated, and the docs stand alone.

``mkdocs build --strict`` turns every warning into an error: a broken link or anchor, a
page missing from the nav, a docstring mkdocstrings cannot resolve.
"""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml
from conftest import ROOT, run_cli

ENV = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}  # Material's banner is not a warning of ours


def mkdocs_build(config: Path, site: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--config-file", str(config), "--site-dir", str(site)],
        cwd=ROOT, capture_output=True, text=True, env=ENV, timeout=600,
    )


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("site")
    result = mkdocs_build(ROOT / "mkdocs.yml", out)
    assert result.returncode == 0, f"mkdocs build --strict failed:\n{result.stdout}\n{result.stderr}"
    return out


def page_text(site: Path, page: str) -> str:
    html = (site / page / "index.html").read_text(encoding="utf-8")
    return re.sub(r"\s+", " ", re.sub(r"<[^>]+>", " ", html))


def test_site_builds_strictly_with_every_page(site: Path) -> None:
    for page in ("reference/problem", "reference/json", "reference/cli", "reference/api", "glossary",
                 "user-guide", "plugins", "examples/templates_de"):
        assert (site / page / "index.html").is_file(), page


def test_api_page_is_generated_from_the_docstrings(site: Path) -> None:
    html = (site / "reference" / "api" / "index.html").read_text(encoding="utf-8")
    for name in ("cemrs_core.model.solution.Solution", "cemrs_core.model.solution.Solution.causes",
                 "cemrs_core.model.check.check_solution", "cemrs_core.model.domain.Domain",
                 "cemrs_core.model.causes.TraitDeficit", "cemrs_core.model.explanation.Factor",
                 "cemrs_core.model.questions.WhyNot", "cemrs_core.plugin.descriptors.PlannerSpec",
                 "cemrs_core.plugin.protocols.Planner", "cemrs_core.model.rules.covers"):
        assert f'id="{name}"' in html, f"{name} is not rendered on the API page"
    text = page_text(site, "reference/api")
    assert "An infeasible solution carries its causes" in text  # Solution's docstring
    assert "Every way" in text and "breaks the contract" in text  # check_solution's docstring


def test_the_api_page_documents_what_an_operator_sees_and_returns(site: Path) -> None:
    html = (site / "reference" / "api" / "index.html").read_text(encoding="utf-8")
    for name in ("observe.Sight", "observe.Sight.revealed", "observe.Answer", "observe.Answer.revealed",
                 "observe.Repair", "observe.Consult", "entries.parse_entry", "entries.value_of",
                 "entries.with_value", "causes.SearchLimit", "truth.Truth"):
        assert f'id="cemrs_core.model.{name}"' in html, f"cemrs_core.model.{name} is not on the API page"
    assert 'id="cemrs_core.testing.operator_contract"' in html


def test_no_table_renders_as_raw_pipes(site: Path) -> None:
    """A table broken by a blank line, or a row with a stray pipe, shows as a paragraph of pipes."""
    broken = []
    for page in sorted(site.rglob("index.html")):
        html = page.read_text(encoding="utf-8")
        broken += [f"{page.relative_to(site).parent}: {p[:80]}" for p in re.findall(r"<p>\s*(\|[^<]*)", html)]
    assert not broken, "tables that did not render:\n" + "\n".join(broken)


def test_the_template_values_tables_are_on_the_built_guide(site: Path) -> None:
    from cemrs_explain.values_doc import anchor, views

    html = (site / "template-packs" / "index.html").read_text(encoding="utf-8")
    missing = [v.__name__ for v in views() if f'id="{anchor(v)}"' not in html]
    assert not missing, f"the guide has no table for {missing}"
    assert "the template values' tables" not in html  # the marker was replaced


def test_a_broken_link_fails_the_strict_build(tmp_path: Path) -> None:
    """The site's own link checks, on a one-page site: a missing page and a missing folder."""
    real = yaml.safe_load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"))
    docs = tmp_path / "docs"
    docs.mkdir()
    (docs / "index.md").write_text("# Home\n\n[gone](missing.md), [no folder](examples/nothing)\n", encoding="utf-8")
    config = tmp_path / "mkdocs.yml"
    config.write_text(yaml.safe_dump({
        "site_name": "probe", "docs_dir": str(docs), "nav": ["index.md"],
        "validation": real["validation"], "hooks": [str(ROOT / h) for h in real["hooks"]],
    }), encoding="utf-8")
    result = mkdocs_build(config, tmp_path / "site")
    assert result.returncode != 0
    assert "missing.md" in result.stderr and "examples/nothing" in result.stderr


def doc_files() -> list[Path]:
    """README.md and every text file under docs/, build outputs of the examples left out."""
    files = [ROOT / "README.md"]
    for path in sorted((ROOT / "docs").rglob("*")):
        rel = path.relative_to(ROOT / "docs").parts
        if not path.is_file() or (rel[0] == "examples" and len(rel) > 2 and rel[2] == "build"):
            continue
        if "__pycache__" in rel or any(p.endswith(".egg-info") for p in rel):
            continue
        files.append(path)
    return files


def test_the_docs_stand_alone() -> None:
    """Users cannot see the project's private spec: no page may send them there."""
    found = []
    for path in doc_files():
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if "../shared" in line or "shared/spec" in line:
                found.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()}")
    assert not found, "pages point at the private spec:\n" + "\n".join(found)


def fenced(path: Path, language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", path.read_text(encoding="utf-8"), flags=re.S)


def same_shape(doc: Any, real: Any, where: str = "$") -> list[str]:
    """Where the documented JSON and the printed JSON differ in keys, types, names or numbers.

    A polyline is compared by its end points only: how the motion planner bends a path
    around an obstacle is not what the page documents (its length still is).
    """
    if where.endswith(".path") and isinstance(doc, list) and isinstance(real, list) and doc and real:
        return same_shape([doc[0], doc[-1]], [real[0], real[-1]], f"{where}[ends]")
    if isinstance(doc, dict) and isinstance(real, dict):
        if list(doc) != list(real):
            return [f"{where}: keys {list(doc)} documented, {list(real)} printed"]
        return [p for k in doc for p in same_shape(doc[k], real[k], f"{where}.{k}")]
    if isinstance(doc, list) and isinstance(real, list):
        if len(doc) != len(real):
            return [f"{where}: {len(doc)} items documented, {len(real)} printed"]
        return [p for i, (a, b) in enumerate(zip(doc, real, strict=True)) for p in same_shape(a, b, f"{where}[{i}]")]
    if isinstance(doc, float) and isinstance(real, float):
        close = math.isclose(doc, real, rel_tol=1e-3, abs_tol=1e-6)
        return [] if close else [f"{where}: {doc} documented, {real} printed"]
    return [] if doc == real and type(doc) is type(real) else [f"{where}: {doc!r} documented, {real!r} printed"]


def test_the_json_reference_shows_what_plan_prints(tmp_path: Path) -> None:
    page = ROOT / "docs" / "reference" / "json.md"
    (tmp_path / "tiny.yaml").write_text(fenced(page, "yaml")[0], encoding="utf-8")
    result = run_cli("plan", "tiny.yaml", "--format", "json", "--no-timings", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    documented = json.loads(fenced(page, "json")[0])
    problems = same_shape(documented, json.loads(result.stdout))
    assert not problems, "docs/reference/json.md no longer shows what plan prints:\n" + "\n".join(problems)


def test_the_json_reference_lists_every_key_explain_prints(tmp_path: Path) -> None:
    page = (ROOT / "docs" / "reference" / "json.md").read_text(encoding="utf-8")
    (tmp_path / "tiny.yaml").write_text(fenced(ROOT / "docs" / "reference" / "json.md", "yaml")[0], encoding="utf-8")
    result = run_cli("explain", "tiny.yaml", "--foil", "arm1 -> A", "--format", "json", "--no-timings", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    printed = json.loads(result.stdout)
    section = page.split("## `cemrs explain --format json`")[1]
    # the first column of every table row in the section: the fields it documents
    documented = " ".join(row.split("|")[1] for row in section.splitlines() if row.startswith("|"))
    keys = [*printed, *printed["details"], *(k for f in printed["factors"] for k in f)]
    missing = sorted({k for k in keys if f"`{k}`" not in documented})
    assert not missing, f"explain prints {missing}, docs/reference/json.md does not document them"
