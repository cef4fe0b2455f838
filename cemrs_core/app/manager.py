"""The plugin manager: finds plugins through entry points (group ``cemrs``), per call.

There is no global registry: ``Plugins.load()`` builds a fresh pluggy manager each
time, so tests and library users get exactly what is installed (or what they register).
"""

from __future__ import annotations

import importlib.metadata as md
import logging
import math
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import pluggy

from cemrs_core.base.defaults import DEFAULTS
from cemrs_core.base.errors import OptionError, PluginError, UnknownPluginError
from cemrs_core.base.limits import DECIMAL, MAX_NUMBER
from cemrs_core.plugin import hookspecs  # the module itself
from cemrs_core.plugin.boundary import guard
from cemrs_core.plugin.descriptors import (
    ComparatorSpec,
    ExplainerSpec,
    FilterSpec,
    OperatorSpec,
    PlannerSpec,
    ScenarioReaderSpec,
    SubcommandSpec,
    TemplatePackSpec,
)

if TYPE_CHECKING:  # loading plugins to list them or their commands imports no model
    from pydantic import BaseModel

    from cemrs_core.app.pipeline import Pipeline
    from cemrs_core.plugin.protocols import Comparator, Explainer, Filter, Operator, Planner
    from cemrs_core.plugin.templates import JinjaRenderer

log = logging.getLogger("cemrs")

GROUP = "cemrs"
KINDS: dict[str, str] = {  # kind -> hook that provides it
    "planner": "cemrs_planners",
    "explainer": "cemrs_explainers",
    "comparator": "cemrs_comparators",
    "filter": "cemrs_filters",
    "template pack": "cemrs_template_packs",
    "scenario reader": "cemrs_scenario_readers",
    "subcommand": "cemrs_subcommands",
    "operator": "cemrs_operators",
}

S = TypeVar("S")


@dataclass(frozen=True)
class PluginInfo:
    """One loaded (or failed) plugin, as ``cemrs plugins`` lists it."""

    name: str
    distribution: str
    version: str
    hooks: tuple[str, ...] = ()
    provides: tuple[tuple[str, str], ...] = ()  # (kind, name)
    error: str | None = None


