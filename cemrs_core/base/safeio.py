"""Reading and writing files a user names, safely.

Only regular files are read (a FIFO is opened non-blocking and refused, so it never
blocks), every read is bounded, YAML and JSON are parsed strictly (duplicate keys, odd
number forms and deep nesting are errors with the line) and every write goes to a
temporary file renamed into place, never over an existing file without ``force``.
Every failure is one line naming the file.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import yaml

from cemrs_core.base.errors import CemrsError, ScenarioError
from cemrs_core.base.limits import MAX_DEPTH, MAX_DIGITS, MAX_FILE_BYTES, MAX_PATH, MAX_VALUES


class OutputError(CemrsError):
    """A file cannot be written where the user asked."""


def shown(path: str | Path) -> str:
    """A path as an error line shows it: an over-long one cut in the middle."""
    text = str(path)
    return text if len(text) <= 120 else f"{text[:60]}...{text[-40:]} ({len(text)} characters)"


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def check_path(path: str | Path, what: str) -> None:
    text = str(path)
    if not text:
        raise ScenarioError(f"the {what} path is empty")
    if len(text) > MAX_PATH or any(len(part) > 255 for part in Path(text).parts):
        raise ScenarioError(f"{shown(path)}: the path of the {what} is too long (at most {MAX_PATH} characters, "
                            "255 per name)")


def read_bytes(path: str | Path, what: str, limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes, else one ScenarioError line."""
    check_path(path, what)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise ScenarioError(f"{shown(path)}: {what} not found (no such file)") from None
    except OSError as exc:
        raise ScenarioError(f"{shown(path)}: cannot read the {what}: {exc.strerror or exc}") from None
    mode = os.fstat(fd).st_mode  # before fdopen, which refuses a directory with its own error
    if not stat.S_ISREG(mode):
        os.close(fd)
        raise ScenarioError(f"{shown(path)}: is {_kind(mode)}; the {what} must be a regular file")
    with os.fdopen(fd, "rb") as f:
        try:
            data = f.read(limit + 1)
        except OSError as exc:
            raise ScenarioError(f"{shown(path)}: cannot read the {what}: {exc.strerror or exc}") from None
    if len(data) > limit:
        raise ScenarioError(f"{shown(path)}: the {what} is larger than {limit // 2**20} MiB, the most cemrs reads")
    return data


def read_text(path: str | Path, what: str, limit: int = MAX_FILE_BYTES) -> str:
    try:
        return read_bytes(path, what, limit).decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{shown(path)}: the {what} is not UTF-8 text (byte {exc.start})") from None


# --- strict YAML ------------------------------------------------------------------------
_DECIMAL = re.compile(r"^[-+]?(0|[1-9][0-9]*)$")


class StrictLoader(yaml.SafeLoader):
    """SafeLoader refusing duplicate keys, deep nesting and numbers not in plain decimal
    (``1_0``, ``0x1f``, ``1:30``), each with the line."""

    _depth = 0
    _root: Any = None

    def construct_document(self, node: Any) -> Any:
        self._root = node  # to name the entry of a refused value
        return super().construct_document(node)

    def entry(self, target: Any) -> str:
        """Where ``target`` sits in the document, ``robot_types.truck.speed`` or
        ``robots[2].start[0]`` ('' at the top)."""
        todo: list[tuple[Any, str]] = [(self._root, "")]
        while todo:
            node, path = todo.pop()
            if node is target:
                return path
            if isinstance(node, yaml.MappingNode):
                todo += [(v, f"{path}.{k.value}" if path else str(k.value)) for k, v in node.value
                         if isinstance(k, yaml.ScalarNode)]
            elif isinstance(node, yaml.SequenceNode):
                todo += [(v, f"{path}[{i}]") for i, v in enumerate(node.value)]
        return ""

    def _refuse(self, node: Any, problem: str) -> yaml.constructor.ConstructorError:
        where = self.entry(node)
        return yaml.constructor.ConstructorError(None, None, f"{where}: {problem}" if where else problem,
                                                 node.start_mark)

    def compose_node(self, parent: Any, index: Any) -> Any:
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise yaml.constructor.ConstructorError(
                    None, None, f"nested deeper than {MAX_DEPTH} levels", self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node: Any, deep: bool = False) -> Any:
        seen: dict[Any, int] = {}
        if isinstance(node, yaml.MappingNode):
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=True)
                if isinstance(key, list | dict | set):
                    continue  # the base class reports an unhashable key
                if key in seen:
                    raise yaml.constructor.ConstructorError(
                        None, None, f"duplicate key '{key}' (first at line {seen[key]})", key_node.start_mark)
                seen[key] = key_node.start_mark.line + 1
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node: Any) -> int:
        text = str(self.construct_scalar(node))
        if not _DECIMAL.match(text) or len(text.lstrip("+-")) > MAX_DIGITS:
            raise self._refuse(node, f"integer {text[:40]!r}: write integers in plain decimal, "
                                     f"at most {MAX_DIGITS} digits")
        return int(text)

    def construct_yaml_float(self, node: Any) -> float:
        text = str(self.construct_scalar(node))
        if "_" in text or ":" in text:
            raise self._refuse(node, f"number {text[:40]!r}: write numbers without '_' or ':'")
        try:
            return float(super().construct_yaml_float(node))
        except ValueError:
            raise self._refuse(node, f"{text[:40]!r} is not a number") from None


StrictLoader.add_constructor("tag:yaml.org,2002:int", StrictLoader.construct_yaml_int)
StrictLoader.add_constructor("tag:yaml.org,2002:float", StrictLoader.construct_yaml_float)


