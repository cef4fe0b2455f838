"""The page's labels in a template pack's words.

A pack's ``console_labels.j2`` renders a flat YAML mapping ``key: text``; a text may hold
``{name}`` placeholders the page fills in. The English pack is the one source of every key:
what the chosen pack lacks keeps the English text (as the renderer falls back to the
explainer's pack for a missing template), and a chosen pack whose template is broken gives
one line naming the pack and the template while the page goes on in English.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from cemrs_console.errors import one_line
from cemrs_core.app import Plugins
from cemrs_core.plugin import CemrsError

ENGLISH = "en"
TEMPLATE = "console_labels"
_PLACEHOLDER = re.compile(r"\{(\w+)\}")


def labels(plugins: Plugins, pack: str, template_dir: Path | None = None) -> dict[str, Any]:
    """The labels for ``pack`` (an unknown pack is a CemrsError): ``labels`` has every key of
    the English pack, ``missing`` the keys worded in English for want of the pack's own,
    ``problems`` one line for each thing of the pack's template that was refused."""
    plugins.template_pack(pack)
    english, problems = _read(plugins, ENGLISH, None)
    words: dict[str, str] = dict(english)
    if pack != ENGLISH or template_dir is not None:
        own, refused = _read(plugins, pack, template_dir)
        problems += refused
        where = f"template pack '{pack}', template '{TEMPLATE}'"
        unknown = sorted(k for k in own if k not in english)
        if unknown and english:
            problems.append(f"{where}: keys the English pack does not have, ignored: {', '.join(unknown)}")
        odd = sorted(k for k in own if k in english and not _fills(own[k], english[k]))
        if odd:
            problems.append(f"{where}: placeholders the English text does not have, so English is used for: "
                            f"{', '.join(odd)}")
        words.update({k: v for k, v in own.items() if k in english and k not in odd})
        missing = sorted(k for k in english if k not in own or k in odd)
    else:
        missing = []
    return {"pack": pack, "labels": words, "missing": missing, "problems": problems}


def _fills(text: str, english: str) -> bool:
    """Whether every placeholder of ``text`` is one the page fills for this key."""
    return set(_PLACEHOLDER.findall(text)) <= set(_PLACEHOLDER.findall(english))


def _read(plugins: Plugins, pack: str, template_dir: Path | None) -> tuple[dict[str, str], list[str]]:
    """One pack's mapping (empty when it has no such template), or nothing and why."""
    where = f"template pack '{pack}', template '{TEMPLATE}'"
    try:
        renderer = plugins.renderer(pack, template_dir)
        try:
            present = renderer.has(TEMPLATE)
        except Exception:  # a template that does not compile: render() words why, with its line
            present = True
        if not present:
            return {}, []
        text = renderer.render(TEMPLATE)
    except CemrsError as exc:  # the renderer's message names the pack, template and line
        return {}, [one_line(exc)]
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f" line {mark.line + 1}" if mark is not None else ""
        reason = getattr(exc, "problem", None) or type(exc).__name__
        return {}, [f"{where}: not a YAML mapping of key: text (the rendered text{line}: {reason}; "
                    "a text that starts with { or holds ': ' needs quotes)"]
    if data is None:
        return {}, []
    if not isinstance(data, dict):
        return {}, [f"{where}: renders a {type(data).__name__}, not a mapping of key: text"]
    for key, value in data.items():
        if not isinstance(key, str):
            return {}, [f"{where}: the key {key!r} is not a text"]
        if not isinstance(value, str):
            return {}, [f"{where}: '{key}' is {value!r}, not a text (put it in quotes)"]
    return data, []