@dataclass
class Plugins:
    """Facade over one pluggy manager, with one typed lookup per kind of plugin."""

    pm: pluggy.PluginManager
    sources: dict[str, tuple[str, str]] = field(default_factory=dict)  # plugin -> (dist, version)
    failures: list[PluginInfo] = field(default_factory=list)
    _cache: dict[str, dict[str, Any]] = field(default_factory=dict)  # kind -> name -> spec
    _owners: dict[str, dict[str, str]] = field(default_factory=dict)  # kind -> name -> plugin

    # --- construction ------------------------------------------------------------
    @classmethod
    def empty(cls) -> Plugins:
        pm = pluggy.PluginManager(GROUP)
        pm.add_hookspecs(hookspecs)
        return cls(pm=pm)

    @classmethod
    def load(cls, *, strict: bool | None = None, disable: Sequence[str] | None = None) -> Plugins:
        """Every entry point of group ``cemrs``, one by one.

        A plugin that fails to load is named with its distribution and skipped, or is an
        error when ``strict`` (default: ``CEMRS_STRICT_PLUGINS=1``). ``disable`` (default:
        ``CEMRS_DISABLE_PLUGINS=a,b``) lists entry-point names not to load.
        """
        if strict is None:
            strict = os.environ.get("CEMRS_STRICT_PLUGINS", "") not in ("", "0")
        if disable is None:
            disable = [n.strip() for n in os.environ.get("CEMRS_DISABLE_PLUGINS", "").split(",") if n.strip()]
        plugins = cls.empty()
        for ep in sorted(md.entry_points(group=GROUP), key=lambda e: e.name):
            if ep.name in disable:
                continue
            dist = ep.dist.name if ep.dist else "unknown"
            version = ep.dist.version if ep.dist else "?"
            try:
                obj = ep.load()
                plugins.register(obj, ep.name, distribution=dist, version=version)
            except Exception as exc:  # any broken plugin: name it, go on (or stop when strict)
                message = (
                    f"plugin '{ep.name}' from distribution {dist} {version} failed to load: "
                    f"{type(exc).__name__}: {exc}"
                )
                if strict:
                    raise PluginError(message) from exc
                log.warning("%s (skipped; CEMRS_STRICT_PLUGINS=1 makes this an error)", message)
                plugins.failures.append(PluginInfo(ep.name, dist, version, error=f"{type(exc).__name__}: {exc}"))
        return plugins

    def register(self, plugin: object, name: str, *, distribution: str = "(registered)", version: str = "") -> None:
        """Add a plugin object (a module or any object with hookimpls)."""
        self.pm.register(plugin, name=name)
        try:
            self.pm.check_pending()  # a hookimpl with no spec is a typo in a hook name
        except pluggy.PluginValidationError as exc:
            self.pm.unregister(plugin)
            raise PluginError(f"plugin '{name}' from {distribution}: {exc}") from None
        self.sources[name] = (distribution, version)
        self._cache.clear()
        self._owners.clear()

    def unregister(self, name: str) -> None:
        self.pm.unregister(name=name)
        self.sources.pop(name, None)
        self._cache.clear()
        self._owners.clear()

    # --- collection --------------------------------------------------------------
    def _specs(self, kind: str) -> dict[str, Any]:
        if kind in self._cache:
            return self._cache[kind]
        hook_name = KINDS[kind]
        found: dict[str, Any] = {}
        owner: dict[str, str] = {}
        for impl in getattr(self.pm.hook, hook_name).get_hookimpls():
            with guard("plugin", impl.plugin_name):
                specs = impl.function()
            for spec in specs or []:
                if spec.name in found:
                    a, b = owner[spec.name], impl.plugin_name
                    raise PluginError(
                        f"{kind} '{spec.name}' is provided twice: by plugin '{a}' "
                        f"(distribution {self.sources.get(a, ('?',))[0]}) and by plugin '{b}' "
                        f"(distribution {self.sources.get(b, ('?',))[0]}); uninstall or disable one "
                        f"(CEMRS_DISABLE_PLUGINS={b})"
                    )
                found[spec.name] = spec
                owner[spec.name] = impl.plugin_name
        self._cache[kind] = found
        self._owners[kind] = owner
        return found

    def owner(self, kind: str, name: str) -> str:
        self._specs(kind)
        return self._owners[kind][name]

    def names(self, kind: str) -> list[str]:
        return sorted(self._specs(kind))

    def spec(self, kind: str, name: str) -> Any:
        specs = self._specs(kind)
        key = name.strip().lower()
        if key not in specs:
            raise UnknownPluginError(kind, name, sorted(specs))
        return specs[key]

    # --- one typed lookup per kind ---------------------------------------------
    def planner_spec(self, name: str) -> PlannerSpec:
        return self._typed(self.spec("planner", name), PlannerSpec)

    def planner(self, name: str, options: dict[str, str] | None = None, seed: int = 0) -> Planner:
        spec = self.planner_spec(name)
        opts = build_options("planner", spec.name, spec.options_model(), options or {})
        if spec.uses_planners:  # it asks others for plans: through this manager, never one of its own
            return self._make("planner", spec.name, lambda: spec.factory(opts, seed, self._planners))
        return self._make("planner", spec.name, lambda: spec.factory(opts, seed))

    def _planners(self, name: str, seed: int) -> Planner:
        """The ``PlannerMaker`` a planner that ``uses_planners`` gets: planner ``name``, its
        options the defaults."""
        return self.planner(name, seed=seed)

    def explainer_spec(self, name: str) -> ExplainerSpec:
        return self._typed(self.spec("explainer", name), ExplainerSpec)

    def explainer(self, name: str, options: dict[str, str] | None = None) -> Explainer:
        spec = self.explainer_spec(name)
        opts = build_options("explainer", spec.name, spec.options_model(), options or {})
        return self._make("explainer", spec.name, lambda: spec.factory(opts))

    def operator_spec(self, name: str) -> OperatorSpec:
        return self._typed(self.spec("operator", name), OperatorSpec)

    def operator(self, name: str, options: dict[str, str] | None = None, seed: int = 0) -> Operator:
        spec = self.operator_spec(name)
        opts = build_options("operator", spec.name, spec.options_model(), options or {})
        return self._make("operator", spec.name, lambda: spec.factory(opts, seed))

    def comparator(self, name: str) -> Comparator:
        spec = self._typed(self.spec("comparator", name), ComparatorSpec)
        return self._make("comparator", spec.name, spec.factory)

    def filter(self, name: str) -> Filter:
        spec = self._typed(self.spec("filter", name), FilterSpec)
        return self._make("filter", spec.name, spec.factory)

    def template_pack(self, name: str) -> TemplatePackSpec:
        return self._typed(self.spec("template pack", name), TemplatePackSpec)

    def renderer(self, name: str, override_dir: Path | None = None,
                 fallback: TemplatePackSpec | None = None) -> JinjaRenderer:
        from cemrs_core.plugin.templates import JinjaRenderer

        return JinjaRenderer(self.template_pack(name), override_dir, fallback)

    def scenario_readers(self) -> list[ScenarioReaderSpec]:
        return [self._typed(s, ScenarioReaderSpec) for _, s in sorted(self._specs("scenario reader").items())]

    def scenario_reader(self, name: str) -> ScenarioReaderSpec:
        return self._typed(self.spec("scenario reader", name), ScenarioReaderSpec)

    def subcommands(self) -> list[SubcommandSpec]:
        return [self._typed(s, SubcommandSpec) for _, s in sorted(self._specs("subcommand").items())]

    def pipeline(
        self,
        planner: str = DEFAULTS.planner,
        explainer: str | None = DEFAULTS.explainer,
        *,
        planner_options: dict[str, str] | None = None,
        explainer_options: dict[str, str] | None = None,
        comparator: str = DEFAULTS.comparator,
        filter: str = DEFAULTS.filter,  # noqa: A002 - the plugin kind's name
        templates: str = DEFAULTS.templates,
        template_dir: Path | None = None,
        threshold: float = DEFAULTS.threshold,
        seed: int = DEFAULTS.seed,
        check: bool = True,
    ) -> Pipeline:
        """The planner (guarded and checked) and, unless ``explainer`` is None, the
        explainer with its context: everything one command needs, looked up by name."""
        from cemrs_core.app.pipeline import Pipeline
        from cemrs_core.plugin.boundary import CheckedPlanner
        from cemrs_core.plugin.protocols import ExplainContext

        spec = self.planner_spec(planner)
        checked = CheckedPlanner(self.planner(spec.name, planner_options, seed), spec.name, check)
        if explainer is None:
            return Pipeline(checked, None, "", None)
        made = self.explainer(explainer, explainer_options)
        own = self.explainer_spec(explainer).pack
        context = ExplainContext(
            planner=checked,
            planner_name=spec.name,
            comparator=self.comparator(comparator),
            filter=self.filter(filter),
            renderer=self.renderer(templates, template_dir, own),
            threshold=threshold,
        )
        return Pipeline(checked, made, self.explainer_spec(explainer).name, context)

    @staticmethod
    def _typed(spec: Any, cls: type[S]) -> S:
        if not isinstance(spec, cls):
            raise PluginError(f"'{getattr(spec, 'name', spec)}' is a {type(spec).__name__}, expected {cls.__name__}")
        return spec

    @staticmethod
    def _make(kind: str, name: str, make: Callable[[], S]) -> S:
        with guard(kind, name):
            return make()

    # --- listing -----------------------------------------------------------------
    def describe(self) -> list[PluginInfo]:
        """Every plugin with its distribution, hooks and what it provides; failures too."""
        out: list[PluginInfo] = []
        for name, (dist, version) in sorted(self.sources.items()):
            plugin = self.pm.get_plugin(name)
            hooks = tuple(sorted(h.name for h in (self.pm.get_hookcallers(plugin) or [])))
            provides: list[tuple[str, str]] = []
            for kind in KINDS:
                specs = self._specs(kind)
                provides += [(kind, n) for n in sorted(specs) if self._owners[kind][n] == name]
            out.append(PluginInfo(name, dist, version, hooks, tuple(provides)))
        return out + list(self.failures)


