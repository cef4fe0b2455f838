"""cemrs new-plugin: each kind's skeleton installs, is discovered, passes its own tests and runs.

The skeletons are generated, pip-installed (each into a folder of its own, as a
user who wrote just that plugin would have it) and their own test suites run once per
module, two at a time: the machine has two cores and each step is a fresh process.
"""

from __future__ import annotations

import csv
import json
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from conftest import ROOT, run_cli

NAMES = {"planner": "nearest_first", "explainer": "terse", "templates": "fr", "operator": "curious",
         "comparator": "travel", "filter": "minute"}
PROVIDES = {"planner": "planner", "explainer": "explainer", "templates": "template pack", "operator": "operator",
            "comparator": "comparator", "filter": "filter"}
EN = ROOT / "plugins" / "templates_en" / "cemrs_templates_en" / "templates"
FOIL = "dumptruck1 -> D1"


@dataclass
class Made:
    kind: str
    name: str
    folder: Path
    site: Path
    written: subprocess.CompletedProcess[str]
    installed: subprocess.CompletedProcess[str] | None = None
    tests: subprocess.CompletedProcess[str] | None = None
    env: dict[str, str] = field(default_factory=dict)

    @property
    def package(self) -> Path:
        return self.folder / f"cemrs_{self.name}"


def _pythonpath(*sites: Path) -> dict[str, str]:
    return {"PYTHONPATH": os.pathsep.join([*map(str, sites), os.environ.get("PYTHONPATH", "")])}


def _make(work: Path, kind: str, name: str) -> Made:
    """Generate, install into a folder, run the skeleton's own tests: what its README says."""
    args: tuple[str, ...]
    if kind == "explainer":  # DIR left out: ./cemrs-NAME in the working folder
        folder, args = work / f"cemrs-{name}", ("new-plugin", kind, name)
    else:
        folder = work / f"my-{kind}"
        args = ("new-plugin", kind, name, folder.name)
    made = Made(kind, name, folder, work / f"site-{kind}", run_cli(*args, cwd=work))
    if made.written.returncode != 0:
        return made
    made.installed = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "--no-input", "--target", str(made.site), str(folder)],
        capture_output=True, text=True, timeout=600, cwd=work,
    )
    made.env = _pythonpath(made.site)
    made.tests = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(folder / "tests")],
        capture_output=True, text=True, timeout=600, cwd=folder, env={**os.environ, **made.env},
    )
    return made


@pytest.fixture(scope="module")
def made(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Made]:
    work = tmp_path_factory.mktemp("new-plugin")
    with ThreadPoolExecutor(max_workers=2) as pool:
        futures = {kind: pool.submit(_make, work, kind, name) for kind, name in NAMES.items()}
        return {kind: future.result() for kind, future in futures.items()}


@pytest.fixture(params=list(NAMES))
def skeleton(request: pytest.FixtureRequest, made: dict[str, Made]) -> Made:
    one = made[request.param]
    assert one.written.returncode == 0, one.written.stderr
    assert one.installed is not None and one.installed.returncode == 0, one.installed and one.installed.stderr
    return one


def test_new_plugin_writes_a_package_and_says_what_to_run_next(skeleton: Made) -> None:
    name, shown = skeleton.name, f"./{skeleton.folder.name}"
    err = skeleton.written.stderr
    assert skeleton.written.stdout == ""
    assert f"plugin '{name}' (package cemrs_{name}) in {shown}:" in err
    for file in ("pyproject.toml", "README.md", f"cemrs_{name}/plugin.py", "tests/test_contract.py"):
        assert (skeleton.folder / file).is_file() and f"    {file}\n" in err, file
    assert f"    pip install -e {shown}\n" in err and f"    pytest {shown}/tests\n" in err
    pyproject = (skeleton.folder / "pyproject.toml").read_text()
    assert f'name = "cemrs-{name.replace("_", "-")}"' in pyproject
    assert f'[project.entry-points.cemrs]\n{name} = "cemrs_{name}.plugin"' in pyproject
    contract = [ln for ln in (skeleton.folder / "tests" / "test_contract.py").read_text().splitlines()
                if ln.startswith("Test")]
    assert contract == [f'Test{PROVIDES[skeleton.kind].title().replace(" ", "")}Contract = '
                        f'{PROVIDES[skeleton.kind].replace(" ", "_")}_contract("{name}")']
    for path in skeleton.folder.rglob("*"):
        if path.is_file() and "build" not in path.parts and ".egg-info" not in str(path):
            text = path.read_text()
            assert "NotImplementedError" not in text and "TODO" not in text, path
            assert "{{" not in text or path.suffix == ".j2", f"{path}: copier left a placeholder"


