"""Study mode: the truth hidden, IDP before any explanation, IDA at the end, the study's CSV."""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

import pytest
from console_support import client, corrupt, post, session

from cemrs_console.study import CSV_COLUMNS
from cemrs_core.app import COLUMNS, RepairMade, load_with_truth, score
from cemrs_core.plugin import differences, parse_entry, value_of

FIRST = "Does this plan look correct?"



@pytest.fixture
def study(tmp_path: Path) -> tuple[Any, Path]:
    path = corrupt(tmp_path, "wrong.yaml", errors=(1, 1, 1), seed=3)
    return client(tmp_path, str(path)), path


def test_the_truth_never_reaches_the_page(study: tuple[Any, Path]) -> None:
    c, path = study
    state = session(c, "wrong.yaml")
    assert state["study"] == {"assessed": None, "finished": False}
    domain, truth = load_with_truth(path)
    assert truth is not None
    sid = state["id"]
    post(c, sid, "assess", {"looks_correct": False})
    post(c, sid, "foils", {"foil": ["ambulance1 -> D1"]})
    pages = [c.get(f"/api/sessions/{sid}").text, c.get(f"/api/sessions/{sid}/log").text,
             c.get(f"/api/sessions/{sid}/plan").text, c.get("/api/scenarios").text]
    for text in pages:  # (the test's own folder name has the word: look for keys and YAML)
        assert '"truth"' not in text and "corrupted" not in text and "truth:" not in text
    shown = json.loads(pages[0])["domain"]
    for entry, true_value in truth.entries:  # the page holds the wrong values, which are the ones to find
        kind, owner = entry.kind, entry.owner
        if kind == "speed":
            assert shown["robot_types"][owner]["speed"] == value_of(domain, entry) != true_value
        elif kind == "trait":
            assert shown["robot_types"][owner]["traits"][domain.trait_index[entry.trait]] != true_value
        else:
            task = next(t for t in shown["tasks"] if t["name"] == owner)
            assert task["requires"][domain.trait_index[entry.trait]] != true_value


def test_the_first_question_comes_before_any_explanation_or_repair(study: tuple[Any, Path]) -> None:
    c, _ = study
    sid = session(c, "wrong.yaml")["id"]
    for tail, body in (("foils", {"foil": ["ambulance1 -> D1"]}),
                       ("edits", {"entry": "robot_types.ambulance.speed", "value": 8}),
                       ("finish", {"looks_correct": True})):
        detail = post(c, sid, tail, body, status=409)["detail"]
        assert FIRST in detail
    assert "keeps the planner" in c.put(f"/api/sessions/{sid}/choices", json={"explainer": "cmaoe"}).json()["detail"]
    assert "study mode does not write" in post(c, sid, "save", {"confirm": True}, status=409)["detail"]
    post(c, sid, "assess", {"looks_correct": True})
    assert "answered once" in post(c, sid, "assess", {"looks_correct": False}, status=409)["detail"]
    post(c, sid, "foils", {"foil": ["ambulance1 -> D1"]})


