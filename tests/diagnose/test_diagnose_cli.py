"""``cemrs diagnose`` as a user runs it: the pack's words, the JSON contract, one-line errors."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import pytest
from conftest import ROOT, run_cli
from diagnose_support import corrupted, diagnosed, expecting_the_true_plan, plugins, short_form, system, write

from cemrs_core.app import Diagnosis
from cemrs_core.plugin import Domain

DE_TEMPLATES = ROOT / "docs" / "examples" / "templates_de" / "cemrs_templates_de" / "templates"


@pytest.fixture(scope="module")
def speed_runs(tmp_path_factory: pytest.TempPathFactory) -> tuple[str, dict[str, Any]]:
    """The text and the JSON of one diagnosis: sar-1 with the fire trucks at half speed."""
    path = write("speed", tmp_path_factory.mktemp("diagnose"))
    foils = [a for q in expecting_the_true_plan(system("speed")[1]) for a in ("--foil", short_form(q))]
    text = run_cli("diagnose", str(path), *foils)
    data = run_cli("diagnose", str(path), *foils, "--format", "json", "--no-timings")
    assert text.returncode == 0 and data.returncode == 0, text.stderr + data.stderr
    return text.stdout, json.loads(data.stdout)


def test_the_text_asks_the_questions_then_names_the_speed_that_would_make_the_foil_win(
        speed_runs: tuple[str, dict[str, Any]]) -> None:
    text, _ = speed_runs
    lines = text.splitlines()
    questions = expecting_the_true_plan(system("speed")[1])
    assert lines[:len(questions)] == [f"Q: {q.question()}" for q in questions]
    best = diagnosed("speed").best[0]
    assert best.span is not None
    low = best.span.to_json()["low_shown"]
    # a range, rounded inwards, then what the planner does at a round value inside it; no entry path
    assert lines[len(questions)] == (
        f"1. If firetruck's speed were at least {low:g} m/s instead of 3.5 m/s, your plan would take no longer "
        f"than the system's; at {best.changes[0].new:g} m/s the planner would choose your plan. "
        f"It explains {best.answers} of your {len(questions)} questions.")
    assert len([line for line in lines if re.match(r"\d\. If ", line)]) <= 3
    assert "robot_types." not in text and "--format" not in text


def test_the_json_lists_every_candidate_with_its_effect_as_the_library_finds_them(
        speed_runs: tuple[str, dict[str, Any]]) -> None:
    text, data = speed_runs
    expected = diagnosed("speed").to_json()
    assert (data["mode"], data["already"]) == ("foil", False)
    assert data["candidates"] == expected["candidates"] and data["base"] == expected["base"]
    assert data["budget"] == expected["budget"] and data["budget"]["checks"] == 6
    assert data["foil"] == [q.model_dump(mode="json") for q in expecting_the_true_plan(system("speed")[1])]
    assert data["system"]["feasible"] and data["foil_allocation"] == expected["foil_allocation"]
    assert text.endswith(data["text"] + "\n") and not data["text"].startswith("Q:")
    assert not any(k.endswith("_seconds") for k in data["stats"])
    assert data["stats"]["singles"] + data["stats"]["pairs"] == len(data["candidates"])


def test_the_json_reference_documents_every_key_diagnose_prints(speed_runs: tuple[str, dict[str, Any]]) -> None:
    _, data = speed_runs
    page = (ROOT / "docs" / "reference" / "json.md").read_text(encoding="utf-8")
    section = page.split("## `cemrs diagnose --format json`")[1].split("\n## ")[0]
    documented = " ".join(row.split("|")[1] + row.split("|")[4] for row in section.splitlines()
                          if row.startswith("|") and row.count("|") > 4)
    candidate = data["candidates"][0]
    spanned = next(c for c in data["candidates"] if c["range"] is not None)
    keys = [*data, *candidate, *candidate["changes"][0], *data["budget"], *spanned["range"],
            "singles", "pairs", "bisection_steps", "range_steps", "evaluated", "diagnose_seconds"]
    missing = sorted({k for k in keys if f"`{k}`" not in documented})
    assert not missing, f"diagnose prints {missing}, docs/reference/json.md does not document them"


def _words(d: Diagnosis, domain: Domain, pack_dir: Path | None = None) -> str:
    return plugins().renderer("en", pack_dir).render("diagnosis", **d.values(domain))


def test_the_english_pack_words_pairs_and_an_infeasible_system_plan() -> None:
    pair = _words(diagnosed("two"), corrupted("two")).splitlines()
    assert pair[0].startswith("No single change of D makes your plan feasible and no longer than the system's (")
    assert pair[1] == ("1. If D1 did not need a stretcher and H1 did not need a forklift, the planner would choose "
                       "your plan. It explains 4 of your 10 questions.")
    infeasible = diagnosed("infeasible")
    lines = _words(infeasible, corrupted("infeasible")).splitlines()
    assert lines[0] == "The system's plan is infeasible."
    minutes = {c.changes[0].entry.path: f"{c.system_makespan / 60:.2f}" for c in infeasible.best
               if c.system_makespan is not None}
    assert (f"3. If D1's stretcher requirement were at most 1 instead of 3, a plan would exist; at 1 the planner "
            f"would find one of {minutes['tasks.D1.requires.stretcher']} minutes.") in lines


def test_a_foil_already_no_longer_than_S_needs_no_change() -> None:
    d = diagnosed("slow")
    assert d.already and d.candidates == [] and d.completes == 2  # S'(D) and S(D), nothing else
    assert d.base.relative_difference is not None and d.base.relative_difference <= 1e-9
    assert _words(d, corrupted("slow")).startswith("Your plan is already feasible and ")
    assert "no change of D is needed" in _words(d, corrupted("slow"))


def test_the_german_example_words_the_same_diagnoses_in_german() -> None:
    speed = _words(diagnosed("speed"), corrupted("speed"), DE_TEMPLATES).splitlines()
    best = diagnosed("speed").best[0]
    assert best.span is not None
    low = f"{best.span.to_json()['low_shown']:g}".replace(".", ",")
    assert speed[0] == (f"1. Wäre die Geschwindigkeit von firetruck mindestens {low} m/s statt 3,5 m/s, dauerte Ihr "
                        f"Plan nicht länger als der des Systems; bei {best.changes[0].new:g} m/s würde der Planer "
                        f"Ihren Plan wählen. Die Änderung erklärt {best.answers} Ihrer 5 Fragen.".replace("5.8", "5,8"))
    assert "your plan" not in "\n".join(speed)
    infeasible = _words(diagnosed("infeasible"), corrupted("infeasible"), DE_TEMPLATES).splitlines()
    assert infeasible[0] == "Der Plan des Systems ist nicht ausführbar."
    assert any(line.startswith("3. Wäre der Bedarf von D1 an stretcher höchstens 1 statt 3, gäbe es einen Plan; "
                               "bei 1 fände der Planer einen von ") for line in infeasible)


def test_an_unknown_name_is_one_line_before_anything_is_planned() -> None:
    result = run_cli("diagnose", "sar-1", "--foil", "dumptrck1 -> D1")
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr.strip().splitlines()[-1] == (
        "cemrs: error: foil 'dumptrck1 -> D1': unknown robot 'dumptrck1' (did you mean 'dumptruck1'?); "
        "robots: dumptruck1, firetruck1, firetruck2, ambulance1")


def test_no_foil_for_a_feasible_system_plan_is_one_line() -> None:
    result = run_cli("diagnose", "sar-1")
    assert result.returncode == 2 and result.stdout == ""
    errors = [line for line in result.stderr.splitlines() if line.startswith("cemrs: error:")]
    assert errors == ["cemrs: error: the system's plan is feasible: give the foil to diagnose (at least one --foil)"]
