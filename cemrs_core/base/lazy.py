"""Names a package exports but imports on first use (PEP 562).

Every ``cemrs`` command imports a door and every plugin's hook module, with their
packages: their exports resolve when first asked for, so listing commands loads no model::

    __getattr__ = lazy_getattr(globals(), {"Thing": "my_package.things"})

A door (``cemrs_core.plugin``, ``cemrs_core.app``) lists its names once, as the imports of
its ``if TYPE_CHECKING:`` block, which type checkers read; ``open_door`` reads the same
block to serve them at run time.
"""

from __future__ import annotations

import ast
import importlib
import sys
import types
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from typing import Any


def lazy_getattr(namespace: dict[str, Any], where: Mapping[str, str]) -> Callable[[str], Any]:
    """A module ``__getattr__`` that imports ``name`` from ``where[name]`` on first use and
    keeps it in ``namespace`` (the module's ``globals()``), so the next lookup is plain."""

    def __getattr__(name: str) -> Any:
        module = where.get(name)
        if module is None:
            raise AttributeError(f"module {namespace['__name__']!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module), name)
        namespace[name] = value
        return value

    return __getattr__


def open_door(namespace: dict[str, Any]) -> None:
    """Make a package a door: every name its ``if TYPE_CHECKING:`` block imports is one of its
    exports, imported from where the block says on first use; so is a name it imports at once
    from another module of the door's distribution (``hookimpl``, which every hook module needs)."""
    source = namespace["__loader__"].get_source(namespace["__name__"])
    top = namespace["__name__"].partition(".")[0]
    where: dict[str, str] = {}
    eager: list[str] = []
    for node in ast.parse(source).body:
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            for imported in node.body:
                if isinstance(imported, ast.ImportFrom) and imported.module:
                    where.update({alias.asname or alias.name: imported.module for alias in imported.names})
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith(top + ".") \
                and node.module != __name__:
            eager += [alias.asname or alias.name for alias in node.names]
    exported = sorted({*where, *eager})
    namespace["__getattr__"] = lazy_getattr(namespace, where)
    namespace["__all__"] = exported
    namespace["__dir__"] = lambda: list(exported)


def _real(name: str) -> types.ModuleType:
    """The real module ``name``, imported now if need be (in place of its stand-in, should
    the stand-in's block still be running)."""
    if isinstance(sys.modules.get(name), _Deferred):
        del sys.modules[name]
    return importlib.import_module(name)


class _StandInType(type):
    """A stand-in class: ``isinstance``, ``issubclass`` and calls go to the real class."""

    def __instancecheck__(cls, obj: Any) -> bool:
        # no instance of a module's class exists before the module is imported
        real = sys.modules.get(cls.__module__)
        return isinstance(real, types.ModuleType) and not isinstance(real, _Deferred) and isinstance(
            obj, getattr(real, cls.__name__))

    def __subclasscheck__(cls, sub: type) -> bool:
        return issubclass(sub, getattr(_real(cls.__module__), cls.__name__))

    def __call__(cls, *args: Any, **kwargs: Any) -> Any:
        return getattr(_real(cls.__module__), cls.__name__)(*args, **kwargs)


class _Deferred(types.ModuleType):
    """A module that imports the real one on the first name asked of it (even while its
    block runs: a name the stand-in was not given is simply the real module's)."""

    def __getattr__(self, name: str) -> Any:
        return getattr(_real(self.__name__), name)


@contextmanager
def deferred_module(name: str, *classes: str) -> Iterator[None]:
    """While the block runs, ``import name`` gives a stand-in that imports the real module on
    first use; ``classes`` are its names read at import time (in annotations, say), served by
    stand-in classes that import it only when called or asked about a real object. After the
    block, ``import name`` is the real module again.

    OR-tools' ``cp_model`` imports pandas (0.3 s) for its pandas helpers alone::

        with deferred_module("pandas", "Index", "Series"):
            from ortools.sat.python import cp_model
    """
    if name in sys.modules:
        yield
        return
    stand_in = _Deferred(name)
    for cls in classes:
        setattr(stand_in, cls, _StandInType(cls, (), {"__module__": name}))
    sys.modules[name] = stand_in
    try:
        yield
    finally:
        if sys.modules.get(name) is stand_in:
            del sys.modules[name]
