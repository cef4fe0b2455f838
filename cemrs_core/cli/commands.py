"""The core's own commands: ``plan``, ``explain``, ``diagnose``, ``plugins`` and ``scenarios``
(``explain --foils``, many foils in one run, is in ``cemrs_core.cli.batch``).

They are registered exactly as a plugin's commands are: this module is a plugin whose
``cemrs_subcommands`` hook returns them, and ``cemrs_core.cli.main`` registers it with a
plugin manager of its own (it is no installed plugin, so ``cemrs plugins`` does not list it).
Each command is handed the ``CommandContext`` and prints one result on stdout; logs go to stderr.
"""

from __future__ import annotations

import textwrap
import time
from typing import TYPE_CHECKING, Any

import click

from cemrs_core.app.context import CommandContext, pass_command_context
from cemrs_core.app.diagnosis.budgets import CHECKS, DEFAULT_BUDGET
from cemrs_core.app.manager import KINDS, Plugins
from cemrs_core.app.options import Settings
from cemrs_core.base.errors import FoilError
from cemrs_core.plugin.descriptors import SubcommandSpec
from cemrs_core.plugin.hookspecs import hookimpl

if TYPE_CHECKING:  # a command imports the models, solvers and templates it runs, when it runs
    from cemrs_core.model.domain import Domain
    from cemrs_core.model.explanation import Explanation
    from cemrs_core.model.solution import Solution
    from cemrs_core.plugin.protocols import Renderer


@click.command("plan")
@click.argument("scenario")
@pass_command_context
def plan_cmd(cc: CommandContext, scenario: str) -> None:
    """Plan SCENARIO (a file or a built-in name) and print the system solution S."""
    from cemrs_core.app.output import dumps, plan_json, plan_text
    from cemrs_core.app.sources import open_scenario

    s, plugins = cc.settings, cc.plugins
    domain = open_scenario(scenario, plugins)
    work = cc.pipeline(explainer=False)
    solution = work.plan(domain)
    if s.format == "json":
        click.echo(dumps(plan_json(scenario, work.planner_name, solution, s.no_timings, domain)))
    else:
        click.echo(plan_text(domain, solution, plan_renderer(plugins, s)))
        click.echo(f"cemrs: planned in {solution.stats.get('plan_seconds', 0.0):.2f} s", err=True)


def plan_renderer(plugins: Plugins, s: Settings) -> Renderer:
    """The chosen pack for ``cemrs plan``'s text; the English pack words what it lacks."""
    from cemrs_core.base.errors import PluginError

    try:
        fallback = plugins.template_pack("en") if s.templates != "en" else None
    except PluginError:
        fallback = None
    return plugins.renderer(s.templates, s.template_dir, fallback)


@click.command("explain")
@click.argument("scenario")
@click.option("--foil", "foils", multiple=True, metavar="FOIL",
              help="A foil question, e.g. 'firetruck1 -> D1' or 'why is firetruck1 not assigned to D1' (repeatable).")
@click.option("--foils", "foils_file", metavar="FILE",
              help="Many foils, one per line ('-': stdin), each answered against one S: JSON Lines on stdout.")
