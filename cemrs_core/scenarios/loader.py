"""Reading and writing scenario files (format 1: YAML or JSON).

Every failure is a ``ScenarioError`` with one line naming the file, the entry and the
problem; a requirement the whole team cannot meet is a warning, not an error.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from cemrs_core.base.errors import ScenarioError
from cemrs_core.base.safeio import check_path, load_json, load_yaml, read_text, shown, write_atomic
from cemrs_core.model.domain import Domain
from cemrs_core.model.rules import unmeetable
from cemrs_core.model.truth import Truth, parse_truth
from cemrs_core.scenarios.catalog import builtin_names, builtin_path

log = logging.getLogger("cemrs")

SUFFIXES = (".yaml", ".yml", ".json")


def _format_loc(loc: tuple[Any, ...], data: Any) -> str:
    """robots[2] (dumptruck1).start, from pydantic's location tuple."""
    out = ""
    node = data
    for part in loc:
        if isinstance(part, int):
            entry = node[part] if isinstance(node, list) and part < len(node) else None
            name = entry.get("name") if isinstance(entry, dict) else None
            out += f"[{part}]" + (f" ({name})" if name else "")
        elif part in ("PolygonObstacle", "RectObstacle", "function-after[_check(), Domain]"):
            continue
        else:
            out += ("." if out else "") + str(part)
        try:
            node = node[part]
        except (KeyError, IndexError, TypeError):
            node = None
    return out


def parse_scenario(data: Any, source: str, base_dir: str | Path | None = None) -> Domain:
    """Validate already-parsed data as a format-1 domain (a ``truth:`` block is ignored).

    ``base_dir`` is the folder relative paths in the scenario (a grid map) start from."""
    return parse_with_truth(data, source, base_dir)[0]


def parse_with_truth(data: Any, source: str, base_dir: str | Path | None = None) -> tuple[Domain, Truth | None]:
    """The domain, and the true values of its injected errors when the file has them."""
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: a scenario must be a mapping, got {type(data).__name__}")
    raw_truth = data.get("truth")
    data = {k: v for k, v in data.items() if k != "truth"}
    fmt = data.get("format")
    if fmt != 1 or isinstance(fmt, bool):
        raise ScenarioError(f"{source}: format: expected 1, got {repr(fmt)[:40]}")
    try:
        context = {"base_dir": Path(base_dir)} if base_dir is not None else None
        domain = Domain.model_validate(data, context=context)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = _format_loc(tuple(err["loc"]), data)
        msg = err["msg"].removeprefix("Value error, ")
        if err["type"] == "extra_forbidden":
            msg = "unknown key"
        more = f" (and {exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
        raise ScenarioError(f"{source}: {loc + ': ' if loc else ''}{msg}{more}") from None
    for task, trait, required, total in unmeetable(domain):
        log.warning(
            "%s: task %s requires %s %g but the whole team provides %g; plans will be infeasible",
            source, task, trait, required, total,
        )
    return domain, (parse_truth(raw_truth, domain, source) if raw_truth is not None else None)


def load_scenario(ref: str | Path) -> Domain:
    """Load a scenario from a path, or a built-in scenario by name."""
    return load_with_truth(ref)[0]


def load_with_truth(ref: str | Path) -> tuple[Domain, Truth | None]:
    """Load a scenario and its ``truth:`` block (None when it has none)."""
    check_path(ref, "scenario")
    path = Path(ref)
    if not path.exists():
        if isinstance(ref, str) and ref in builtin_names():
            path = builtin_path(ref)
        else:
            raise ScenarioError(
                f"{shown(ref)}: no such file or built-in scenario; built-in: {', '.join(builtin_names())}"
            )
    if path.is_dir():
        raise ScenarioError(f"{shown(path)}: is a directory, not a scenario file")
    if path.suffix.lower() not in SUFFIXES:
        raise ScenarioError(f"{shown(path)}: unsupported file type '{path.suffix[:20]}'; use .yaml, .yml or .json")
    text = read_text(path, "scenario")
    data = load_json(text, str(path)) if path.suffix.lower() == ".json" else load_yaml(text, str(path))
    return parse_with_truth(data, str(path), path.parent)


def _tidy(value: Any) -> Any:
    """Whole floats as ints (600 rather than 600.0), recursively."""
    if isinstance(value, float) and value.is_integer():
        return int(value)
    if isinstance(value, dict):
        return {k: _tidy(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_tidy(v) for v in value]
    return value


def scenario_data(domain: Domain, base_dir: str | Path | None = None) -> dict[str, Any]:
    """The domain as format-1 data: defaults left out, so saved files stay readable.

    A grid map's path is written relative to ``base_dir`` (the folder of the file being
    written), or absolute without one."""
    context = {"base_dir": Path(base_dir)} if base_dir is not None else None
    data = _tidy(domain.model_dump(mode="json", exclude_defaults=True, context=context))
    data = {"format": 1, **{k: v for k, v in data.items() if k != "format"}}
    data.setdefault("name", domain.name)
    for rt in data.get("robot_types", {}).values():
        rt.setdefault("traits", {})
    return data


def scenario_yaml(domain: Domain, base_dir: Path | None = None, truth: Truth | None = None) -> str:
    """Format 1 as YAML text, flow style for short lists so points stay on one line."""
    data = scenario_data(domain, base_dir)
    if truth is not None:
        data["truth"] = truth.to_data(domain)
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)


def save_scenario(domain: Domain, path: str | Path, truth: Truth | None = None, force: bool = True) -> None:
    """Write format 1 back (YAML, or JSON for a .json path), with a ``truth:`` block if given,
    atomically; with ``force=False`` an existing file is an error, never replaced."""
    path = Path(path)
    if path.suffix.lower() == ".json":
        data = scenario_data(domain, path.parent)
        if truth is not None:
            data["truth"] = truth.to_data(domain)
        text = json.dumps(data, indent=2) + "\n"
    else:
        text = scenario_yaml(domain, path.parent, truth)
    write_atomic(path, text, force)  # never a half-written scenario, never one lost
