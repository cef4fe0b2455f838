"""Study mode's numbers: one ``RunRow`` per finished session, scored by the core's ``score``.

The row is the one ``cemrs study`` writes for a simulated operator, computed the same way
(``cemrs_core.app.scoring``), so a study with people goes through the same report and plots:

- IDP is the first answer to "Does this plan look correct?" against whether D equals D*;
  IDA the last answer against whether the final D equals D*;
- repairs are every change made to D, an undo or a redo included (each sets one entry);
- foils are the questions asked that the console could read, a question the explainer
  refused included, as the study harness counts them;
- words and critical are means over the answers that had a text.

The CSV has the study's columns, ``COLUMNS`` then ``planner`` and ``budget`` (0: a person
has no foil budget), so ``cemrs_study.report.write_report(out, read_rows(csv))`` reads it.
"""

from __future__ import annotations

import csv
import io
import os
import threading
from pathlib import Path

from cemrs_console.config import STUDY_OPERATOR
from cemrs_console.workspace import Workspace
from cemrs_core.app import COLUMNS, LATER_COLUMNS, RunRow, builtin_names, changes_plan, score
from cemrs_core.plugin import CemrsError, differences

CSV_COLUMNS = (*COLUMNS, "planner", "budget")
# the header of a CSV written before the later columns existed: rows are still added to it
EARLIER_COLUMNS = tuple(c for c in CSV_COLUMNS if c not in LATER_COLUMNS)
NO_BUDGET = 0

_csv_lock = threading.Lock()


def _mean(values: list[float]) -> float | None:
    return sum(values) / len(values) if values else None


def finish(ws: Workspace, looks_correct: bool, csv_path: Path) -> None:
    """The last answer: the row goes to the CSV first, so a session is finished only once
    its row is written (a CSV that cannot be written leaves the session open)."""
    with ws.lock:
        ws.can_conclude()
        append_row(csv_path, run_row(ws, looks_correct), ws.choices.planner)
        ws.conclude(looks_correct)


def run_row(ws: Workspace, verdict: bool) -> RunRow:
    """The session's row with its last answer ``verdict`` (its truth, answers and repairs)."""
    assert ws.truth is not None and ws.assessed is not None
    true_domain = ws.truth.domain(ws.original)
    right_before = not differences(ws.original, true_domain)
    planner = ws.engines.engine(ws.choices).planner  # which errors change S: as cemrs study counts them
    changing, costly = changes_plan(planner, true_domain, ws.original, ws.truth.injected())
    result = score(true_domain, ws.truth.injected(), ws.domain, ws.repairs, ws.assessed, right_before, verdict,
                   changing, costly)
    answered = [h for h in ws.history if h.get("text")]
    ref = ws.row.scenario
    kind = ref if ref in builtin_names() else Path(ref).stem
    return RunRow.of(result, scenario=ref, kind=kind, explainer=ws.choices.explainer, operator=STUDY_OPERATOR,
                     seed=ws.choices.seed, threshold=ws.choices.threshold, foils=len(ws.history),
                     words=_mean([float(h["words"]) for h in answered]),
                     critical=_mean([float(h["critical"]) for h in answered]))


def append_row(path: Path, row: RunRow, planner: str) -> None:
    """Add one row to the CSV (its header first when the file is new), flushed to disk."""
    values = {**row.as_csv(), "planner": planner, "budget": str(NO_BUDGET)}
    with _csv_lock:
        try:
            new = not path.exists() or path.stat().st_size == 0
            columns = CSV_COLUMNS
            if not new:
                with path.open(encoding="utf-8") as f:
                    columns = tuple(f.readline().strip().split(","))
                if columns not in (CSV_COLUMNS, EARLIER_COLUMNS):
                    raise CemrsError(f"{path}: not a runs CSV of this version (its columns differ); "
                                     "move it away or give another --db")
            buffer = io.StringIO()
            # the console records no per-question history: an earlier CSV loses nothing by its layout
            writer = csv.DictWriter(buffer, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
            if new:
                writer.writeheader()
            writer.writerow(values)
            with path.open("a", encoding="utf-8", newline="") as f:
                f.write(buffer.getvalue())
                f.flush()
                os.fsync(f.fileno())
        except OSError as exc:
            raise CemrsError(f"{path}: cannot write the study's CSV: {exc.strerror or exc}") from None
