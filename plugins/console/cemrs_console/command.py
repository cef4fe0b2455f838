"""``cemrs serve``: the operator console on this machine (loopback unless told otherwise).

The global options given to it (``--planner``, ``--explainer``, ``--templates``, ``-Z``,
``--seed``) are the defaults of new sessions, which a page may change; ``--planner-opt``,
``--explainer-opt``, ``--comparator``, ``--filter``, ``--template-dir`` and ``--no-check``
hold for every session of the server. FastAPI and uvicorn load only here, not with the
plugin: every ``cemrs`` command loads the plugin.
"""

from __future__ import annotations

import ipaddress
import threading
import webbrowser
from pathlib import Path

import click

from cemrs_console.config import Choices, ConsoleConfig, default_db
from cemrs_core.app import CommandContext, pass_command_context
from cemrs_core.plugin import CemrsError

LOOPBACK_NAMES = ("127.0.0.1", "localhost", "::1", "[::1]")


def is_loopback(host: str) -> bool:
    if host in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def build_config(cc: CommandContext, scenario: str | None, db: Path | None, host: str) -> ConsoleConfig:
    s = cc.settings
    if s.format == "json":
        raise CemrsError("serve: --format json is not supported; the console's JSON API is at /api (see /docs)")
    if scenario is not None:
        from cemrs_core.app import load_with_truth

        load_with_truth(scenario)  # a scenario that does not load is one line now, not on the page
    folder = Path(scenario).resolve().parent if scenario is not None and Path(scenario).is_file() else Path.cwd()
    defaults = Choices(planner=s.planner, explainer=s.explainer, templates=s.templates, threshold=s.threshold,
                       seed=s.seed)
    try:  # a malformed --planner-opt is one line before the server starts, with no pointer to --help
        planner_options, explainer_options = cc.planner_options, cc.explainer_options
    except click.UsageError as exc:
        raise CemrsError(exc.message) from None
    loopback = is_loopback(host)
    return ConsoleConfig(
        db=(db if db is not None else default_db(scenario)).resolve(), scenario=scenario, folder=folder,
        defaults=defaults, planner_options=planner_options, explainer_options=explainer_options,
        comparator=s.comparator, filter=s.filter, template_dir=s.template_dir, check=not s.no_check,
        allowed_hosts=(*LOOPBACK_NAMES, host) if loopback else ("*",))


@click.command("serve")
@click.argument("scenario", required=False)
@click.option("--host", default="127.0.0.1", show_default=True,
              help="Address to listen on; anything but loopback lets other machines use the console.")
@click.option("--port", type=click.IntRange(0, 65535), default=8000, show_default=True,
              help="Port to listen on (0: any free port).")
@click.option("--open", "open_browser", is_flag=True, help="Open the console in the web browser.")
@click.option("--db", type=click.Path(dir_okay=False, path_type=Path),
              help="SQLite database of the sessions (default: SCENARIO's stem + .console.db beside it, "
                   "or cemrs-console.db here).")
@pass_command_context
def serve_cmd(cc: CommandContext, scenario: str | None, host: str, port: int, open_browser: bool,
              db: Path | None) -> None:
    """Serve the operator console for SCENARIO (a file or a built-in name; default sar-1).

    \b
    cemrs serve sar-1 --open
    cemrs serve study/study-2.yaml --explainer cmaoe     # study mode: the file has a truth block
    """
    from cemrs_console.app import create_app  # the web stack loads for this command only
    from cemrs_console.server import listen, serve

    config = build_config(cc, scenario, db, host)
    sock = listen(host, port)
    app = create_app(config, cc.plugins, warm=True)
    bound = sock.getsockname()[1]
    shown = f"[{host.strip('[]')}]" if ":" in host else host
    url = f"http://{shown}:{bound}/"
    click.echo(f"cemrs: console at {url} (sessions in {config.db}); Ctrl+C stops it", err=True)
    if not is_loopback(host):
        click.echo(f"cemrs: warning: listening on {host}: anyone who reaches this machine can use the console",
                   err=True)
    if open_browser:
        threading.Timer(0.5, webbrowser.open, args=(url,)).start()
    serve(app, sock)
    click.echo("cemrs: console stopped; every session is in the database", err=True)