@pass_command_context
def explain_cmd(cc: CommandContext, scenario: str, foils: tuple[str, ...], foils_file: str | None) -> None:
    """Explain the system solution of SCENARIO against a foil (--foil), or many (--foils)."""
    from cemrs_core.app.output import dumps, explain_json, question_lines
    from cemrs_core.app.pipeline import check_size
    from cemrs_core.app.sources import open_scenario
    from cemrs_core.model.questions import parse_question

    if foils_file is not None:
        if foils:
            raise click.UsageError("give --foil or --foils, not both")
        from cemrs_core.cli.batch import explain_batch

        explain_batch(cc, scenario, foils_file)
        return
    if not foils:
        raise click.UsageError("give the foil: --foil FOIL (repeatable), or --foils FILE of one foil per line")
    s, plugins = cc.settings, cc.plugins
    domain = open_scenario(scenario, plugins)
    questions = [parse_question(text, domain) for text in foils]  # before planning: fail fast
    if not questions:
        raise FoilError("give at least one --foil")
    check_size(questions)
    work = cc.pipeline(explainer=True)
    system = work.plan(domain)
    result = work.explain(domain, system, questions)
    checked = verified(domain, system, result, s.threshold) if s.verify else {}
    if s.format == "json":
        doc = explain_json(scenario, work.planner_name, s.threshold, result, s.no_timings)
        click.echo(dumps({**doc, **checked}))
    else:
        assert work.context is not None
        click.echo(question_lines(work.context.renderer, result.foil))
        click.echo(result.text)
        if checked.get("mismatches"):
            first, more = checked["mismatches"][0], len(checked["mismatches"]) - 1
            click.echo(f"cemrs: the explanation does not verify: {first}" + (f" (and {more} more)" if more else ""),
                       err=True)
        elif checked:  # beside the mismatch line's place: stdout stays the answer alone
            n = len(result.claims)
            click.echo(f"cemrs: the explanation verifies: {n} {'claim' if n == 1 else 'claims'} re-derived from "
                       "D, S and S', and every number in the text is one of them", err=True)


def verified(domain: Domain, system: Solution, result: Explanation, threshold: float) -> dict[str, Any]:
    """``--verify``: the keys it adds to the JSON; the time it took goes into the stats."""
    from cemrs_core.app.verify import verify

    start = time.perf_counter()
    mismatches = verify(domain, system, result, threshold)
    result.stats["verify_seconds"] = time.perf_counter() - start
    return {"verified": True} if not mismatches else {"verified": False, "mismatches": mismatches}


@click.command("plugins")
@click.option("--options", "show_options", is_flag=True,
              help="Under each planner, explainer and operator, its options with their defaults.")
@pass_command_context
def plugins_cmd(cc: CommandContext, show_options: bool) -> None:
    """List installed plugins: what each provides, its distribution and version."""
    from cemrs_core.app.output import dumps

    s, plugins = cc.settings, cc.plugins
    infos = plugins.describe()
    if s.format == "json":  # the whole picture, options included
        click.echo(dumps({"plugins": [
            {"name": i.name, "distribution": i.distribution, "version": i.version,
             "hooks": list(i.hooks),
             "provides": [{"kind": k, "name": n, "options": _options(plugins, k, n)} for k, n in i.provides],
             "error": i.error}
            for i in infos
        ]}))
        return
    # Without --options no options model is imported: the listing stays a fast look.
    click.echo(f"{'kind':<16} {'name':<12} {'plugin':<14} {'distribution'}")
    for i in infos:
        for kind, name in i.provides:
            click.echo(f"{kind:<16} {name:<12} {i.name:<14} {i.distribution} {i.version}")
            opts = _options(plugins, kind, name) if show_options else {}
            if opts:
                if kind == "operator":  # cemrs study --operator NAME:K=V,... (several operators per run)
                    line = f"--operator {name}:" + ",".join(f"{k}={v['default']}" for k, v in opts.items())
                else:
                    line = f"--{kind}-opt " + ", ".join(f"{k}={v['default']}" for k, v in opts.items())
                click.echo(textwrap.fill(line, width=100, initial_indent=" " * 17,
                                         subsequent_indent=" " * 19))
        if i.error:
            click.echo(f"{'(failed)':<16} {'-':<12} {i.name:<14} {i.distribution} {i.version}: {i.error}")
    missing = [k for k in KINDS if not plugins.names(k)]
    if missing:
        click.echo(f"(nothing installed for: {', '.join(missing)})")
    if not show_options:
        click.echo("(cemrs plugins --options: the options of each planner, explainer and operator)")


def _options(plugins: Plugins, kind: str, name: str) -> dict[str, dict[str, Any]]:
    """A planner's, explainer's or operator's options with their defaults and descriptions."""
    if kind not in ("planner", "explainer", "operator"):
        return {}
    model = plugins.spec(kind, name).options_model()
    return {
        key: {"default": field.default, "description": field.description or ""}
        for key, field in model.model_fields.items()
    }


