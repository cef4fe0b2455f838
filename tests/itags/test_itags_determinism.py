"""Same input and seed, same plan: across processes, across call orders, on the CLI."""

from __future__ import annotations

import json
import subprocess
import sys
from collections.abc import Callable

Cli = Callable[..., subprocess.CompletedProcess[str]]


def _solution(proc: subprocess.CompletedProcess[str]) -> str:
    assert proc.returncode == 0, proc.stderr
    return json.dumps(json.loads(proc.stdout)["solution"], sort_keys=True)


def test_two_processes_print_the_same_plan_and_nothing_on_stderr(cli: Cli) -> None:
    first = cli("--format", "json", "--seed", "3", "plan", "sar-2")
    second = cli("--format", "json", "--seed", "3", "plan", "sar-2")
    assert _solution(first) == _solution(second)
    assert first.stderr == "" and second.stderr == ""
    stats = json.loads(first.stdout)["stats"]
    for key in ("plan_seconds", "nodes_expanded", "scheduler_calls", "motion_queries",
                "motion_cache_hits"):
        assert key in stats


def test_planner_options_come_from_the_command_line(cli: Cli) -> None:
    proc = cli("--format", "json", "plan", "sar-1", "--planner-opt", "node_budget=1")
    stats = json.loads(proc.stdout)["stats"]
    assert proc.returncode == 0, proc.stderr
    assert stats["nodes_expanded"] == 1 and stats["search_limit"] == "nodes"
    assert json.loads(proc.stdout)["solution"]["feasible"]


SCRIPT = """
import json, sys
from cemrs_core.scenarios.generate import sar_problem
from cemrs_core.scenarios.loader import load_scenario
from cemrs_itags.options import ItagsOptions
from cemrs_itags.planner import ItagsPlanner
options = ItagsOptions(roadmap_milestones=150)
if sys.argv[1] == "after-other-work":
    ItagsPlanner(options, seed=9).plan(load_scenario("sar-3"))
    ItagsPlanner(options, seed=4).plan(sar_problem(5, 9, seed=22))  # another town
    ItagsPlanner(options, seed=9).plan(sar_problem(5, 9, seed=21))  # this town, another seed
print(json.dumps(ItagsPlanner(options, seed=4).plan(sar_problem(5, 9, seed=21)).to_json()))
"""


def test_a_plan_does_not_depend_on_what_ran_before_in_the_process() -> None:
    runs = [subprocess.run([sys.executable, "-c", SCRIPT, mode], capture_output=True, text=True,
                           timeout=300, check=True).stdout for mode in ("alone", "after-other-work")]
    assert runs[0] == runs[1] and json.loads(runs[0])["feasible"]
