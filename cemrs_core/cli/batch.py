"""``cemrs explain SCENARIO --foils FILE``: many foils against one S, planned once.

FILE holds one foil per line: its questions in the CLI's syntax separated by ';' (as
``--also-foil`` takes them), or a JSON question object, or a JSON array of questions (objects
or strings in the CLI's syntax). Blank lines and lines starting with ``#`` are skipped; ``-``
reads stdin. Each answer is one line of JSON Lines on stdout, in the file's order: the very
document ``cemrs explain --format json`` prints for that foil, on one line. A foil that
cannot be answered (a name the scenario lacks, a false premise, an explainer that fails on
it) is a line ``{"scenario", "line", "input", "error"}`` instead, and the run goes on; at the
end, if any failed, one line on stderr and exit status 2.
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import click
from pydantic import TypeAdapter, ValidationError

from cemrs_core.base.errors import CemrsError, FoilError
from cemrs_core.base.limits import MAX_FILE_BYTES

if TYPE_CHECKING:
    from cemrs_core.app.context import CommandContext
    from cemrs_core.model.domain import Domain
    from cemrs_core.model.questions import Question


@dataclass(frozen=True)
class FoilLine:
    """One foil of the file: its line number (from 1) and its text, stripped."""

    line: int
    text: str


def read_foil_lines(path: str) -> list[FoilLine]:
    """The foils of FILE (``-``: stdin), blank lines and ``#`` comments left out; a file that
    cannot be read, or holds no foil, is one error line."""
    from cemrs_core.base.safeio import read_text

    if path == "-":
        raw = sys.stdin.buffer.read(MAX_FILE_BYTES + 1)
        if len(raw) > MAX_FILE_BYTES:
            raise FoilError(f"stdin: the foils are larger than {MAX_FILE_BYTES // 2**20} MiB, the most cemrs reads")
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise FoilError(f"stdin: the foils are not UTF-8 text (byte {exc.start})") from None
    else:
        text = read_text(path, "foils file")
    lines = [FoilLine(n, ln.strip()) for n, ln in enumerate(text.splitlines(), 1)]
    foils = [f for f in lines if f.text and not f.text.startswith("#")]
    if not foils:
        raise FoilError(f"{'stdin' if path == '-' else path}: no foil in it (one per line; '#' starts a comment)")
    return foils


def parse_foil_line(text: str, domain: Domain) -> list[Question]:
    """The questions of one line, in order: JSON when it starts with ``{`` or ``[``, else the
    CLI's syntax with ';' between questions. Names are resolved as ``--foil`` resolves them
    (case-insensitively, with a did-you-mean), whichever form the line uses."""
    from cemrs_core.app.pipeline import check_size
    from cemrs_core.model.questions import parse_question

    if text[0] in "[{":
        items, many = _json_items(text)
        questions = [parse_question(item if isinstance(item, str) else _short(item, n if many else None), domain)
                     for n, item in enumerate(items, 1)]
    else:
        questions = [parse_question(part, domain) for part in text.split(";") if part.strip()]
    if not questions:
        raise FoilError("no question on the line")
    check_size(questions)
    return questions


def _json_items(text: str) -> tuple[list[Any], bool]:
    """The line's questions, and whether it was an array of them."""
    from cemrs_core.base.safeio import load_json

    try:
        data = load_json(text, "the line")
    except CemrsError as exc:  # the line is the whole text: its column is all that places the fault
        raise FoilError(str(exc).removeprefix("the line: ").replace(" at line 1, column ", " at column ")) from None
    items = data if isinstance(data, list) else [data]
    for item in items:
        if not isinstance(item, str | dict):
            raise FoilError(f"a question is a JSON object or a string, not {json.dumps(item)[:60]}")
    return items, isinstance(data, list)


def _short(item: dict[str, Any], index: int | None) -> str:
    """A JSON question (the ``foil`` entries of ``cemrs explain --format json``) in its
    short form, so that its names are checked as a typed foil's are."""
    from cemrs_core.model.questions import Question, short_form

    try:
        question: Question = TypeAdapter(Question).validate_python(item)
    except ValidationError as exc:
        which = "the JSON question" if index is None else f"JSON question {index}"
        raise FoilError(f"{which}: {_wrong(exc)}; {KINDS}") from None
    return short_form(question)


KINDS = "kinds: why_not, why (robot, task), instead (task, replaced, by), order (first, second)"


def _wrong(exc: ValidationError) -> str:
    """What is wrong with a JSON question, in the words of its fields."""
    first = exc.errors()[0]
    field, kind = str(first["loc"][-1]) if first["loc"] else "", first["type"]
    if kind == "union_tag_not_found":
        return "it has no 'kind'"
    if kind == "union_tag_invalid":
        return f"unknown kind {json.dumps(first['input'].get('kind'))}"
    if kind == "missing":
        return f"it has no '{field}'"
    if kind == "extra_forbidden":
        return f"'{field}' is not a field of its kind"
    return f"'{field}': {first['msg']}" if field else str(first["msg"])


def explain_batch(cc: CommandContext, scenario: str, path: str) -> None:
    """Read every foil, plan S once, then answer each foil in turn, one JSON line each."""
    from cemrs_core.app.output import explain_json
    from cemrs_core.app.pipeline import require_feasible
    from cemrs_core.app.sources import open_scenario
    from cemrs_core.cli.commands import verified

    s, plugins = cc.settings, cc.plugins
    if "format" in cc.given and s.format != "json":
        raise click.UsageError("--foils answers in JSON Lines: leave out --format text")
    foils = read_foil_lines(path)
    domain = open_scenario(scenario, plugins)
    asked: list[list[Question] | FoilError] = []
    for foil in foils:  # before planning, as --foil: a typo costs no planning
        try:
            asked.append(parse_foil_line(foil.text, domain))
        except FoilError as exc:
            asked.append(exc)
    work = cc.pipeline(explainer=True)
    system = work.plan(domain)
    require_feasible(system)  # else no foil has a plan to be contrasted with: one error for the run
    failed: list[int] = []
    for foil, questions in zip(foils, asked, strict=True):
        try:
            if isinstance(questions, FoilError):
                raise questions
            result = work.explain(domain, system, questions)
            checked = verified(domain, system, result, s.threshold) if s.verify else {}
            doc = {**explain_json(scenario, work.planner_name, s.threshold, result, s.no_timings), **checked}
        except CemrsError as exc:
            failed.append(foil.line)
            doc = {"scenario": scenario, "line": foil.line, "input": foil.text, "error": " ".join(str(exc).split())}
        click.echo(json.dumps(doc, allow_nan=False))  # click flushes each line: answers appear as they come
    if failed:
        shown = ", ".join(map(str, failed[:10])) + (", ..." if len(failed) > 10 else "")
        raise CemrsError(f"{len(failed)} of {len(foils)} foils failed (line{'s' if len(failed) > 1 else ''} "
                         f"{shown}); their lines on stdout carry the error")
