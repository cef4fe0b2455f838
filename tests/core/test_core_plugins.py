"""The plugin manager: discovery from installed metadata, inline plugins, conflicts,
unknown names, broken plugins, and plugins that raise."""

from __future__ import annotations

import sys

import pytest
from pydantic import BaseModel

from cemrs_core.app.manager import Plugins
from cemrs_core.base.errors import OptionError, PluginError, UnknownPluginError
from cemrs_core.plugin import PlannerSpec, Solution, TemplatePackSpec, hookimpl
from cemrs_core.plugin.boundary import CheckedPlanner
from cemrs_core.scenarios.loader import load_scenario


class EchoOptions(BaseModel):
    model_config = {"extra": "forbid"}
    budget: int = 3


class Idle:
    """A planner that allocates nobody: every task is reported uncovered."""

    def plan(self, domain):
        return Solution(feasible=False, makespan=None, allocation={t.name: [] for t in domain.tasks})

    def complete(self, domain, allocation, orders=None):
        return self.plan(domain)


class IdlePlugin:
    @hookimpl
    def cemrs_planners(self):
        return [PlannerSpec(name="Idle", description="allocates nobody",
                            factory=lambda options, seed: Idle(), options=EchoOptions)]


class Raising:
    def plan(self, domain):
        raise ZeroDivisionError("division by zero in the heuristic")

    def complete(self, domain, allocation, orders=None):
        raise ZeroDivisionError("x")


class RaisingPlugin:
    @hookimpl
    def cemrs_planners(self):
        return [PlannerSpec(name="raising", description="always fails", factory=lambda o, s: Raising())]


@pytest.fixture
def plugins():
    pm = Plugins.empty()  # fresh per test: nothing global leaks between tests
    yield pm


def test_inline_plugin_registered_and_unregistered(plugins):
    plugins.register(IdlePlugin(), "idle")
    assert plugins.names("planner") == ["idle"]  # names are normalised
    planner = plugins.planner("IDLE", {"budget": "5"})
    assert not planner.plan(load_scenario("sar-1")).feasible
    plugins.unregister("idle")
    assert plugins.names("planner") == []


def test_unknown_name_lists_installed(plugins):
    plugins.register(IdlePlugin(), "idle")
    with pytest.raises(UnknownPluginError, match=r"^unknown planner 'x'; installed: idle$"):
        plugins.planner("x")


def test_duplicate_name_names_both_distributions(plugins):
    plugins.register(IdlePlugin(), "one", distribution="dist-one")

    class Again(IdlePlugin):
        pass

    plugins.register(Again(), "two", distribution="dist-two")
    with pytest.raises(PluginError) as info:
        plugins.names("planner")
    msg = str(info.value)
    assert "planner 'idle' is provided twice" in msg and "dist-one" in msg and "dist-two" in msg


def test_hookimpl_with_a_typo_is_refused(plugins):
    class Typo:
        @hookimpl
        def cemrs_planner(self):  # missing "s"
            return []

    with pytest.raises(PluginError, match="cemrs_planner"):
        plugins.register(Typo(), "typo")
    assert plugins.names("planner") == []


def test_unknown_and_bad_options(plugins):
    plugins.register(IdlePlugin(), "idle")
    with pytest.raises(OptionError, match="planner 'idle': unknown option 'budjet'; options: budget"):
        plugins.planner("idle", {"budjet": "1"})
    with pytest.raises(OptionError, match="planner 'idle': option 'budget'"):
        plugins.planner("idle", {"budget": "many"})


def test_a_plugin_that_raises_becomes_one_named_error(plugins):
    plugins.register(RaisingPlugin(), "raising")
    expected = r"^planner 'raising' failed in plan: ZeroDivisionError: division by zero"
    with pytest.raises(PluginError, match=expected) as info:
        CheckedPlanner(plugins.planner("raising"), "raising").plan(load_scenario("sar-1"))
    assert isinstance(info.value.__cause__, ZeroDivisionError)  # --debug shows this traceback


def test_a_hook_that_raises_names_the_plugin(plugins):
    class Broken:
        @hookimpl
        def cemrs_template_packs(self):
            raise RuntimeError("no templates today")

    plugins.register(Broken(), "broken")
    with pytest.raises(PluginError, match="plugin 'broken' failed: RuntimeError: no templates today"):
        plugins.template_pack("en")