def _plain_number(value: object) -> bool:
    if not isinstance(value, str):
        return True  # built in code: the model checks it
    text = value.strip()
    return bool(DECIMAL.match(text)) and len(text) <= MAX_NUMBER and math.isfinite(float(text))


def build_options(kind: str, name: str, model: type[BaseModel], pairs: dict[str, str]) -> BaseModel:
    """Validate ``key=value`` options against a plugin's options model."""
    from pydantic import ValidationError

    fields = sorted(model.model_fields)
    for key in pairs:
        if key not in model.model_fields:
            choices = ", ".join(fields) if fields else "none"
            raise OptionError(f"{kind} '{name}': unknown option '{key}'; options: {choices}")
        if model.model_fields[key].annotation in (int, float) and not _plain_number(pairs[key]):
            # float() takes 'inf', 'nan', '1_0' and other scripts' digits; an option takes none
            raise OptionError(f"{kind} '{name}': option '{key}': {pairs[key][:40]!r} is not a finite plain "
                              "decimal number")
    try:
        return model.model_validate(pairs)
    except ValidationError as exc:
        err = exc.errors()[0]
        key = ".".join(str(p) for p in err["loc"])
        raise OptionError(f"{kind} '{name}': option '{key}': {err['msg']}") from None


def parse_ref(ref: str, kind: str = "plugin") -> tuple[str, dict[str, str]]:
    """``NAME`` or ``NAME:key=value,key=value`` (a study's explainer or operator with options,
    as one label the CSV keeps): the name and its options."""
    name, _, rest = ref.partition(":")
    options: dict[str, str] = {}
    for pair in filter(None, (p.strip() for p in rest.split(","))):
        key, eq, value = pair.partition("=")
        if not eq or not key.strip():
            raise OptionError(f"{kind} '{ref}': expected NAME:key=value[,key=value...], got '{pair}'")
        options[key.strip()] = value.strip()
    return name.strip(), options
