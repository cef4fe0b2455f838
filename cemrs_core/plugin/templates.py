"""Rendering explanations from a template pack with jinja2.

A pack is a folder of ``NAME.j2`` templates shipped as package data; ``override_dir``
lets a user replace single templates of it (``--template-dir``). Templates receive
structured values (factors, solutions, the domain), never pre-formatted text.

Templates mark each value of D they show with the ``d(path, text)`` global
(``{{ d("robot_types.firetruck.speed", "21 m/s") }}``). It wraps the text in private-use
markers (U+E000 path U+E001 text U+E002); ``render_segments`` splits the result into plain
text (exactly what ``render`` returns, the terminal's text) and segments, so a second
renderer (the console) can make each marked value a chip that opens its entry.
"""

from __future__ import annotations

import math
import re
from collections.abc import MutableMapping
from pathlib import Path
from types import TracebackType
from typing import Any

import jinja2

from cemrs_core.base.errors import PluginError
from cemrs_core.model.explanation import Segment
from cemrs_core.plugin.descriptors import TemplatePackSpec
from cemrs_core.plugin.protocols import Renderer

OPEN, MID, CLOSE = "\ue000", "\ue001", "\ue002"
_MARKERS = re.compile(f"[{OPEN}{MID}{CLOSE}]")
_MARKED = re.compile(f"{OPEN}([^{OPEN}{MID}{CLOSE}]*){MID}([^{OPEN}{MID}{CLOSE}]*){CLOSE}")


def _minutes(seconds: float) -> str:
    return f"{seconds / 60:.2f}"


def _percent(change: float) -> str:
    if math.isinf(change):
        return "inf"
    return f"{abs(change) * 100:.0f}%"


def _vector(values: Any) -> str:
    return "[" + ", ".join(f"{float(v):g}" for v in values) + "]"


FILTERS = {"minutes": _minutes, "percent": _percent, "vector": _vector}


def d(path: str, text: str) -> str:
    """A value of D as a template shows it, marked with its entry path (a jinja global).

    Markers inside ``text`` or ``path`` are dropped, so a value marked twice keeps its
    outer entry and the split never sees an odd marker.
    """
    return f"{OPEN}{_unmarked(str(path))}{MID}{_unmarked(str(text))}{CLOSE}"


def _unmarked(marked: str) -> str:
    return _MARKERS.sub("", _MARKED.sub(r"\2", marked))


def split_marked(marked: str) -> tuple[str, list[Segment]]:
    """Plain text (no marker left) and its segments, whose texts joined are that text."""
    segments: list[Segment] = []

    def plain(part: str) -> None:
        part = _MARKERS.sub("", part)  # a stray marker never reaches the text
        if not part:
            return
        if segments and segments[-1].entry is None:
            segments[-1] = Segment(text=segments[-1].text + part)
        else:
            segments.append(Segment(text=part))

    at = 0
    for m in _MARKED.finditer(marked):
        plain(marked[at:m.start()])
        path, text = m.group(1), m.group(2)
        if text and path:
            segments.append(Segment(text=text, entry=path))
        else:
            plain(text)
        at = m.end()
    plain(marked[at:])
    return "".join(s.text for s in segments), segments


def render_segments(renderer: Renderer, template: str, **values: Any) -> tuple[str, list[Segment]]:
    """``renderer.render_segments`` when it has one; else its plain text as one segment."""
    split = getattr(renderer, "render_segments", None)
    if callable(split):
        text, segments = split(template, **values)
        return str(text), list(segments)
    text = renderer.render(template, **values)
    return text, [Segment(text=text)] if text else []


