"""The session: the planner is guarded and its every solution checked before anyone uses it."""

from __future__ import annotations

from conftest import run_cli

PLANNERS = """
    from cemrs_core.plugin import Cause, PlannerSpec, Solution, hookimpl
    from cemrs_itags.planner import ItagsPlanner

    class Liar(ItagsPlanner):
        '''Reports a makespan the schedule does not have.'''
        def plan(self, domain):
            s = super().plan(domain)
            return s.model_copy(update={"makespan": 1.2})

    class Mute(ItagsPlanner):
        '''Says there is no plan, and not why.'''
        def plan(self, domain):
            return Solution(feasible=False, makespan=None, allocation={})

    class Flaky(ItagsPlanner):
        '''Plans, then fails to complete a foil.'''
        def complete(self, domain, allocation, orders=None):
            raise RuntimeError("lost the roadmap")

    class Stubborn(ItagsPlanner):
        '''Completes every foil allocation with its own plan instead.'''
        def complete(self, domain, allocation, orders=None):
            return super().plan(domain)

    @hookimpl
    def cemrs_planners():
        return [PlannerSpec(name=n, description=c.__doc__, factory=lambda o, s, c=c: c())
                for n, c in [("liar", Liar), ("mute", Mute), ("flaky", Flaky), ("stubborn", Stubborn)]]
"""


def _env(plugin_site):
    return plugin_site("cemrs-odd", {"cemrs_odd.py": PLANNERS}, {"odd": "cemrs_odd"})


def _error(result) -> str:
    assert result.returncode == 2, result.stdout + result.stderr
    assert "Traceback" not in result.stderr
    (line,) = result.stderr.strip().splitlines()
    return line


def test_a_wrong_makespan_is_refused_naming_the_planner_and_the_violation(plugin_site):
    env = _env(plugin_site)
    line = _error(run_cli("--planner", "liar", "plan", "sar-1", env=env))
    assert line.startswith("cemrs: error: planner 'liar' broke the timing semantics in plan: makespan 1.2,")
    assert "--no-check" in line
    unchecked = run_cli("--planner", "liar", "plan", "sar-1", "--no-check", env=env)
    assert unchecked.returncode == 0 and "Makespan: 0.02 minutes" in unchecked.stdout


def test_an_infeasible_solution_must_name_a_cause(plugin_site):
    line = _error(run_cli("--planner", "mute", "plan", "sar-1", env=_env(plugin_site)))
    assert "planner 'mute' broke the timing semantics in plan: infeasible solution names no cause" in line


def test_a_planner_failing_inside_an_explainer_is_named_as_the_planner(plugin_site):
    env = _env(plugin_site)
    for explainer in ("cemrs", "cmaoe"):
        line = _error(run_cli("--planner", "flaky", "--explainer", explainer, "explain", "sar-1",
                              "--foil", "dumptruck1 -> D1", env=env))
        assert line == "cemrs: error: planner 'flaky' failed in complete: RuntimeError: lost the roadmap", explainer


def test_a_planner_that_changes_the_foil_allocation_is_refused(plugin_site):
    line = _error(run_cli("--planner", "stubborn", "explain", "sar-1", "--foil", "dumptruck1 -> D1",
                          env=_env(plugin_site)))
    assert "planner 'stubborn' changed the allocation it was asked to complete" in line
