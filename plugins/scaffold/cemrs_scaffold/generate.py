"""Writing a skeleton: copier renders the kind's template, then a new pack gets its templates.

The copier templates ship as package data (``cemrs_scaffold/templates/KIND``), a plain
folder inside no git repository of its own, so copier copies it as it is and needs no git.
Only ``*.jinja`` files are rendered (copier's default ``_templates_suffix``): the ``.j2``
files of a template pack are cemrs's own jinja2 templates and are copied verbatim.
"""

from __future__ import annotations

import importlib.util
import re
import shutil
import tempfile
from dataclasses import dataclass
from importlib import metadata, resources
from importlib.resources.abc import Traversable
from pathlib import Path

from cemrs_core.plugin import CemrsError, TemplatePackSpec

KINDS = ("planner", "explainer", "templates", "operator", "comparator", "filter")
NAME_RE = re.compile(r"^[a-z][a-z0-9_]{0,39}$")
NAME_RULE = "lower-case letters, digits and _, starting with a letter, at most 40 characters (e.g. 'greedy')"
SOURCE_PACK = "en"  # a new template pack starts as a copy of the English one


@dataclass(frozen=True)
class Skeleton:
    """What was written: the plugin, where, and its files (relative to ``directory``)."""

    kind: str
    name: str
    directory: Path
    files: tuple[str, ...]

    @property
    def package(self) -> str:
        return f"cemrs_{self.name}"


def check_name(name: str, directory: Path) -> None:
    """NAME becomes the plugin's name, its entry point and the package ``cemrs_NAME``."""
    if not NAME_RE.match(name):
        raise CemrsError(f"plugin name '{name}' is not allowed: use {NAME_RULE}")
    package = f"cemrs_{name}"
    found = importlib.util.find_spec(package)
    origin = Path(found.origin).resolve() if found is not None and found.origin else None
    # Regenerating into the folder of one's own installed skeleton is fine; taking the
    # package name of another installed package (cemrs_core, cemrs_itags, ...) is not.
    if origin is not None and not origin.is_relative_to(directory.resolve()):
        raise CemrsError(f"plugin name '{name}' is taken: package {package} is already installed at "
                         f"{origin.parent}")


def check_directory(directory: Path, force: bool) -> None:
    if directory.exists() and not directory.is_dir():
        raise CemrsError(f"{directory} is a file, not a folder")
    if directory.is_dir() and any(directory.iterdir()) and not force:
        raise CemrsError(f"{directory} exists and is not empty; give --force to write the skeleton into it")


def write(kind: str, name: str, directory: Path) -> Skeleton:
    """Render the skeleton in a scratch folder, then copy it into ``directory``.

    Rendering apart means a failure leaves ``directory`` as it was, and the files listed
    are exactly the skeleton's, not whatever else ``directory`` held.
    """
    with tempfile.TemporaryDirectory(prefix="cemrs-new-plugin-") as scratch:
        out = Path(scratch) / "out"
        _render(kind, out, {"name": name, "core_version": metadata.version("cemrs-core")})
        if kind == "templates":
            _copy_tree(_pack_folder(SOURCE_PACK), out / f"cemrs_{name}" / "templates")
        files = tuple(sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()))
        directory.mkdir(parents=True, exist_ok=True)
        shutil.copytree(out, directory, dirs_exist_ok=True)
    return Skeleton(kind, name, directory, files)


def _render(kind: str, out: Path, data: dict[str, str]) -> None:
    # copier pulls in questionary, plumbum and dunamai: loaded only when a skeleton is written
    import copier
    from copier.errors import CopierError

    template = resources.files("cemrs_scaffold") / "templates" / kind
    with resources.as_file(template) as source:
        try:
            copier.run_copy(str(source), out, data=data, defaults=True, quiet=True, unsafe=False,
                            vcs_ref=None, overwrite=True)
        except CopierError as exc:
            raise CemrsError(f"copier could not render the {kind} skeleton: {exc}") from None


def _pack_folder(name: str) -> Traversable:
    """The templates folder of the installed pack ``name``, found through its entry point."""
    for entry in metadata.entry_points(group="cemrs"):
        try:
            module = entry.load()
        except Exception:  # a broken plugin is for `cemrs plugins` to report, not for us
            continue
        hook = getattr(module, "cemrs_template_packs", None)
        for spec in hook() if callable(hook) else []:
            if isinstance(spec, TemplatePackSpec) and spec.name == name:
                return resources.files(spec.package).joinpath(spec.directory)
    raise CemrsError(f"no template pack '{name}' is installed to start the new pack from "
                     "(it comes with cemrs-templates-en)")


def _copy_tree(source: Traversable, target: Path) -> None:
    target.mkdir(parents=True, exist_ok=True)
    for entry in source.iterdir():
        if entry.is_dir():
            if entry.name != "__pycache__":
                _copy_tree(entry, target / entry.name)
        elif entry.name.endswith(".j2"):
            (target / entry.name).write_bytes(entry.read_bytes())