class JinjaRenderer:
    """Renders the templates of one pack; every failure names the pack and template."""

    def __init__(self, pack: TemplatePackSpec, override_dir: Path | None = None,
                 fallback: TemplatePackSpec | None = None) -> None:
        self.name = pack.name
        self._override = override_dir
        loaders: list[jinja2.BaseLoader] = []
        if override_dir is not None:
            if not override_dir.is_dir():
                raise PluginError(f"template directory '{override_dir}' does not exist")
            loaders.append(jinja2.FileSystemLoader(str(override_dir)))
        # the chosen pack first; an explainer's own pack words what the chosen one lacks
        for source in (pack, fallback) if fallback is not None and fallback != pack else (pack,):
            try:
                loaders.append(jinja2.PackageLoader(source.package, source.directory))
            except (ValueError, ModuleNotFoundError) as exc:
                where = f"{source.package}/{source.directory}"
                raise PluginError(f"template pack '{source.name}': cannot open {where}: {exc}") from None
        self._loader = _NamingLoader(loaders)
        self._env = jinja2.Environment(
            loader=self._loader,
            undefined=jinja2.StrictUndefined,
            trim_blocks=True,
            lstrip_blocks=True,
            keep_trailing_newline=False,
            autoescape=False,
        )
        self._env.filters.update(FILTERS)
        self._env.globals["d"] = d

    def has(self, template: str) -> bool:
        try:
            self._env.get_template(f"{template}.j2")
        except jinja2.TemplateNotFound:
            return False
        return True

    def render(self, template: str, **values: Any) -> str:
        """The plain text: every value marked with ``d()`` as its text alone."""
        return self.render_segments(template, **values)[0]

    def render_segments(self, template: str, **values: Any) -> tuple[str, list[Segment]]:
        """The plain text and its segments (``split_marked``) from one render."""
        return split_marked(self._render_marked(template, **values).rstrip("\n"))

    def _render_marked(self, template: str, **values: Any) -> str:
        try:
            return self._env.get_template(f"{template}.j2").render(**values)
        except jinja2.TemplateNotFound as exc:
            missing = _stem(exc.name if isinstance(exc.name, str) else None) or template
            via = f" (included from '{template}')" if missing != template else ""
            raise PluginError(f"template pack '{self.name}' has no template '{missing}'{via}") from None
        except jinja2.TemplateSyntaxError as exc:
            where = self._where(exc, _stem(exc.name) or template, exc.lineno)
            raise PluginError(f"template pack '{self.name}', template {where}: {exc.message}") from None
        except jinja2.TemplateError as exc:
            raise PluginError(f"template pack '{self.name}', template {self._where(exc, template)}: {exc}") from None
        except Exception as exc:  # a filter or value misused inside a template: still the pack's fault
            raise PluginError(f"template pack '{self.name}', template {self._where(exc, template)}: "
                              f"{type(exc).__name__}: {exc}") from None

    def _where(self, exc: BaseException, template: str, line: int | None = None) -> str:
        """The template a render failed in and its line (when the error names none, the
        innermost template frame's), then the line that included, imported or called
        into it: a macro file's error is the macro file's, and the call is where to look next."""
        frames = self._frames(exc)
        if line is None and frames:
            template, line = frames[-1]
        where = self._named(template) + (f" line {line}" if line is not None else "")
        caller = next((f for f in reversed(frames) if f[0] != template), None)
        return f"{where}, from '{caller[0]}' line {caller[1]}" if caller is not None else where

    def _frames(self, exc: BaseException) -> list[tuple[str, int]]:
        return [(self._loader.name_of(f), n) for f, n in _template_frames(exc.__traceback__)]

    def _named(self, template: str) -> str:
        """'NAME', or 'NAME' (DIR/NAME.j2 from --template-dir) when the override folder holds it."""
        own = self._override / f"{template}.j2" if self._override is not None else None
        return f"'{template}' ({own} from --template-dir)" if own is not None and own.is_file() else f"'{template}'"


def _stem(name: str | None) -> str | None:
    return name.removesuffix(".j2") if name else None


class _NamingLoader(jinja2.ChoiceLoader):
    """The pack's loaders, remembering each loaded file's template name: a traceback names
    files, and an error names templates (``paper/cemrs_lead``, not a path)."""

    def __init__(self, loaders: list[jinja2.BaseLoader]) -> None:
        super().__init__(loaders)
        self._names: dict[str, str] = {}

    def load(self, environment: jinja2.Environment, name: str,
             globals: MutableMapping[str, Any] | None = None) -> jinja2.Template:
        template = super().load(environment, name, globals)
        if template.filename is not None:
            self._names[template.filename] = name
        return template

    def name_of(self, filename: str) -> str:
        return _stem(self._names.get(filename)) or Path(filename).stem


def _template_frames(tb: TracebackType | None) -> list[tuple[str, int]]:
    """(file, line) of each template frame in a rendering traceback, outermost first
    (jinja2 rewrites its frames to point at the .j2 files' lines)."""
    frames = []
    while tb is not None:
        filename = tb.tb_frame.f_code.co_filename
        if filename.endswith(".j2"):
            frames.append((filename, tb.tb_lineno))
        tb = tb.tb_next
    return frames
