"""The sub-commands. Each prints one result on stdout; logs go to stderr."""

from __future__ import annotations

import textwrap
import time
from typing import TYPE_CHECKING, Any

import click

from cemrs_core.app.manager import KINDS, Plugins
from cemrs_core.app.options import Settings, absorb, global_options, parse_pairs
from cemrs_core.base.errors import FoilError

if TYPE_CHECKING:  # a command imports the models, solvers and templates it runs, when it runs
    from cemrs_core.app.pipeline import Pipeline
    from cemrs_core.model.domain import Domain
    from cemrs_core.model.explanation import Explanation
    from cemrs_core.model.solution import Solution
    from cemrs_core.plugin.protocols import Renderer


def _setup(ctx: click.Context, values: dict[str, Any]) -> tuple[Settings, Plugins]:
    settings = absorb(ctx, values)
    return settings, loaded_plugins(ctx)


def loaded_plugins(ctx: click.Context) -> Plugins:
    """The run's plugins: the ``cemrs`` group's, loaded on first need (or loaded now, when
    a test calls a command on its own)."""
    root = ctx.find_root()
    plugins = root.meta.get("cemrs.plugins")
    if not isinstance(plugins, Plugins):
        load = getattr(root.command, "plugins", None)  # the group of cli.main
        plugins = load(root) if callable(load) else None
        if not isinstance(plugins, Plugins):
            plugins = root.meta["cemrs.plugins"] = Plugins.load()
    return plugins


def session(s: Settings, plugins: Plugins, explainer: bool) -> Pipeline:
    return plugins.pipeline(
        s.planner, s.explainer if explainer else None,
        planner_options=parse_pairs(s.planner_opt, "--planner-opt"),
        explainer_options=parse_pairs(s.explainer_opt, "--explainer-opt"),
        comparator=s.comparator, filter=s.filter, templates=s.templates, template_dir=s.template_dir,
        threshold=s.threshold, seed=s.seed, check=not s.no_check,
    )


@click.command("plan")
@click.argument("scenario")
@global_options
@click.pass_context
def plan_cmd(ctx: click.Context, scenario: str, **values: Any) -> None:
    """Plan SCENARIO (a file or a built-in name) and print the system solution S."""
    from cemrs_core.app.output import dumps, plan_json, plan_text
    from cemrs_core.app.sources import open_scenario

    s, plugins = _setup(ctx, values)
    domain = open_scenario(scenario, plugins)
    work = session(s, plugins, explainer=False)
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
@click.option("--foil", "foils", multiple=True, required=True, metavar="FOIL",
              help="A foil question, e.g. 'firetruck1 -> D1' or 'why is firetruck1 not assigned to D1' (repeatable).")
@global_options
@click.pass_context
def explain_cmd(ctx: click.Context, scenario: str, foils: tuple[str, ...], **values: Any) -> None:
    """Explain the system solution of SCENARIO against a foil."""
    from cemrs_core.app.output import dumps, explain_json, question_lines
    from cemrs_core.app.pipeline import check_size
    from cemrs_core.app.sources import open_scenario
    from cemrs_core.model.questions import parse_question

    s, plugins = _setup(ctx, values)
    domain = open_scenario(scenario, plugins)
    questions = [parse_question(text, domain) for text in foils]  # before planning: fail fast
    if not questions:
        raise FoilError("give at least one --foil")
    check_size(questions)
    work = session(s, plugins, explainer=True)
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
@global_options
@click.pass_context
def plugins_cmd(ctx: click.Context, show_options: bool, **values: Any) -> None:
    """List installed plugins: what each provides, its distribution and version."""
    from cemrs_core.app.output import dumps

    s, plugins = _setup(ctx, values)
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
@global_options
@click.pass_context
def scenarios_cmd(ctx: click.Context, **values: Any) -> None:
    """List the built-in scenarios (usable by name as SCENARIO)."""
    from cemrs_core.app.output import dumps
    from cemrs_core.scenarios.catalog import builtin_names, summary

    s = absorb(ctx, values)
    rows = []
    for name in builtin_names():
        d = summary(name)
        rows.append({"name": name, "title": d.title, "robots": d.robots, "tasks": d.tasks})
    if s.format == "json":
        click.echo(dumps({"scenarios": rows}))
        return
    for r in rows:
        click.echo(f"{r['name']:<8} {r['robots']} robots x {r['tasks']} tasks  {r['title']}")