def test_a_finished_study_writes_the_study_row_scored_by_the_core(study: tuple[Any, Path], tmp_path: Path) -> None:
    c, path = study
    domain, truth = load_with_truth(path)
    assert truth is not None
    sid = session(c, "wrong.yaml", label="P07")["id"]
    post(c, sid, "assess", {"looks_correct": False})
    on_d3 = post(c, sid, "foils", {"foil": ["ambulance1 -> D1"]})["system"]["allocation"]["D3"]
    absent = next(r for r in ("firetruck1", "dumptruck1", "firetruck2") if r not in on_d3)
    assert c.post(f"/api/sessions/{sid}/foils", json={"foil": [f"D3: {absent} => ambulance1"]}).status_code == 400
    repairs = []
    for entry, value in truth.entries:  # fix every injected error ...
        post(c, sid, "edits", {"entry": entry.path, "value": value})
        repairs.append(RepairMade(entry, value_of(domain, entry), value))
    wrong = parse_entry("robot_types.firetruck.speed", domain)  # ... and make one right value wrong, then undo it
    post(c, sid, "edits", {"entry": wrong.path, "value": 3})
    post(c, sid, "undo")
    repairs += [RepairMade(wrong, 7.0, 3.0), RepairMade(wrong, 3.0, 7.0)]
    post(c, sid, "replan")
    state = post(c, sid, "finish", {"looks_correct": True})
    assert state["study"] == {"assessed": False, "finished": True}

    with (tmp_path / "console.runs.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert tuple(rows[0]) == CSV_COLUMNS and CSV_COLUMNS[: len(COLUMNS)] == COLUMNS and len(rows) == 1
    row = rows[0]
    true_domain = truth.domain(domain)
    expected = score(true_domain, truth.injected(), true_domain, repairs, False, not differences(domain, true_domain),
                     True)
    assert (row["scenario"], row["kind"], row["explainer"], row["operator"], row["budget"]) == \
        (str(path), "wrong", "cemrs", "person", "0")
    assert (row["robot_errors"], row["task_errors"], row["speed_errors"]) == ("1", "1", "1")
    assert (row["RTE"], row["TRE"], row["RSE"], row["remaining"]) == ("0.0000", "0.0000", "0.0000", "0")
    assert int(row["repairs"]) == expected.repairs == 5 and int(row["extraneous"]) == expected.extraneous == 1
    assert (row["IDP"], row["IDA"], row["foils"]) == ("1", "1", "2")  # a refused foil counts, as in the study
    assert float(row["words"]) > 10 and row["error"] == ""


def test_a_finished_session_takes_nothing_more(study: tuple[Any, Path]) -> None:
    c, _ = study
    sid = session(c, "wrong.yaml")["id"]
    post(c, sid, "assess", {"looks_correct": True})
    post(c, sid, "finish", {"looks_correct": False})
    for tail, body in (("foils", {"foil": ["ambulance1 -> D1"]}),
                       ("edits", {"entry": "robot_types.ambulance.speed", "value": 8}),
                       ("finish", {"looks_correct": True})):
        assert "finished" in post(c, sid, tail, body, status=409)["detail"]
    assert c.post("/api/sessions", json={"scenario": "wrong.yaml", "resume": True}).json()["id"] != sid


def test_an_error_free_scenario_scores_a_correct_first_answer(tmp_path: Path) -> None:
    corrupt(tmp_path, "clean.yaml", errors=(0, 0, 0))
    c = client(tmp_path)
    sid = session(c, "clean.yaml")["id"]
    post(c, sid, "assess", {"looks_correct": True})
    post(c, sid, "finish", {"looks_correct": True})
    with (tmp_path / "console.runs.csv").open() as f:
        row = next(csv.DictReader(f))
    assert (row["IDP"], row["IDA"], row["RTE"], row["repairs"], row["UE"]) == ("1", "1", "", "0", "")


def test_the_console_csv_goes_through_the_study_report(study: tuple[Any, Path], tmp_path: Path) -> None:
    from cemrs_study.report import write_report
    from cemrs_study.runner import read_rows

    c, _ = study
    for answer in (False, True):
        sid = session(c, "wrong.yaml")["id"]
        post(c, sid, "assess", {"looks_correct": answer})
        post(c, sid, "finish", {"looks_correct": answer})
    rows = read_rows(tmp_path / "console.runs.csv")
    assert [r.operator for r in rows] == ["person", "person"]
    written = write_report(tmp_path / "report", rows)
    assert any(p.name == "report.md" for p in written)


def test_a_study_csv_from_before_fixed_after_existed_gets_its_rows_in_its_own_layout(tmp_path: Path) -> None:
    from cemrs_console.study import EARLIER_COLUMNS

    path = corrupt(tmp_path, "wrong.yaml", errors=(1, 0, 0), seed=3)
    earlier = tmp_path / "console.runs.csv"
    earlier.write_text(",".join(EARLIER_COLUMNS) + "\n", encoding="utf-8")  # a participant's rows were here
    c = client(tmp_path, str(path))
    sid = session(c, "wrong.yaml", label="P08")["id"]
    post(c, sid, "assess", {"looks_correct": False})
    post(c, sid, "finish", {"looks_correct": False})
    with earlier.open() as f:
        rows = list(csv.DictReader(f))
    assert "fixed_after" not in EARLIER_COLUMNS and len(rows) == 1 and tuple(rows[0]) == EARLIER_COLUMNS
    assert rows[0]["operator"] == "person" and rows[0]["error"] == ""
