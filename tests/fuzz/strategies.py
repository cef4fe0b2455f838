"""Hypothesis strategies: scenario documents (valid and mutated), foil strings, option values.

Each ``check_*`` runs one generated input through ``cemrs`` and returns the verdict, so
the tests assert it and the census (``census.py``) counts it.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

import yaml
from cases import TINY, tiny, write
from fuzzkit import Outcome, verdict
from fuzzkit import run as _run
from hypothesis import strategies as st

LONG = os.environ.get("CEMRS_FUZZ") == "long"


def examples(n: int) -> int:
    """n examples in ``make test``; twenty times as many in ``make fuzz``."""
    return n * 20 if LONG else n


HOSTILE: st.SearchStrategy[Any] = st.one_of(
    st.booleans(), st.none(),
    st.sampled_from([float("nan"), float("inf"), -float("inf"), 1e308, -1e308, 1e-308, 0, -1, 10**30,
                     "2", "yes", "no", "\u0663", "1_0", "", " ", "x" * 300, [], {}, [1], {"a": 1}]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**20), max_value=10**20),
    st.text(max_size=12),
)

# (path, a strategy for a value that keeps the scenario meaningful)
_FREE_X = st.floats(0, 39, allow_nan=False)  # left of the obstacle: always free
VALID: list[tuple[str, st.SearchStrategy[Any]]] = [
    ("robot_types.truck.speed", st.floats(0.001, 10_000)),
    ("robot_types.arm.speed", st.integers(1, 100)),
    ("robot_types.truck.traits.capacity", st.floats(0, 1e9)),
    ("robot_types.arm.aerial", st.booleans()),
    ("tasks.0.duration", st.floats(0, 1e7)),
    ("tasks.1.requires.arm", st.floats(0, 2)),
    ("robots.0.start", st.tuples(_FREE_X, _FREE_X).map(list)),
    ("tasks.1.origin", st.tuples(_FREE_X, _FREE_X).map(list)),
    ("map.bounds", st.tuples(st.floats(-1e7, 0), st.floats(-1e7, 0), st.floats(100, 1e7),
                             st.floats(100, 1e7)).map(list)),
]
PATHS = [p for p, _ in VALID] + ["format", "name", "traits", "traits.0", "map", "map.obstacles.0.rect",
                                 "map.obstacles.0.rect.2", "robots.1.name", "robots.1.type", "tasks.0.name",
                                 "tasks.0.destination", "tasks.0.destination.1", "precedence", "precedence.0.1",
                                 "map.free", "robots", "tasks"]


def _set(doc: dict[str, Any], path: str, value: Any) -> None:
    node: Any = doc
    keys = [int(k) if k.isdigit() else k for k in path.split(".")]
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value


@st.composite
def scenario_docs(draw: st.DrawFn) -> tuple[dict[str, Any], str | None]:
    """A scenario: tiny with valid edits, then maybe one hostile value (and its path)."""
    doc = tiny()
    for path, values in draw(st.lists(st.sampled_from(VALID), max_size=3)):
        _set(doc, path, draw(values))
    if draw(st.booleans()):
        return doc, None
    path = draw(st.sampled_from(PATHS))
    _set(doc, path, draw(HOSTILE))
    return doc, path


@st.composite
def scenario_texts(draw: st.DrawFn) -> str:
    """YAML text with one line cut, doubled or replaced: duplicate keys, tags, odd scalars."""
    lines = yaml.safe_dump(TINY, sort_keys=False).splitlines()
    i = draw(st.integers(0, len(lines) - 1))
    how = draw(st.sampled_from(["cut", "double", "tag", "scalar", "nest"]))
    if how == "cut":
        del lines[i]
    elif how == "double":
        lines.insert(i, lines[i])
    elif how == "tag":
        lines[i] = lines[i].replace(": ", ": " + draw(st.sampled_from(["!!float ", "!!int ", "!!binary ", "!!str ",
                                                                        "!!python/object "])), 1)
    elif how == "scalar":
        lines[i] = lines[i].split(":")[0] + ": " + draw(st.sampled_from(
            ["1_000", "0x1f", "1:30", ".nan", "-.inf", "1e999", "yes", "~", "'3'", "0o17", "1e-400"]))
    else:
        lines[i] = lines[i].split(":")[0] + ": " + "[" * 2000 + "]" * 2000
    return "\n".join(lines) + "\n"


NAMES = ["truck1", "arm1", "A", "B", "TRUCK1", "a", "C", "truck", "", "arm1 arm1"]
FOIL = st.one_of(
    st.builds(lambda r, op, t: f"{r} {op} {t}", st.sampled_from(NAMES), st.sampled_from(["->", "-/->", "<", "=>"]),
              st.sampled_from(NAMES)),
    st.builds(lambda t, a, b: f"{t}: {a} => {b}", st.sampled_from(NAMES), st.sampled_from(NAMES),
              st.sampled_from(NAMES)),
    st.builds(lambda r, t: f"why is {r} not assigned to {t}?", st.sampled_from(NAMES), st.sampled_from(NAMES)),
    st.text(max_size=20),
)

ITAGS_KEYS = ["w_apr", "w_nsq", "node_budget", "goal_nodes", "time_limit", "default_plan_effort",
              "default_plan_solver", "scheduler_time_limit", "scheduler_resolution", "motion_time_limit",
              "motion_restarts", "raster_cells", "roadmap_milestones", "bogus"]
OPTION_VALUES = st.one_of(st.sampled_from(["nan", "inf", "-inf", "1e308", "1e-308", "0", "-1", "true", "yes", "",
                                           "10000000000000000000000", "1_0", "\u0663", "0.5", "3", "2"]),
                          st.floats().map(repr), st.integers(-(10**12), 10**12).map(str))
GLOBAL_OPTIONS = st.one_of(
    st.tuples(st.just("--planner-opt"), st.builds(lambda k, v: f"{k}={v}", st.sampled_from(ITAGS_KEYS),
                                                  OPTION_VALUES)),
    st.tuples(st.just("-Z"), OPTION_VALUES),
    st.tuples(st.just("--seed"), OPTION_VALUES),
    st.tuples(st.sampled_from(["--planner", "--explainer", "--templates", "--format"]),
              st.sampled_from(["itags", "cmaoe", "en", "json", "", "nope"])),
)


LAST: list[Outcome] = []  # the latest outcome, for the census to show


def run(args: list[str]) -> Outcome:
    outcome = _run(args, timeout=120.0)
    LAST[:] = [outcome]
    return outcome


def _folder() -> Path:
    return Path(tempfile.mkdtemp(prefix="cemrs-fuzz-"))


def check_doc(doc: dict[str, Any], path: str | None) -> str:
    target = write(_folder(), doc)
    o = run(["--format", "json", "plan", str(target)])
    if o.code == 2 and path is not None:
        # The line names the entry: the last word of the path that was changed, or, for a
        # changed name, the entry that still refers to the old one ("precedence[0] [A, B]:
        # unknown task 'A'" after tasks.0.name changed).
        last = next((k for k in reversed(path.split(".")) if not k.isdigit()), path)
        found = verdict(o, names=(last,) if last not in ("robots", "tasks", "traits", "map") else ())
        value = _value_at(tiny(), path)  # the name the documents start from
        if found == "words" and last == "name" and isinstance(value, str) and value.strip():
            return verdict(o, names=(f"'{value.strip()}'",))
        return found
    return verdict(o)


def _value_at(doc: Any, path: str) -> Any:
    node = doc
    for key in path.split("."):
        try:
            node = node[int(key)] if key.isdigit() and isinstance(node, list) else node[key]
        except (KeyError, IndexError, TypeError):
            return None
    return node


def check_text(text: str) -> str:
    target = _folder() / "s.yaml"
    target.write_text(text)
    return verdict(run(["plan", str(target)]))


def check_foils(foils: list[str], explainer: str) -> str:
    target = write(_folder(), tiny())
    args = ["--explainer", explainer, "explain", str(target)]
    for f in foils:
        args += ["--foil", f]
    return verdict(run(args))


def check_options(options: list[tuple[str, str]]) -> str:
    target = write(_folder(), tiny())
    args = [a for pair in options for a in pair]
    return verdict(run([*args, "plan", str(target)]))
