"""Names a package exports but imports on first use (PEP 562).

Every ``cemrs`` command imports the front door and every plugin's hook module, with their
packages: their exports resolve when first asked for, so listing commands loads no model::

    __getattr__ = lazy_getattr(globals(), {"Thing": "my_package.things"})
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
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
