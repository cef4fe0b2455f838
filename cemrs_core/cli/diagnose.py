"""``cemrs diagnose``: model reconciliation, the changes of D under which the operator's foil wins."""

from __future__ import annotations

from typing import Any

import click

from cemrs_core.app.diagnosis.budgets import CHECKS, DEFAULT_BUDGET
from cemrs_core.app.options import absorb, global_options
from cemrs_core.cli.commands import loaded_plugins, session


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
@global_options
@click.pass_context
def diagnose_cmd(ctx: click.Context, scenario: str, foils: tuple[str, ...], also: tuple[str, ...], budget: int,
                 checks: int, **values: Any) -> None:
    """Which changes of SCENARIO's D would make the foil feasible and no longer than S.

    With an infeasible S (no --foil needed): which single values would make D feasible.
    """
    from cemrs_core.app.diagnosis.results import diagnosis_json
    from cemrs_core.app.diagnosis.search import diagnose
    from cemrs_core.app.output import dumps, question_lines
    from cemrs_core.app.sources import open_scenario
    from cemrs_core.model.questions import parse_question
    from cemrs_core.plugin.templates import render_segments

    s = absorb(ctx, values)
    plugins = loaded_plugins(ctx)
    domain = open_scenario(scenario, plugins)
    questions = [parse_question(text, domain) for text in foils]  # before planning: fail fast
    others = [[parse_question(q, domain) for q in group.split(";") if q.strip()] for group in also]
    work = session(s, plugins, explainer=False)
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
