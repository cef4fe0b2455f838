"""The console's labels come from the template pack: the English pack words every key the page
uses, the German example pack (docs/examples/templates_de) its own, a broken pack's template is
one line naming it while the page goes on in English, and with German chosen the page reads
German and still answers."""

from __future__ import annotations

import importlib
import re
import sys
import warnings
from collections.abc import Iterator
from functools import cache
from pathlib import Path
from typing import Any

import pytest
import yaml
from conftest import ROOT
from console_support import chromium, config
from screens import SAR_1_FOIL, VIEWPORT, ConsolePage, new_session
from test_console_a11y import serious

from cemrs_console.app import create_app
from cemrs_console.config import ConsoleConfig
from cemrs_console.server import Background
from cemrs_core.app import Plugins

with warnings.catch_warnings():  # as console_support: httpx is what FastAPI's TestClient documents
    warnings.filterwarnings("ignore", message="Using `httpx` with `starlette.testclient` is deprecated")
    from fastapi.testclient import TestClient

STATIC = ROOT / "plugins" / "console" / "cemrs_console" / "static"
ENGLISH = ROOT / "plugins" / "templates_en" / "cemrs_templates_en" / "templates" / "console_labels.j2"
GERMAN = ROOT / "docs" / "examples" / "templates_de"


@cache
def with_german() -> Plugins:
    """The installed plugins and the German example pack, registered as its entry point would."""
    sys.path.insert(0, str(GERMAN))
    try:
        hooks = importlib.import_module("cemrs_templates_de.plugin")
    finally:
        sys.path.remove(str(GERMAN))
    plugins = Plugins.load()
    plugins.register(hooks, "templates_de", distribution="cemrs-templates-de", version="0.1.0")
    return plugins


def client(cfg: ConsoleConfig) -> TestClient:
    return TestClient(create_app(cfg, with_german()))


def english_keys() -> dict[str, str]:
    data: dict[str, str] = yaml.safe_load(ENGLISH.read_text(encoding="utf-8").split("-#}", 1)[1])
    return data


# --- the endpoint ---------------------------------------------------------------------------
def test_the_english_pack_words_every_label_and_the_german_pack_its_own(tmp_path: Path) -> None:
    c = client(config(tmp_path))
    en = c.get("/api/labels/en").json()
    assert en["problems"] == [] and en["missing"] == []
    assert en["labels"]["header.undo"] == "Undo" and en["labels"]["system.title"] == "System Solution"
    assert en["labels"]["diagnosis.set"] == "Set {name} to {value}"
    de = c.get("/api/labels/de").json()
    assert de["problems"] == [] and de["missing"] == []  # the example words every key, no placeholder lost
    assert set(de["labels"]) == set(en["labels"])
    assert de["labels"]["header.undo"] == "Rückgängig" and de["labels"]["system.title"] == "Lösung des Systems"
    assert de["labels"]["diagnosis.set"] == "{name} auf {value} setzen" and de["labels"]["page.lang"] == "de"


def test_an_unknown_pack_is_one_line(tmp_path: Path) -> None:
    r = client(config(tmp_path)).get("/api/labels/fr")
    assert r.status_code == 400 and "template pack" in r.json()["detail"] and "fr" in r.json()["detail"]


def _override(tmp_path: Path, text: str) -> TestClient:
    folder = tmp_path / "templates"
    folder.mkdir()
    (folder / "console_labels.j2").write_text(text, encoding="utf-8")
    cfg = config(tmp_path)
    return client(ConsoleConfig(db=cfg.db, folder=cfg.folder, template_dir=folder))


def test_keys_a_pack_leaves_out_stay_english(tmp_path: Path) -> None:
    doc = _override(tmp_path, 'header.undo: "Zurück"\n').get("/api/labels/en").json()
    assert doc["problems"] == []
    assert doc["labels"]["header.undo"] == "Zurück" and doc["labels"]["header.redo"] == "Redo"
    assert "header.redo" in doc["missing"] and "header.undo" not in doc["missing"]


def test_a_broken_template_names_pack_and_template_and_the_labels_stay_english(tmp_path: Path) -> None:
    doc = _override(tmp_path, 'header.undo: "Zurück"\n{% if %}\n').get("/api/labels/en").json()
    assert len(doc["problems"]) == 1
    assert doc["problems"][0].startswith("template pack 'en', template 'console_labels' (")
    assert "from --template-dir) line 2" in doc["problems"][0]
    assert doc["labels"]["header.undo"] == "Undo"