def test_descriptor_of_the_wrong_type(plugins):
    class Wrong:
        @hookimpl
        def cemrs_planners(self):
            return [TemplatePackSpec(name="itags2", description="x", package="x")]

    plugins.register(Wrong(), "wrong")
    with pytest.raises(PluginError, match="expected PlannerSpec"):
        plugins.planner("itags2")


def test_builtins_are_discovered_from_installed_metadata():
    plugins = Plugins.load(strict=True)
    assert "itags" in plugins.names("planner")
    assert {"cemrs", "cmaoe"} <= set(plugins.names("explainer"))
    assert "en" in plugins.names("template pack")
    infos = {i.name: i for i in plugins.describe()}
    assert infos["itags"].distribution == "cemrs-itags" and ("planner", "itags") in infos["itags"].provides
    assert "cemrs_planners" in infos["itags"].hooks


def test_third_party_distribution_is_discovered(plugin_site, monkeypatch):
    env = plugin_site("cemrs-idle", {"cemrs_idle.py": """
        from cemrs_core.plugin import PlannerSpec, Solution, hookimpl

        class Idle:
            def plan(self, domain):
                return Solution(feasible=False, makespan=None, allocation={})
            def complete(self, domain, allocation, orders=None):
                return self.plan(domain)

        @hookimpl
        def cemrs_planners():
            return [PlannerSpec(name="idle", description="third party", factory=lambda o, s: Idle())]
    """}, {"idle": "cemrs_idle"}, version="2.5")
    monkeypatch.syspath_prepend(env["PYTHONPATH"].split(":")[0])
    plugins = Plugins.load(strict=True)
    assert "idle" in plugins.names("planner")
    info = {i.name: i for i in plugins.describe()}["idle"]
    assert (info.distribution, info.version) == ("cemrs-idle", "2.5")


def test_broken_plugin_is_named_and_skipped_or_fatal_when_strict(plugin_site, monkeypatch, caplog):
    env = plugin_site("cemrs-broken", {"cemrs_broken.py": "import does_not_exist\n"}, {"broken": "cemrs_broken"})
    monkeypatch.syspath_prepend(env["PYTHONPATH"].split(":")[0])
    plugins = Plugins.load(strict=False)
    assert "itags" in plugins.names("planner")  # the others still load
    failed = [i for i in plugins.describe() if i.error]
    assert [(i.name, i.distribution) for i in failed] == [("broken", "cemrs-broken")]
    assert "plugin 'broken' from distribution cemrs-broken 0.1 failed to load" in caplog.text
    with pytest.raises(PluginError, match="plugin 'broken' from distribution cemrs-broken"):
        Plugins.load(strict=True)
    monkeypatch.setenv("CEMRS_STRICT_PLUGINS", "1")
    with pytest.raises(PluginError):
        Plugins.load()


class Hinted:
    """A planner that plans with the plan of another one, made by the manager that made it."""

    def __init__(self, planners, seed):
        self.planners, self.seed = planners, seed

    def plan(self, domain):
        return self.planners("idle", self.seed).plan(domain)

    def complete(self, domain, allocation, orders=None):
        return self.plan(domain)


class HintedPlugin:
    @hookimpl
    def cemrs_planners(self):
        return [PlannerSpec(name="hinted", description="asks idle", uses_planners=True,
                            factory=lambda options, seed, planners: Hinted(planners, seed))]


def test_a_planner_that_uses_planners_gets_them_from_the_manager_that_made_it(plugins):
    plugins.register(HintedPlugin(), "hinted")
    with pytest.raises(UnknownPluginError, match="unknown planner 'idle'; installed: hinted"):
        plugins.planner("hinted").plan(load_scenario("sar-1"))  # only what this manager loaded
    plugins.register(IdlePlugin(), "idle")
    solution = plugins.planner("hinted", seed=4).plan(load_scenario("sar-1"))
    assert not solution.feasible and all(team == [] for team in solution.allocation.values())


def test_disable_plugins_by_environment(monkeypatch):
    monkeypatch.setenv("CEMRS_DISABLE_PLUGINS", "cmaoe, itags")
    plugins = Plugins.load()
    assert "cmaoe" not in plugins.names("explainer") and "itags" not in plugins.names("planner")
    assert "cemrs" in plugins.names("explainer")


def test_core_imports_no_plugin():
    import subprocess

    code = ("import cemrs_core.cli.main, cemrs_core.app.manager, sys; "
            "print(sorted(m for m in sys.modules if m.startswith('cemrs_') and not m.startswith('cemrs_core')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
