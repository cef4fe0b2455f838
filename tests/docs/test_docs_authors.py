"""The authors' guides hold: the operator guide's worked example runs and prints what the
page shows, and the template-pack guide's tables of values are generated from the views,
so a value without a description cannot reach the site."""

from __future__ import annotations

import contextlib
import dataclasses
import importlib.util
import io
import re
import types
from typing import Any

import pytest
from conftest import ROOT

_spec = importlib.util.spec_from_file_location("mkdocs_hooks", ROOT / "mkdocs_hooks.py")  # as mkdocs loads it
assert _spec is not None and _spec.loader is not None
mkdocs_hooks = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(mkdocs_hooks)

OPERATORS = ROOT / "docs" / "operators.md"
PACKS = ROOT / "docs" / "template-packs.md"


def section(page: str, heading: str) -> str:
    text = page.split(f"\n### {heading}\n", 1)[1]
    return text.split("\n### ", 1)[0]


def blocks(text: str, language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", text, flags=re.S)


@pytest.fixture(scope="module")
def example() -> tuple[dict[str, Any], str]:
    """The worked example run as a reader would paste it: its namespace and what it printed."""
    code = blocks(section(OPERATORS.read_text(encoding="utf-8"), "A worked example"), "python")
    assert len(code) == 2, "the worked example is the operator, then the run"
    namespace: dict[str, Any] = {}
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        for block in code:
            exec(compile(block, str(OPERATORS), "exec"), namespace)
    return namespace, printed.getvalue()


def test_the_worked_example_prints_what_the_page_shows(example: tuple[dict[str, Any], str]) -> None:
    shown = blocks(section(OPERATORS.read_text(encoding="utf-8"), "A worked example"), "text")
    assert shown == [example[1]]
    assert "repair robot_types.firetruck.speed: 2 -> 7" in example[1]  # it repairs what it is shown


def test_the_worked_example_passes_the_operator_contract(example: tuple[dict[str, Any], str]) -> None:
    from cemrs_core.testing import operator_contract

    skeptic = example[0]["Skeptic"]
    contract = operator_contract(lambda seed: skeptic())()
    tests = [name for name in dir(contract) if name.startswith("test_")]
    assert len(tests) >= 5
    for name in tests:
        getattr(contract, name)()


def test_the_pages_hook_registers_the_operator_with_its_options(example: tuple[dict[str, Any], str]) -> None:
    from cemrs_core.app import Plugins
    from cemrs_core.plugin import CemrsError

    code = blocks(section(OPERATORS.read_text(encoding="utf-8"), "Making it a plugin"), "python")
    module = types.ModuleType("cemrs_skeptic_plugin")
    module.__dict__["Skeptic"] = example[0]["Skeptic"]
    exec(compile(code[0], str(OPERATORS), "exec"), module.__dict__)
    plugins = Plugins.empty()
    plugins.register(module, "skeptic")
    assert plugins.operator("skeptic", {"patience": "3"}).patience == 3
    with pytest.raises(CemrsError, match="patience"):
        plugins.operator("skeptic", {"patience": "-1"})


# --- the template values' tables ------------------------------------------------------
def test_the_guide_has_the_generated_tables_in_place_of_the_marker() -> None:
    from cemrs_explain.values_doc import anchor, own_fields, views

    page = PACKS.read_text(encoding="utf-8")
    assert page.count(mkdocs_hooks.VALUES) == 1
    page_file = types.SimpleNamespace(file=types.SimpleNamespace(src_uri="template-packs.md"))
    built = mkdocs_hooks.on_page_markdown(page, page_file, {}, None)
    assert mkdocs_hooks.VALUES not in built
    found = views()
    assert len(found) >= 30
    for view in found:
        table = built.split(f"{{: #{anchor(view)} }}", 1)[1].split("\n\n**`", 1)[0]
        rows = [line.split(" | ")[0].removeprefix("| ") for line in table.splitlines() if line.startswith("| `")]
        for name in own_fields(view):
            assert f"`{name}`" in rows, f"{view.__name__}.{name} has no row in the guide"


def test_the_values_the_english_pack_uses_are_in_the_tables() -> None:
    # the ones the guide's hand-written table once left out
    from cemrs_explain.values_doc import values_markdown

    text = values_markdown()
    robot = text.split("{: #values-robotview }", 1)[1].split("\n\n**`", 1)[0]
    for field in ("`parts`", "`starts`", "`critical`"):
        assert field in robot, field
    assert "| `held_by` |" in text and "| `style` |" in text and "`search_limit`" in text
    assert "[`SearchLimit`](reference/api.md#cemrs_core.model.causes.SearchLimit)" in text


@dataclasses.dataclass(frozen=True, kw_only=True)
class Inner:
    """A view of its own."""

    depth: float


@dataclasses.dataclass(frozen=True, kw_only=True)
class TemplateValues:  # an explainer's values with a field added and not described
    case: str
    inner: list[Inner]


def test_a_value_without_a_description_fails_the_tables() -> None:
    from cemrs_explain import values_doc

    found = values_doc.views(TemplateValues)
    assert found == [TemplateValues, Inner]
    assert values_doc.problems(found) == [
        "Inner.depth: a template value with no description in cemrs_explain/values_doc.py",
        "TemplateValues.inner: a template value with no description in cemrs_explain/values_doc.py",
        *(f"{k}: described in cemrs_explain/values_doc.py, but no view has it"
          for k in sorted(set(values_doc.FIELDS) - {"TemplateValues.case"})),
    ]
    with pytest.raises(ValueError, match=r"Inner\.depth: a template value with no description"):
        values_doc.values_markdown(TemplateValues)


def test_every_view_of_the_explainer_is_described() -> None:
    from cemrs_explain.values_doc import problems, views

    assert problems(views()) == []