@click.command("scenarios")
@pass_command_context
def scenarios_cmd(cc: CommandContext) -> None:
    """List the built-in scenarios (usable by name as SCENARIO)."""
    from cemrs_core.app.output import dumps
    from cemrs_core.scenarios.catalog import builtin_names, summary

    s = cc.settings  # the plugins are not loaded: a built-in scenario needs none
    rows = []
    for name in builtin_names():
        d = summary(name)
        rows.append({"name": name, "title": d.title, "robots": d.robots, "tasks": d.tasks})
    if s.format == "json":
        click.echo(dumps({"scenarios": rows}))
        return
    for r in rows:
        click.echo(f"{r['name']:<8} {r['robots']} robots x {r['tasks']} tasks  {r['title']}")


@click.command("diagnose")
@click.argument("scenario")
@click.option("--foil", "foils", multiple=True, metavar="FOIL",
              help="A foil question, as for explain (repeatable); needed when S is feasible.")
@click.option("--also-foil", "also", multiple=True, metavar="FOIL",
              help="Another foil the operator asked, its questions separated by ';' (repeatable): "
                   "changes that make more of them win rank first.")
@click.option("--budget", type=click.IntRange(min=1), default=DEFAULT_BUDGET, show_default=True,
              help="Most planner calls (complete or plan) the search may make.")
@click.option("--checks", type=click.IntRange(min=0), default=CHECKS, show_default=True,
              help="Best successes for which the planner is asked whether it would choose the foil.")
@pass_command_context
def diagnose_cmd(cc: CommandContext, scenario: str, foils: tuple[str, ...], also: tuple[str, ...], budget: int,
                 checks: int) -> None:
    """Which changes of SCENARIO's D would make the foil feasible and no longer than S.

    With an infeasible S (no --foil needed): which single values would make D feasible.
    """
    from cemrs_core.app.diagnosis.results import diagnosis_json
    from cemrs_core.app.diagnosis.search import diagnose
    from cemrs_core.app.output import dumps, question_lines
    from cemrs_core.app.sources import open_scenario
    from cemrs_core.model.questions import parse_question
    from cemrs_core.plugin.templates import render_segments

    s, plugins = cc.settings, cc.plugins
    domain = open_scenario(scenario, plugins)
    questions = [parse_question(text, domain) for text in foils]  # before planning: fail fast
    others = [[parse_question(q, domain) for q in group.split(";") if q.strip()] for group in also]
    work = cc.pipeline(explainer=False)
    renderer = plugins.renderer(s.templates, s.template_dir)
    system = work.plan(domain)
    result = diagnose(work, domain, system, questions, budget=budget, checks=checks,
                      also=[o for o in others if o])
    text, segments = render_segments(renderer, "diagnosis", **result.values(domain))
    if s.format == "json":
        click.echo(dumps(diagnosis_json(scenario, work.planner_name, system, result, text, s.no_timings, segments)))
        return
    if questions and result.mode == "foil":
        click.echo(question_lines(renderer, list(result.questions)))
    click.echo(text)


@hookimpl
def cemrs_subcommands() -> list[SubcommandSpec]:
    """The core's own commands, given as commands (not references): this module is loaded
    with the CLI, and ``cemrs --help`` words them by their docstrings."""
    return [
        SubcommandSpec(name="plan", description="plan a scenario and print the system solution S", command=plan_cmd),
        SubcommandSpec(name="explain", description="explain the system solution of a scenario against a foil",
                       command=explain_cmd),
        SubcommandSpec(name="diagnose", description="which changes of D would make the foil win",
                       command=diagnose_cmd),
        SubcommandSpec(name="plugins", description="list installed plugins", command=plugins_cmd),
        SubcommandSpec(name="scenarios", description="list the built-in scenarios", command=scenarios_cmd),
    ]