def test_the_skeleton_installs_quietly_editable_too(skeleton: Made, tmp_path: Path) -> None:
    # pip install -e, as the skeleton's README says (into a prefix of its own: this
    # environment stays as it is)
    editable = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "--no-input", "--prefix", str(tmp_path / "env"),
         "-e", str(skeleton.folder)], capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert editable.returncode == 0, editable.stdout + editable.stderr
    for done in (skeleton.installed, editable):
        assert done is not None
        noise = [ln for ln in (done.stdout + done.stderr).splitlines()
                 if "warn" in ln.lower() and "Location 'file:" not in ln]  # the machine's pip index config
        assert noise == [], "\n".join(noise)


def test_cemrs_plugins_lists_each_skeleton_from_its_distribution(made: dict[str, Made]) -> None:
    result = run_cli("plugins", "--format", "json", env=_pythonpath(*(m.site for m in made.values())))
    assert result.returncode == 0, result.stderr
    plugins = {p["name"]: p for p in json.loads(result.stdout)["plugins"]}
    for kind, name in NAMES.items():
        entry = plugins[name]
        assert entry["distribution"] == f"cemrs-{name.replace('_', '-')}" and entry["version"] == "0.1.0"
        assert entry["error"] is None
        assert [(p["kind"], p["name"]) for p in entry["provides"]] == [(PROVIDES[kind], name)]


def test_the_skeleton_passes_its_own_contract_tests(skeleton: Made) -> None:
    assert skeleton.tests is not None
    out = skeleton.tests.stdout + skeleton.tests.stderr
    assert skeleton.tests.returncode == 0, out
    passed = re.search(r"(\d+) passed", out)
    assert passed is not None and int(passed.group(1)) >= 2, out  # the contract suite was collected and ran


def test_skeletons_lint_clean_even_with_the_longest_name(tmp_path: Path) -> None:
    from cemrs_scaffold.generate import write

    name = "a_plugin_name_as_long_as_the_rule_allows"
    assert len(name) == 40
    ruff = Path(sys.executable).with_name("ruff")
    for kind in NAMES:
        folder = write(kind, name, tmp_path / kind).directory
        result = subprocess.run([str(ruff), "check", "--quiet", "."], capture_output=True, text=True,
                                cwd=folder, timeout=120)
        assert result.returncode == 0, f"{kind}: {result.stdout}{result.stderr}"


def _cli(*runs: tuple[tuple[str, ...], dict[str, str]]) -> list[subprocess.CompletedProcess[str]]:
    """Several independent ``cemrs`` runs, two at a time."""
    with ThreadPoolExecutor(max_workers=2) as pool:
        return list(pool.map(lambda run: run_cli(*run[0], env=run[1]), runs))


def test_the_generated_planner_plans_sar_1_with_either_preference(made: dict[str, Made]) -> None:
    planner = made["planner"]
    name = planner.name
    result, idle = _cli((("--planner", name, "plan", "sar-1", "--format", "json"), planner.env),
                        (("--planner", name, "--planner-opt", "prefer=idle", "plan", "sar-1"), planner.env))
    assert result.returncode == 0, result.stderr  # the session checks it against the timing semantics
    plan = json.loads(result.stdout)
    assert plan["planner"] == name and plan["solution"]["feasible"]
    assert all(plan["solution"]["allocation"].values()), plan["solution"]["allocation"]
    assert idle.returncode == 0 and "Makespan:" in idle.stdout, idle.stderr