@pytest.mark.parametrize(("text", "problem"), [
    ('header.undo: "Zurück"\nheader.redo: 3\n', "'header.redo' is 3, not a text (put it in quotes)"),
    ("- Undo\n- Redo\n", "renders a list, not a mapping of key: text"),
    ("header.undo: {name}\n", "'header.undo' is {'name': None}, not a text (put it in quotes)"),
    ("header.undo: {name} zurück\n", "not a YAML mapping of key: text (the rendered text line 1: "),
    ('header.undo: "a\n  b: c\n', "a text that starts with { or holds ': ' needs quotes)"),
])
def test_a_pack_that_is_no_mapping_of_texts_is_refused_whole(tmp_path: Path, text: str, problem: str) -> None:
    doc = _override(tmp_path, text).get("/api/labels/en").json()
    assert len(doc["problems"]) == 1 and problem in doc["problems"][0], doc["problems"]
    assert doc["problems"][0].startswith("template pack 'en', template 'console_labels': ")
    assert doc["labels"]["header.undo"] == "Undo" and doc["labels"]["header.redo"] == "Redo"


def test_a_lost_placeholder_or_an_unknown_key_is_refused_alone(tmp_path: Path) -> None:
    text = 'header.undo: "Zurück"\ndiagnosis.set: "{nom} auf {value}"\nheader.undoo: "Zurück"\n'
    doc = _override(tmp_path, text).get("/api/labels/en").json()
    assert doc["labels"]["header.undo"] == "Zurück" and doc["labels"]["diagnosis.set"] == "Set {name} to {value}"
    assert any("keys the English pack does not have, ignored: header.undoo" in p for p in doc["problems"])
    assert any("placeholders the English text does not have, so English is used for: diagnosis.set" in p
               for p in doc["problems"])


# --- every key the page uses is in the English pack -------------------------------------------
def _page_keys() -> tuple[set[str], list[str]]:
    """The keys of index.html's data-t attributes and of the scripts' t() calls, and every t() call
    whose key is no literal (or a choice of two literals): a key no test could see."""
    html = (STATIC / "index.html").read_text(encoding="utf-8")
    keys = set(re.findall(r'data-t(?:-[a-z-]+)?="([^"]+)"', html))
    dynamic = []
    for script in sorted((STATIC / "js").glob("*.js")):
        if script.name == "words.js":  # t() itself, its own key read from the page
            keys.add("page.lang")
            continue
        code = script.read_text(encoding="utf-8")
        for call in re.finditer(r"\bt\(([^,)]*)", code):
            arg = call.group(1).strip()
            literal = re.fullmatch(r'"([\w.]+)"', arg)
            choice = re.fullmatch(r'[^?]+\?\s*"([\w.]+)"\s*:\s*"([\w.]+)"', arg)
            if literal:
                keys.add(literal.group(1))
            elif choice:
                keys.update(choice.groups())
            else:
                dynamic.append(f"{script.name}: t({arg}")
    return keys, dynamic


def test_every_key_the_page_uses_is_worded_by_the_english_pack_and_none_is_left_over() -> None:
    used, dynamic = _page_keys()
    assert dynamic == []
    words = english_keys()
    assert sorted(used - set(words)) == []  # a key the English pack forgot
    assert sorted(set(words) - used) == []  # a label nothing shows any more
    assert all(isinstance(v, str) for v in words.values())


def test_the_page_s_own_texts_are_the_english_pack_s() -> None:
    """index.html holds English for the moment before the labels load: the English pack's words."""
    html = (STATIC / "index.html").read_text(encoding="utf-8")
    words = english_keys()
    texts = re.findall(r'data-t="([^"]+)"[^>]*>([^<]*)<', html)
    assert len(texts) >= 25
    assert [(k, words[k]) for k, _ in texts] == [(k, " ".join(text.split())) for k, text in texts]
    for attr in ("aria-label", "title"):
        pairs = re.findall(rf'<[^>]*\b{attr}="([^"]*)"[^>]*data-t-{attr}="([^"]+)"', html)
        assert pairs and all(words[k] == text for text, k in pairs), (attr, pairs)


