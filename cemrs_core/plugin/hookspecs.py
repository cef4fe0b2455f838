"""The hooks a cemrs plugin may implement. Each returns a list of descriptors.

A plugin is any module (or object) with functions marked ``@hookimpl`` (from
``cemrs_core.plugin``), declared as an entry point in group ``cemrs``::

    [project.entry-points.cemrs]
    myplanner = "my_package.plugin"

Every hook is called with no arguments and may return any number of descriptors.
Two plugins that give the same name for the same kind are an error naming both.
"""

from __future__ import annotations

import pluggy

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

hookspec = pluggy.HookspecMarker("cemrs")
hookimpl = pluggy.HookimplMarker("cemrs")


@hookspec
def cemrs_planners() -> list[PlannerSpec]:
    """Planners: solve a domain and complete a foil allocation.

    :return: descriptors whose ``factory(options, seed)`` returns a ``Planner``.

    Example::

        from cemrs_core.plugin import PlannerSpec, hookimpl

        class Greedy:
            def plan(self, domain): ...
            def complete(self, domain, allocation, orders=None): ...

        @hookimpl
        def cemrs_planners():
            return [PlannerSpec(name="greedy", description="one robot per task",
                                factory=lambda options, seed: Greedy())]
    """
    raise AssertionError("hookspec body never runs")


@hookspec
def cemrs_explainers() -> list[ExplainerSpec]:
    """Explainers: answer foil questions about the system's solution.

    :return: descriptors whose ``factory(options)`` returns an ``Explainer``.

    Example::

        @hookimpl
        def cemrs_explainers():
            return [ExplainerSpec(name="terse", description="makespan only",
                                  factory=lambda options: Terse(), templates=("terse",))]
    """
    raise AssertionError("hookspec body never runs")


@hookspec
def cemrs_comparators() -> list[ComparatorSpec]:
    """Comparators: list the factors F in which S and S' differ.

    :return: descriptors whose ``factory()`` returns a ``Comparator``.

    Example::

        @hookimpl
        def cemrs_comparators():
            return [ComparatorSpec(name="makespan-only", description="lambda only",
                                   factory=MakespanOnly)]
    """
    raise AssertionError("hookspec body never runs")


@hookspec
def cemrs_filters() -> list[FilterSpec]:
    """Filters: mark which factors are critical (F_C) given the threshold Z.

    :return: descriptors whose ``factory()`` returns a ``Filter``.

    Example::

        @hookimpl
        def cemrs_filters():
            return [FilterSpec(name="all", description="every factor is critical",
                               factory=KeepAll)]
    """
    raise AssertionError("hookspec body never runs")


@hookspec
def cemrs_template_packs() -> list[TemplatePackSpec]:
    """Template packs: jinja2 templates that word explanations, one per explanation part.

    :return: descriptors naming the package and folder holding ``NAME.j2`` files.

    Example::

        @hookimpl
        def cemrs_template_packs():
            return [TemplatePackSpec(name="de", description="Deutsch",
                                     package="cemrs_templates_de", directory="templates")]
    """
    raise AssertionError("hookspec body never runs")


@hookspec
def cemrs_scenario_readers() -> list[ScenarioReaderSpec]:
    """Readers for problem files in formats other than cemrs scenario format 1.

    :return: descriptors whose ``accepts(path, head)`` recognises a file and
        ``read(path, options)`` returns a ``ReaderResult`` (the domain and notes).

    Example::

        from cemrs_core.plugin import ReaderResult, ScenarioReaderSpec, hookimpl

        def read_csv_problem(path, options):
            domain = ...  # build a Domain from the file
            return ReaderResult(domain, notes=("robots.csv: 4 robots",))

        @hookimpl
        def cemrs_scenario_readers():
            return [ScenarioReaderSpec(name="csv", description="robots.csv + tasks.csv",
                                       accepts=lambda p, head: p.suffix == ".csv",
                                       read=read_csv_problem)]
    """
    raise AssertionError("hookspec body never runs")


@hookspec
def cemrs_subcommands() -> list[SubcommandSpec]:
    """Commands a plugin adds to ``cemrs`` (``cemrs NAME ...``).

    :return: descriptors holding a click command; its name is the descriptor's name. The
        core adds the global options (``--format``, ``--debug``, ...) to the command; a
        command that reads them, or the plugins, asks for the ``CommandContext`` with
        ``@pass_command_context`` (both from ``cemrs_core.app``, the applications' door).

    Example::

        import click
        from cemrs_core.plugin import CemrsError, SubcommandSpec, hookimpl

        @click.command("hello")
        @click.argument("who")
        def hello(who):
            # click shows this function's docstring as the command's help
            if not who.isalpha():
                raise CemrsError(f"'{who}' is not a name")  # one line, exit 2
            click.echo(f"hello {who}")

        @hookimpl
        def cemrs_subcommands():
            return [SubcommandSpec(name="hello", description="say hello", command=hello)]
    """
    raise AssertionError("hookspec body never runs")


@hookspec
def cemrs_operators() -> list[OperatorSpec]:
    """Simulated operators: they read explanations and repair the problem description.

    :return: descriptors whose ``factory(options, seed)`` returns an ``Operator``.

    Example::

        from cemrs_core.plugin import OperatorSpec, hookimpl

        class Trusting:
            # believes every plan, asks nothing: the floor any explainer must beat
            def begin(self, truth, sight, planner):
                return True
            def ask(self, sight):
                return None
            def read(self, sight, answer):
                return []
            def verdict(self, sight):
                return True

        @hookimpl
        def cemrs_operators():
            return [OperatorSpec(name="trusting", description="believes every plan",
                                 factory=lambda options, seed: Trusting())]
    """
    raise AssertionError("hookspec body never runs")