def test_the_generated_explainer_words_the_makespan_or_the_causes(made: dict[str, Made]) -> None:
    explainer = made["explainer"]
    name = explainer.name
    result, cannot = _cli(
        (("--explainer", name, "explain", "sar-1", "--foil", FOIL, "--format", "json", "--no-timings"), explainer.env),
        (("--explainer", name, "explain", "sar-1", "--foil", "D3: dumptruck1 => ambulance1"), explainer.env))
    assert result.returncode == 0, result.stderr
    answer = json.loads(result.stdout)
    assert answer["explainer"] == name and answer["feasible"] is True
    span = next(f for f in answer["factors"] if f["kind"] == "makespan")
    more = f"{span['change'] * 100:.0f}% more time: {span['system'] / 60:.2f} minutes -> {span['foil'] / 60:.2f}"
    assert answer["text"].startswith(f"User's solution takes {more} minutes"), answer["text"]
    assert cannot.returncode == 0, cannot.stderr
    assert "The user's solution is infeasible:" in cannot.stdout
    assert "* D3 needs capacity 4200, but [ambulance1] provide 2500" in cannot.stdout


def test_the_generated_pack_starts_as_the_english_pack_and_words_any_explainer(made: dict[str, Made]) -> None:
    pack = made["templates"]
    copied = pack.package / "templates"
    # every template, Table III's wording in paper/ included
    assert sorted(p.relative_to(copied).as_posix() for p in copied.rglob("*.j2")) == \
        sorted(p.relative_to(EN).as_posix() for p in EN.rglob("*.j2"))
    assert (copied / "paper" / "cemrs_explanation.j2").is_file()
    for template in EN.rglob("*.j2"):
        name = template.relative_to(EN)
        assert (copied / name).read_bytes() == template.read_bytes(), name
    # with the generated explainer installed too: its own template, the pack's question lines
    both = _pythonpath(pack.site, made["explainer"].site)
    runs = _cli(*((("--templates", pack.name, "--explainer", e, "explain", "sar-1", "--foil", FOIL), both)
                  for e in ("cemrs", made["explainer"].name)))
    for result, lead in zip(runs, ("Your plan takes", "User's solution takes"), strict=True):
        assert result.returncode == 0, result.stderr
        assert result.stdout.startswith("Q: Why is dumptruck1 not assigned to D1?\n")
        assert lead in result.stdout  # cemrs in the pack's words, the new explainer in its own template's
    # the installed pack ships paper/ too: Table III's wording from the pack itself
    (paper,) = _cli((("--templates", pack.name, "--explainer-opt", "style=paper", "explain", "sar-1", "--foil", FOIL),
                     pack.env))
    assert paper.returncode == 0, paper.stderr
    assert paper.stdout.splitlines()[1].startswith("Task and Robot Capabilities Comparison (vectors: ")


def test_the_generated_operator_plays_a_study_and_repairs_what_it_is_shown(made: dict[str, Made],
                                                                            tmp_path: Path) -> None:
    operator = made["operator"]
    wrong = tmp_path / "wrong.yaml"
    corrupt = run_cli("corrupt", "sar-2", "--robot-errors", "2", "--task-errors", "1", "--seed", "3", "-o", str(wrong))
    assert corrupt.returncode == 0, corrupt.stderr
    out = tmp_path / "out"
    study = run_cli("study", str(wrong), "--operator", operator.name, "--operator", f"{operator.name}:patience=0",
                    "--seeds", "2", "--in-process", "-o", str(out), env=operator.env)
    assert study.returncode == 0, study.stderr
    with (out / "runs.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert [(r["operator"], r["seed"]) for r in rows] == [
        (operator.name, "0"), (operator.name, "1"), (f"{operator.name}:patience=0", "0"),
        (f"{operator.name}:patience=0", "1")]
    assert all(r["error"] == "" for r in rows), [r["error"] for r in rows]
    asking, silent = rows[:2], rows[2:]
    assert all(int(r["foils"]) >= 1 and int(r["repairs"]) >= 1 for r in asking), asking
    assert all(int(r["extraneous"]) == 0 for r in asking)  # it repairs only values that are wrong
    assert all(r["foils"] == "0" and r["repairs"] == "0" for r in silent)  # patience 0: it only judges S