def load_yaml(text: str, source: str) -> Any:
    try:
        data = yaml.load(text, Loader=StrictLoader)  # noqa: S506 - a SafeLoader
    except RecursionError:
        raise ScenarioError(f"{source}: not valid YAML: nested deeper than {MAX_DEPTH} levels") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        raise ScenarioError(f"{source}: not valid YAML{where}: {getattr(exc, 'problem', None) or exc}") from None
    check_size(data, source)
    return data


# --- strict JSON ------------------------------------------------------------------------
class _Duplicate(Exception):
    def __init__(self, key: str) -> None:
        self.key = key


def _pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise _Duplicate(key)
        out[key] = value
    return out


def _int(text: str) -> int:
    if len(text.lstrip("-")) > MAX_DIGITS:
        raise ValueError(f"integer of {len(text)} digits (at most {MAX_DIGITS})")
    return int(text)


_LONG_INT = re.compile(r'(?:"((?:[^"\\]|\\.)*)"\s*:\s*)?-?\d{' + str(MAX_DIGITS + 1) + ",}")


def _long_int_at(text: str) -> str:
    """`` at line N, key 'K'``: where the first over-long integer is (json gives no place)."""
    found = _LONG_INT.search(text)
    if found is None:
        return ""
    line = text.count("\n", 0, found.start()) + 1
    return f" at line {line}" + (f", key '{found.group(1)}'" if found.group(1) is not None else "")


def _constant(text: str) -> float:
    raise ValueError(f"{text} is not a number JSON allows")


def load_json(text: str, source: str) -> Any:
    try:
        data = json.loads(text, object_pairs_hook=_pairs, parse_int=_int, parse_constant=_constant)
    except RecursionError:
        raise ScenarioError(f"{source}: not valid JSON: nested deeper than {MAX_DEPTH} levels") from None
    except _Duplicate as dup:
        line = _second_line(text, dup.key)
        raise ScenarioError(f"{source}: not valid JSON{line}: duplicate key '{dup.key}'") from None
    except json.JSONDecodeError as exc:
        raise ScenarioError(f"{source}: not valid JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}") from None
    except ValueError as exc:
        raise ScenarioError(f"{source}: not valid JSON{_long_int_at(text)}: {exc}") from None
    check_size(data, source)
    return data


def _second_line(text: str, key: str) -> str:
    """The line of the repeated key: its second appearance as a key in the text."""
    hits = [m.start() for m in re.finditer(re.escape(json.dumps(key)) + r"\s*:", text)]
    return f" at line {text.count(chr(10), 0, hits[1]) + 1}" if len(hits) > 1 else ""


def check_size(data: Any, source: str) -> None:
    """At most MAX_DEPTH levels and MAX_VALUES values (YAML aliases counted each use)."""
    stack: list[tuple[Any, int]] = [(data, 1)]
    count = 0
    while stack:
        node, depth = stack.pop()
        count += 1
        if count > MAX_VALUES:
            raise ScenarioError(f"{source}: more than {MAX_VALUES} values; the most cemrs reads")
        if isinstance(node, dict | list):
            if depth > MAX_DEPTH:
                raise ScenarioError(f"{source}: nested deeper than {MAX_DEPTH} levels")
            items = node.values() if isinstance(node, dict) else node
            stack.extend((child, depth + 1) for child in items)


# --- writing ----------------------------------------------------------------------------
def check_target(path: str | Path, force: bool) -> Path:
    """Refuse, before any work, a target that cannot or must not be written."""
    path = Path(path)
    try:
        check_path(path, "output")
    except ScenarioError as exc:
        raise OutputError(str(exc)) from None
    parent = path.parent
    if not parent.is_dir():
        raise OutputError(f"{shown(path)}: cannot write: the folder {shown(parent)} does not exist")
    if path.is_dir():
        raise OutputError(f"{shown(path)}: is a directory; give a file name to write")
    if path.exists() and not force:
        raise OutputError(f"{shown(path)} exists; give --force to overwrite it")
    return path


def write_atomic(path: str | Path, data: str | bytes, force: bool = False) -> None:
    """Write through a temporary file in the same folder, renamed into place, so a reader
    never sees half a file; without ``force`` an existing file is never replaced."""
    path = check_target(path, force)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(raw)
            f.flush()
            os.fsync(f.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 is not what a saved file should have
        if force:
            os.replace(tmp, path)
        else:
            _link(tmp, path)
    except FileExistsError:
        os.unlink(tmp)
        raise OutputError(f"{shown(path)} exists; give --force to overwrite it") from None
    except OSError as exc:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise OutputError(f"{shown(path)}: cannot write: {exc.strerror or exc}") from None


def _link(tmp: str, path: Path) -> None:
    """Move ``tmp`` to ``path`` only if nothing is there: a hard link fails if it appeared."""
    try:
        os.link(tmp, path)
    except FileExistsError:
        raise
    except OSError:  # no hard links here (some network or FAT file systems)
        if path.exists():
            raise FileExistsError(str(path)) from None
        os.replace(tmp, path)
        return
    os.unlink(tmp)


@contextlib.contextmanager
def output_folder(path: Path) -> Iterator[None]:
    """Create a command's output folder now (an unwritable place is refused before any run),
    and remove it again if the command then fails with the folder still empty, as a
    scheduler that cannot be reached does."""
    made = not path.exists()
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CemrsError(f"{path}: cannot create: {exc.strerror or exc}") from None
    try:
        yield
    except BaseException:
        if made and path.is_dir() and not any(path.iterdir()):
            path.rmdir()
        raise
