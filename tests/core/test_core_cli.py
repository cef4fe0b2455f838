"""The command line as a user meets it: exit codes, one-line errors, JSON on stdout."""

from __future__ import annotations

import json

import pytest
import yaml
from conftest import run_cli

RAISING_PLANNER = """
from cemrs_core.plugin import PlannerSpec, hookimpl

class Boom:
    def plan(self, domain):
        raise KeyError("no such robot in my table")
    def complete(self, domain, allocation, orders=None):
        raise KeyError("x")

@hookimpl
def cemrs_planners():
    return [PlannerSpec(name="boom", description="raises", factory=lambda o, s: Boom())]
"""


def one_line_error(result, *fragments: str) -> str:
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    lines = [ln for ln in result.stderr.splitlines() if ln.startswith("cemrs: error:") or ln.startswith("Error:")]
    assert len(lines) == 1, result.stderr
    for f in fragments:
        assert f in lines[0], lines[0]
    return lines[0]


def test_scenarios_lists_builtins_as_text_and_json():
    text = run_cli("scenarios")
    assert text.returncode == 0 and "sar-1" in text.stdout and "4 robots x 7 tasks" in text.stdout
    data = json.loads(run_cli("scenarios", "--format", "json").stdout)
    assert [s["name"] for s in data["scenarios"]][:6] == [f"sar-{i}" for i in range(1, 7)]


def test_plugins_lists_builtins_with_distribution_and_json():
    text = run_cli("plugins")
    assert text.returncode == 0
    for kind, name, dist in [("planner", "itags", "cemrs-itags"), ("explainer", "cemrs", "cemrs-explain"),
                             ("explainer", "cmaoe", "cemrs-cmaoe"), ("template pack", "en", "cemrs-templates-en"),
                             ("comparator", "cemrs", "cemrs-explain"), ("filter", "threshold", "cemrs-explain"),
                             ("subcommand", "import-itags", "cemrs-itags")]:
        assert any(line.startswith(kind) and f" {name} " in line and f"{dist} 0.1.0" in line
                   for line in text.stdout.splitlines()), (kind, name, text.stdout)
    data = json.loads(run_cli("--format", "json", "plugins").stdout)
    itags = next(p for p in data["plugins"] if p["name"] == "itags")
    assert itags["distribution"] == "cemrs-itags" and itags["error"] is None
    assert ("planner", "itags") in [(p["kind"], p["name"]) for p in itags["provides"]]


def test_plugins_shows_a_load_failure(plugin_site):
    env = plugin_site("cemrs-broken", {"cemrs_broken.py": "raise ImportError('needs libfoo')\n"},
                      {"broken": "cemrs_broken"})
    result = run_cli("plugins", env=env)
    assert result.returncode == 0
    assert "broken" in result.stdout and "cemrs-broken 0.1" in result.stdout and "needs libfoo" in result.stdout
    strict = run_cli("plugins", env={**env, "CEMRS_STRICT_PLUGINS": "1"})
    one_line_error(strict, "plugin 'broken' from distribution cemrs-broken 0.1 failed to load")


def test_unknown_scenario():
    one_line_error(run_cli("plan", "sar-99"), "sar-99: no such file or built-in scenario", "sar-1")