def test_the_generated_comparator_adds_its_distance_to_the_answer(made: dict[str, Made]) -> None:
    comparator = made["comparator"]
    args = ("--comparator", comparator.name, "explain", "sar-1", "--foil", FOIL)
    text, document = _cli((args, comparator.env), ((*args, "--format", "json", "--no-timings"), comparator.env))
    assert text.returncode == 0 and document.returncode == 0, text.stderr + document.stderr
    distance = [f for f in json.loads(document.stdout)["factors"] if f["kind"] == "distance"]
    assert [f["subject"] for f in distance] == ["dumptruck1", "firetruck1", "firetruck2", "ambulance1"]
    assert all(f["label"] == "distance travelled" and f["unit"] == "m" for f in distance)
    truck = distance[0]
    assert truck["critical"] and truck["foil"] > truck["system"] > 0
    assert f"  distance travelled of dumptruck1: {truck['system']} -> {truck['foil']} m (" in text.stdout


def test_the_generated_filter_leaves_out_a_time_that_moves_less_than_a_minute(made: dict[str, Made]) -> None:
    minute = made["filter"]
    args = ("explain", "sar-2", "--foil", "dumptruck1 -> D1", "--format", "json", "--no-timings")
    ours, threshold = _cli((("--filter", minute.name, *args), minute.env), (args, minute.env))
    assert ours.returncode == 0 and threshold.returncode == 0, ours.stderr + threshold.stderr

    def critical(result: subprocess.CompletedProcess[str]) -> dict[tuple[str, str | None], float | None]:
        return {(f["kind"], f["subject"]): None if f["change"] is None else f["foil"] - f["system"]
                for f in json.loads(result.stdout)["factors"] if f["critical"]}

    mine, paper = critical(ours), critical(threshold)
    assert set(mine) < set(paper)
    left_out = {k: v for k, v in paper.items() if k not in mine}
    assert ("task_time", "D1") in left_out and all(v is not None and abs(v) < 60 for v in left_out.values())


def test_new_plugin_help_lists_its_own_options_only() -> None:
    result = run_cli("new-plugin", "--help")
    assert result.returncode == 0, result.stderr
    options = re.findall(r"^  (-[\w-]+(?:, -[\w-]+)?)", result.stdout.split("Options:")[1], flags=re.M)
    assert options == ["--force", "--debug", "-h, --help"], result.stdout
    assert result.stdout.startswith("Usage: cemrs new-plugin [OPTIONS] KIND NAME [DIR]\n")
    assert "KIND is planner, explainer, templates (a template pack), operator" in result.stdout


def test_a_global_option_new_plugin_does_not_take_is_refused(tmp_path: Path) -> None:
    for args in (("--planner", "itags", "new-plugin", "planner", "mine"), ("new-plugin", "planner", "mine", "-Z", "0")):
        result = run_cli(*args, cwd=tmp_path)
        assert result.returncode == 2
        flag = "--planner" if "--planner" in args else "--threshold"
        assert result.stderr == f"cemrs: error: new-plugin takes no {flag}: its options are --force and --debug\n"
        assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(("args", "message"), [
    (("robot", "x"), "cemrs: error: unknown plugin kind 'robot'; kinds: planner, explainer, templates, operator, "
                     "comparator, filter"),
    (("planner", "Bad-Name"), "cemrs: error: plugin name 'Bad-Name' is not allowed: use lower-case letters, "
                              "digits and _, starting with a letter"),
    (("explainer", "core"), "cemrs: error: plugin name 'core' is taken: package cemrs_core is already installed"),
])
def test_a_bad_kind_or_name_is_one_line_and_writes_nothing(tmp_path: Path, args: tuple[str, str], message: str) -> None:
    result = run_cli("new-plugin", *args, cwd=tmp_path)
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1 and result.stderr.startswith(message), result.stderr
    assert list(tmp_path.iterdir()) == []


def test_a_folder_that_is_not_empty_needs_force(tmp_path: Path) -> None:
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "notes.txt").write_text("keep me\n")
    refused = run_cli("new-plugin", "templates", "fr", str(folder))
    assert refused.returncode == 2
    assert refused.stderr == (f"cemrs: error: {folder} exists and is not empty; "
                              "give --force to write the skeleton into it\n")
    assert [p.name for p in folder.iterdir()] == ["notes.txt"]
    forced = run_cli("new-plugin", "templates", "fr", str(folder), "--force")
    assert forced.returncode == 0, forced.stderr
    assert (folder / "cemrs_fr" / "templates" / "cemrs_explanation.j2").is_file()
    assert (folder / "notes.txt").read_text() == "keep me\n" and "notes.txt" not in forced.stderr
