"""MkDocs hooks of the documentation site (``hooks:`` in mkdocs.yml).

The pages link to each example package by its folder (``examples/templates_de``), which a
repository browser shows as a file listing. In the built site a folder has no page, so
``on_files`` generates ``examples/NAME/index.md`` for every folder under ``docs/examples/``
that has no ``index.md`` or ``README.md`` of its own: the package's description (from its
``pyproject.toml``), then each of its source files in a code block; and
``on_page_markdown`` points a link to such a folder at its page. Every other link is left
to MkDocs, so ``mkdocs build --strict`` still fails on every link that does not resolve.

``on_page_markdown`` also puts the template-pack guide's tables of template values in
place of the line ``VALUES``, generated from the explainer's typed views
(``cemrs_explain.values_doc``): a value without a description fails the build.
"""

from __future__ import annotations

import posixpath
import re
import tomllib
from pathlib import Path
from typing import Any

from mkdocs.structure.files import File, Files

EXAMPLES = "examples"
LANGUAGES = {".py": "python", ".toml": "toml", ".j2": "jinja", ".yaml": "yaml", ".yml": "yaml", ".md": "markdown",
             ".txt": "text", ".cfg": "ini"}
SKIP = ("build", "dist", "__pycache__")  # what building or testing a package leaves behind
LINK = re.compile(r"\]\((?P<target>[^()\s#:]+?)/?(?P<anchor>#[^()\s]*)?\)")  # ](folder) or ](folder/)
_folder_pages: dict[str, str] = {}  # example folder (docs-relative) -> the file of its page
VALUES = "<!-- cemrs: the template values' tables, generated from cemrs_explain (mkdocs_hooks.py) -->"


def on_files(files: Files, config: Any) -> Files:
    docs = Path(config["docs_dir"])
    root = docs / EXAMPLES
    if not root.is_dir():
        return files
    for folder in sorted(p for p in root.iterdir() if p.is_dir()):
        uri = folder.relative_to(docs).as_posix()
        own = [n for n in ("index.md", "README.md") if files.get_file_from_path(f"{uri}/{n}") is not None]
        if not own:
            files.append(File.generated(config, f"{uri}/index.md", content=example_page(folder)))
        _folder_pages[uri] = own[0] if own else "index.md"
    return files


def on_page_markdown(markdown: str, page: Any, config: Any, files: Files) -> str:
    """``[text](examples/NAME)`` becomes ``[text](examples/NAME/index.md)`` (or its README.md);
    the line ``VALUES`` becomes the tables of template values."""
    here = posixpath.dirname(page.file.src_uri)
    if VALUES in markdown:
        from cemrs_explain.values_doc import values_markdown  # raises, naming a value left undescribed

        markdown = markdown.replace(VALUES, values_markdown())

    def to_page(match: re.Match[str]) -> str:
        target = match.group("target")
        folder = posixpath.normpath(posixpath.join(here, target))
        if posixpath.splitext(target)[1] or folder not in _folder_pages:
            return match.group(0)
        return f"]({target}/{_folder_pages[folder]}{match.group('anchor') or ''})"

    return LINK.sub(to_page, markdown)


def example_page(folder: Path) -> str:
    """The page of one example package: its name and description, then its files."""
    project: dict[str, Any] = {}
    pyproject = folder / "pyproject.toml"
    if pyproject.is_file():
        project = tomllib.loads(pyproject.read_text(encoding="utf-8")).get("project", {})
    name = project.get("name", folder.name)
    lines = [f"# Example: {name}", ""]
    if project.get("description"):
        lines += [f"{project['description']}.", ""]
    where = f"The package lives in `docs/examples/{folder.name}/` of the repository"
    if pyproject.is_file():
        where += f"; `pip install -e docs/examples/{folder.name}` installs it"
    lines += [f"{where}.", ""]
    for path in source_files(folder):
        rel = path.relative_to(folder).as_posix()
        text = path.read_text(encoding="utf-8")
        fence = "````" if "```" in text else "```"
        lines += [f"## `{rel}`", "", f"{fence}{LANGUAGES.get(path.suffix, 'text')}", text.rstrip("\n"), fence, ""]
    return "\n".join(lines)


def source_files(folder: Path) -> list[Path]:
    """Every text file of the package, build leftovers and hidden files left out."""
    out = []
    for path in sorted(folder.rglob("*")):
        parts = path.relative_to(folder).parts
        if not path.is_file() or path.suffix not in LANGUAGES:
            continue
        if any(p in SKIP or p.startswith(".") or p.endswith(".egg-info") for p in parts):
            continue
        out.append(path)
    return out