# --- the page in German ---------------------------------------------------------------------
@pytest.fixture(scope="module", name="german_url")
def fixture_german_url(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    app = create_app(config(tmp_path_factory.mktemp("words"), "sar-1"), with_german())
    with Background(app) as server:
        yield server.url


@pytest.fixture(name="ui")
def fixture_ui(german_url: str) -> Iterator[ConsolePage]:
    with chromium() as browser:
        page = browser.new_page(viewport=VIEWPORT)
        console = ConsolePage(page, german_url)
        console.open(f"#s={new_session(page, german_url, 'sar-1')}")
        yield console
        assert console.errors == [], console.errors
        page.close()


def _reads(ui: ConsolePage, selector: str, text: str) -> Any:
    return ui.expect(ui.page.locator(selector)).to_contain_text(text)


def test_with_the_german_pack_chosen_the_page_reads_german_and_still_answers(ui: ConsolePage) -> None:
    page = ui.page
    assert page.inner_text("#undo") == "Undo" and page.get_attribute("html", "lang") == "en"
    page.select_option("#choice-templates", "de")
    _reads(ui, "#system-title", "Lösung des Systems")
    assert page.get_attribute("html", "lang") == "de"
    assert page.inner_text("#sandbox-title").startswith("Sandbox des Nutzers")
    assert [page.inner_text(f"#{b}") for b in ("undo", "redo", "replan", "save")] == [
        "Rückgängig", "Wiederholen", "Neu planen", "D speichern"]
    assert page.inner_text("#tab-tasks") == "Aufgaben" and page.inner_text("#ask") == "Fragen"
    assert page.get_attribute("#choice-templates", "aria-label") == "Paket der Vorlagen"
    assert "Gesamtdauer" in page.inner_text("#makespan")
    assert page.locator('#pane-tasks th:text-is("Aufgabe")').count() == 1
    _reads(ui, "#message", "Wahl für diese Sitzung übernommen")
    text = ui.ask_by_clicking(SAR_1_FOIL)  # the console still answers, in the pack's words
    assert "Ihr" in text and "User's solution" not in text and "your team" not in text
    _reads(ui, "#message", "Beantwortet: S′ braucht")
    _reads(ui, "#answer h3", "Antwort 1")
    assert "Warum ist dumptruck1 nicht D1 zugeteilt?" in page.inner_text("#answer .questions")
    bar = page.locator('#gantt-f rect.bar.work[data-task="D1"]').first
    assert re.fullmatch(r"\w+, D1, \d+\.\d bis \d+\.\d min", str(bar.get_attribute("aria-label")))
    assert page.inner_text("#history").count("D Rev.") == 1
    edit = page.get_by_role("button", name="Bedarf von D1 an capacity ändern, 1150, in der Antwort gezeigt",
                          exact=True)
    ui.expect(edit).to_have_count(1)
    page.click("#diagnose")
    ui.expect(page.locator("#diagnosis button.set").first).to_be_visible(timeout=180_000)
    assert re.fullmatch(r"(Geschwindigkeit von \w+|\w+ von \w+|Bedarf von \w+ an \w+) auf [\d.]+( m/s)? setzen",
                        page.inner_text("#diagnosis button.set >> nth=0")), page.inner_text("#diagnosis")
    assert "Diagnose von dumptruck1 -> D1" in page.inner_text("#diagnosis h3")
    assert serious(page) == []  # German labels keep every control named
    page.reload()  # the session keeps its pack: the page opens in German
    page.wait_for_selector("#map-s svg .task")
    _reads(ui, "#undo", "Rückgängig")
    page.select_option("#choice-templates", "en")  # and back
    _reads(ui, "#system-title", "System Solution")
    assert page.inner_text("#undo") == "Undo" and page.get_attribute("html", "lang") == "en"


def test_a_broken_pack_is_named_beside_the_header_and_the_page_works_in_english(tmp_path: Path) -> None:
    folder = tmp_path / "templates"
    folder.mkdir()
    (folder / "console_labels.j2").write_text('header.undo: "Zurück"\nheader.redo: 3\n', encoding="utf-8")
    cfg = config(tmp_path, "sar-1")
    app = create_app(ConsoleConfig(db=cfg.db, scenario="sar-1", folder=tmp_path, template_dir=folder), with_german())
    with Background(app) as server, chromium() as browser:
        page = browser.new_page(viewport=VIEWPORT)
        ui = ConsolePage(page, server.url)
        ui.open(f"#s={new_session(page, server.url, 'sar-1')}")
        _reads(ui, "#bar-message", "template pack 'en', template 'console_labels': 'header.redo' is 3, not a text")
        assert page.inner_text("#undo") == "Undo" and page.inner_text("#system-title").startswith("System Solution")
        text = ui.ask_by_clicking(SAR_1_FOIL)
        assert "D1 needs capacity 1150" in text
        assert ui.errors == [], ui.errors
