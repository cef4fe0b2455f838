"""Plugins own their commands: the ``cemrs_subcommands`` hook adds ``cemrs NAME``."""

from __future__ import annotations

import json

from conftest import run_cli

HELLO = """
    import click
    from cemrs_core.plugin import CemrsError, SubcommandSpec, hookimpl

    @click.command("hello")
    @click.argument("who")
    def hello(who):
        '''Greet WHO.'''
        if not who.isalpha():
            raise CemrsError(f"'{who}' is not a name")
        click.echo(f"hello {who}")

    @hookimpl
    def cemrs_subcommands():
        return [SubcommandSpec(name="hello", description="say hello", command=hello)]
"""


def test_a_plugin_command_runs_is_listed_and_reports_errors_in_one_line(plugin_site):
    env = plugin_site("cemrs-hello", {"cemrs_hello.py": HELLO}, {"hello": "cemrs_hello"})
    ok = run_cli("hello", "world", env=env)
    assert ok.returncode == 0 and ok.stdout == "hello world\n", ok.stderr
    assert "hello" in run_cli("--help", env=env).stdout
    bad = run_cli("hello", "42", "--debug", env=env)
    assert bad.returncode == 2 and bad.stderr.strip().splitlines()[-1] == "cemrs: error: '42' is not a name"
    listed = json.loads(run_cli("plugins", "--format", "json", env=env).stdout)["plugins"]
    provides = {(p["name"], k["kind"], k["name"]) for p in listed for k in p["provides"]}
    assert ("hello", "subcommand", "hello") in provides


ASKING = """
    import click
    from cemrs_core.app import CommandContext, pass_command_context
    from cemrs_core.plugin import SubcommandSpec, hookimpl

    @click.command("ask")
    @click.option("--seed", "own_seed", default="mine", help="A --seed of its own.")
    @pass_command_context
    def ask(cc: CommandContext, own_seed: str) -> None:
        '''Print what the context says.'''
        s = cc.settings
        click.echo(f"{s.planner} {s.format} {s.threshold} {s.seed} {own_seed} {','.join(cc.given)} "
                   f"{'itags' in cc.plugins.names('planner')}")

    @hookimpl
    def cemrs_subcommands():
        return [SubcommandSpec(name="ask", description="print the context", command=ask,
                               listed_options=("planner",))]
"""


def test_a_plugin_command_is_handed_the_context_with_the_global_options_from_either_side(plugin_site):
    env = plugin_site("cemrs-ask", {"cemrs_ask.py": ASKING}, {"ask": "cemrs_ask"})
    ran = run_cli("--planner", "exact", "-Z", "0.3", "--seed", "4", "ask", "--format", "json", "-Z", "0.2",
                  "--seed", "7", env=env)
    # after the command wins; its own --seed is its own, the global one only before it
    assert ran.returncode == 0 and ran.stdout == "exact json 0.2 4 7 planner,threshold,format,seed True\n", ran.stderr
    assert run_cli("ask", env=env).stdout == "itags text 0.1 0 mine  True\n"
    shown = run_cli("ask", "--help", env=env).stdout
    assert "--planner" in shown and "--format" not in shown and "A --seed of its own." in shown
    assert "--no-check" not in shown and run_cli("ask", "--no-check", env=env).returncode == 0  # hidden, taken


def test_import_itags_is_the_itags_plugins_command():
    listed = json.loads(run_cli("plugins", "--format", "json").stdout)["plugins"]
    itags = next(p for p in listed if p["name"] == "itags")
    assert {"kind": "subcommand", "name": "import-itags", "options": {}} in itags["provides"]
    assert "cemrs_subcommands" in itags["hooks"]


def test_a_command_that_clashes_with_a_builtin_is_named(plugin_site):
    clash = HELLO.replace('SubcommandSpec(name="hello"', 'SubcommandSpec(name="plan"')
    env = plugin_site("cemrs-clash", {"cemrs_clash.py": clash}, {"clash": "cemrs_clash"})
    for args in (("plugins",), ("plan", "sar-1"), ("--help",)):  # every command that loads the plugins
        result = run_cli(*args, env=env)
        assert result.returncode == 2, args
        assert result.stderr.strip() == "cemrs: error: plugin 'clash' adds command 'plan', which cemrs already has"
    assert run_cli("scenarios", env=env).returncode == 0  # it needs no plugin, so none is loaded


LAZY_HOOK = """
    from cemrs_core.plugin import SubcommandSpec, hookimpl

    @hookimpl
    def cemrs_subcommands():
        return [SubcommandSpec(name="hello", description="say hello", command="cemrs_hello_cmd:hello"),
                SubcommandSpec(name="broken", description="a reference to nothing", command="cemrs_hello_cmd:nope")]
"""
LAZY_CMD = HELLO.split("@hookimpl")[0] + "    print('imported', file=__import__('sys').stderr)\n"


def test_a_command_given_by_reference_is_imported_only_when_it_runs(plugin_site):
    env = plugin_site("cemrs-hello", {"cemrs_hello.py": LAZY_HOOK, "cemrs_hello_cmd.py": LAZY_CMD},
                      {"hello": "cemrs_hello"})
    listing = run_cli("--help", env=env)
    assert "Say hello" in listing.stdout and "imported" not in listing.stderr  # listed by its description
    ok = run_cli("hello", "world", env=env)
    assert ok.returncode == 0 and ok.stdout == "hello world\n" and "imported" in ok.stderr
    assert run_cli("hello", "--help", env=env).stdout.count("Greet WHO.") == 1
    broken = run_cli("broken", env=env)
    assert broken.returncode == 2 and "Traceback" not in broken.stderr
    assert broken.stderr.strip().splitlines()[-1].startswith(
        "cemrs: error: command 'broken': cannot import 'cemrs_hello_cmd:nope'")