def test_malformed_scenario_file(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: 1\ntraits: [a\n")
    one_line_error(run_cli("plan", str(bad)), "bad.yaml: not valid YAML at line")


def test_scenario_breaking_a_rule(tmp_path, tiny):
    tiny["robots"][0]["type"] = "boat"
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(tiny))
    one_line_error(run_cli("plan", str(path)), "unknown robot type 'boat'")


def test_unknown_planner_before_or_after_the_command():
    one_line_error(run_cli("--planner", "nope", "plan", "sar-1"), "unknown planner 'nope'; installed: ", "itags")
    one_line_error(run_cli("plan", "sar-1", "--planner", "nope"), "unknown planner 'nope'; installed: ", "itags")


def test_unknown_explainer_and_template_pack():
    one_line_error(run_cli("explain", "sar-1", "--foil", "firetruck1 -> D1", "--explainer", "x"),
                   "unknown explainer 'x'; installed: cemrs, cmaoe")
    one_line_error(run_cli("--templates", "fr", "explain", "sar-1", "--foil", "firetruck1 -> D1"),
                   "unknown template pack 'fr'; installed: en")


def test_unknown_robot_task_and_unreadable_foil():
    one_line_error(run_cli("explain", "sar-1", "--foil", "firetruck9 -> D1"),
                   "unknown robot 'firetruck9'", "robots: dumptruck1, firetruck1, firetruck2, ambulance1")
    one_line_error(run_cli("explain", "sar-1", "--foil", "why is D1 before X7"), "unknown task 'X7'", "tasks: D1")
    one_line_error(run_cli("explain", "sar-1", "--foil", "make firetruck1 do D1"), "cannot read foil", "'r -> t'")


def test_missing_foil_is_a_usage_error():
    result = run_cli("explain", "sar-1")
    assert result.returncode == 2 and "--foil" in result.stderr and "Traceback" not in result.stderr


def test_unknown_planner_option():
    one_line_error(run_cli("plan", "sar-1", "--planner-opt", "speed_of_light=3"),
                   "planner 'itags': unknown option 'speed_of_light'; options:")
    one_line_error(run_cli("plan", "sar-1", "--planner-opt", "w_apr"), "expected KEY=VALUE")


def test_a_plugin_that_raises_is_one_line_and_debug_shows_the_traceback(plugin_site):
    env = plugin_site("cemrs-boom", {"cemrs_boom.py": RAISING_PLANNER}, {"boom": "cemrs_boom"})
    result = run_cli("--planner", "boom", "plan", "sar-1", env=env)
    one_line_error(result, "planner 'boom' failed in plan: KeyError: 'no such robot in my table'")
    debug = run_cli("--planner", "boom", "plan", "sar-1", "--debug", env=env)
    assert debug.returncode == 2 and "Traceback" in debug.stderr and "cemrs_boom.py" in debug.stderr


@pytest.mark.parametrize("command", [["scenarios"], ["plugins"]])
def test_json_output_is_exactly_one_document(command):
    result = run_cli("--format", "json", *command)
    assert result.returncode == 0
    json.loads(result.stdout)  # one document and nothing else on stdout


def test_version_and_help():
    assert run_cli("--version").stdout.startswith("cemrs, version")
    help_text = run_cli("--help").stdout
    for command in ("plan", "explain", "plugins", "scenarios", "import-itags"):
        assert command in help_text


def test_out_of_range_threshold_and_seed_are_usage_errors():
    for args in (["-Z", "-1"], ["--seed", "-5"], ["--seed", str(2**40)]):
        result = run_cli("explain", "sar-1", "--foil", "firetruck1 -> D1", *args)
        assert result.returncode == 2 and "is not in the range" in result.stderr and "Traceback" not in result.stderr


def test_a_directory_is_not_a_scenario(tmp_path):
    one_line_error(run_cli("plan", str(tmp_path)), "is a directory, not a scenario file")


def test_explaining_an_infeasible_plan_says_why_there_is_nothing_to_contrast(tmp_path):
    from cemrs_core.scenarios.loader import load_scenario, save_scenario

    path = tmp_path / "impossible.yaml"
    save_scenario(load_scenario("sar-2").with_requirement("D3", "capacity", 99999), path)
    plan = run_cli("plan", str(path))
    assert plan.returncode == 0 and "No feasible plan:" in plan.stdout
    assert "D3 needs capacity 99999 but [dumptruck1, firetruck1, firetruck2, ambulance1] provide 10500" in plan.stdout
    assert "the whole team provides 10500" in plan.stderr  # the load-time warning
    one_line_error(run_cli("explain", str(path), "--foil", "firetruck1 -> D1"),
                   "the system's solution is infeasible (D3 needs capacity 99999")


def test_plugins_shows_each_planner_and_explainer_option_with_its_default():
    text = run_cli("plugins", "--options").stdout
    assert "--planner-opt w_apr=0.5, w_nsq=0.5" in text and "--operator expectant:patience=20,diagnose=False" in text
    plain = run_cli("plugins").stdout  # the quick listing names the flag instead
    assert "--planner-opt" not in plain and "cemrs plugins --options" in plain
    data = json.loads(run_cli("plugins", "--format", "json").stdout)
    itags = next(p for p in data["plugins"] if p["name"] == "itags")
    planner = next(p for p in itags["provides"] if p["kind"] == "planner")
    assert planner["options"]["w_nsq"]["default"] == 0.5 and planner["options"]["w_nsq"]["description"]
