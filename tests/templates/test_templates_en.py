"""Pack ``en`` through the CLI: overriding single templates, and clear template errors."""

from __future__ import annotations

import json

from conftest import ROOT, run_cli

FOIL = "dumptruck1 -> D1"
EN = ROOT / "plugins" / "templates_en" / "cemrs_templates_en" / "templates"


def explain(*args: str, env: dict[str, str] | None = None):
    return run_cli(*args, "explain", "sar-1", "--foil", FOIL, env=env)


def error_line(result) -> str:
    assert result.returncode == 2, result.stdout + result.stderr
    assert "Traceback" not in result.stderr
    (line,) = [ln for ln in result.stderr.splitlines() if "error" in ln.lower()]
    return line


def test_a_template_dir_overrides_one_part_and_keeps_the_rest(tmp_path) -> None:
    (tmp_path / "cemrs_schedule.j2").write_text(
        "{% for f in critical if f.kind == 'task_time' %}{{ f.subject }}: {{ f.system|minutes }} -> "
        "{{ f.foil|minutes }} min\n{% endfor %}")
    result = explain("--template-dir", str(tmp_path), "--format", "json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    text = data["text"]
    assert text.startswith("Your plan takes ")  # still the pack's lead ...
    assert "\nD1 needs capacity 1150, an arm and a forklift.\n" in text  # ... and its teams
    assert "Times, the system's plan" not in text  # the pack's schedule part is replaced
    d1 = next(f for f in data["factors"] if f["kind"] == "task_time" and f["subject"] == "D1")
    assert d1["critical"] and f"D1: {d1['system'] / 60:.2f} -> {d1['foil'] / 60:.2f} min" in text


def test_a_template_reads_a_value_by_attribute_or_by_item_alike(tmp_path) -> None:
    # the values are typed views (cemrs_explain.values): a pack that reads them as mappings still works
    (tmp_path / "cemrs_explanation.j2").write_text(
        '{% for r in robots if r.listed %}{{ r.robot }} {{ r.parts.travel.shown }} '
        '{{ r["parts"]["travel"]["shown"] }} {{ r.parts["work"].shown }}\n{% endfor %}')
    result = explain("--template-dir", str(tmp_path))
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[1:] == ["dumptruck1 True True True", "firetruck1 False False True"]


def test_a_misspelt_field_of_a_view_names_the_view(tmp_path) -> None:
    (tmp_path / "cemrs_explanation.j2").write_text("{{ robots[0].prts }}\n")
    line = error_line(explain("--template-dir", str(tmp_path)))
    assert "'cemrs_explain.values.RobotView object' has no attribute 'prts'" in line


def test_a_pack_without_the_explainers_template_is_named(plugin_site) -> None:
    env = plugin_site("cemrs-bare", {
        "cemrs_bare/__init__.py": "",
        "cemrs_bare/plugin.py": """
            from cemrs_core.plugin import TemplatePackSpec, hookimpl

            @hookimpl
            def cemrs_template_packs():
                return [TemplatePackSpec(name="bare", description="no cemrs templates",
                                         package="cemrs_bare", directory="templates")]
        """,
        "cemrs_bare/templates/other.j2": "nothing for cemrs\n",
    }, {"bare": "cemrs_bare.plugin"})
    line = error_line(explain("--templates", "bare", env=env))
    assert "template pack 'bare' has no template 'cemrs_explanation'" in line


def test_an_undefined_value_names_pack_template_and_value(tmp_path) -> None:
    (tmp_path / "cemrs_explanation.j2").write_text("{{ makespan.system|minutes }} {{ no_such_value }}\n")
    line = error_line(explain("--template-dir", str(tmp_path)))
    here = tmp_path / "cemrs_explanation.j2"  # the override that failed, not the pack's own template
    assert f"template pack 'en', template 'cemrs_explanation' ({here} from --template-dir)" in line
    assert "no_such_value" in line


def test_a_syntax_error_names_pack_template_and_line(tmp_path) -> None:
    (tmp_path / "cemrs_explanation.j2").write_text("fine\n{% if %}\n")
    line = error_line(explain("--template-dir", str(tmp_path)))
    here = tmp_path / "cemrs_explanation.j2"
    assert f"template pack 'en', template 'cemrs_explanation' ({here} from --template-dir) line 2" in line


def test_an_error_in_an_included_part_names_that_part(tmp_path) -> None:
    (tmp_path / "cemrs_schedule.j2").write_text("{{ makespan.no_such_field }}\n")
    line = error_line(explain("--template-dir", str(tmp_path)))
    here = tmp_path / "cemrs_schedule.j2"
    assert f"template pack 'en', template 'cemrs_schedule' ({here} from --template-dir)" in line


def _pack_with_typo(plugin_site, macros: str, old: str, new: str) -> tuple[dict[str, str], int]:
    """The pack ``typo``: the English pack with ``old`` changed to ``new`` in its macro file
    ``macros`` (once); the environment that installs it, and the line of the change."""
    modules = {"cemrs_typo/__init__.py": "", "cemrs_typo/plugin.py": """
        from cemrs_core.plugin import TemplatePackSpec, hookimpl

        @hookimpl
        def cemrs_template_packs():
            return [TemplatePackSpec(name="typo", description="en, misspelt", package="cemrs_typo")]
    """}
    for path in EN.rglob("*.j2"):
        modules[f"cemrs_typo/templates/{path.relative_to(EN).as_posix()}"] = path.read_text()
    text = modules[f"cemrs_typo/templates/{macros}.j2"]
    assert text.count(old) == 1, old
    modules[f"cemrs_typo/templates/{macros}.j2"] = text.replace(old, new)
    line = text[:text.index(old)].count("\n") + 1
    # install_dist dedents each file: the templates are dedented already (they start at column 0)
    return plugin_site("cemrs-typo", modules, {"typo": "cemrs_typo.plugin"}), line


def test_a_typo_in_a_packs_macro_file_names_that_file_its_line_and_the_caller(plugin_site) -> None:
    env, line = _pack_with_typo(plugin_site, "cemrs_macros", "{{ n.name }} needs", "{{ n.nmae }} needs")
    message = error_line(explain("--templates", "typo", env=env))
    assert message.startswith(f"cemrs: error: template pack 'typo', template 'cemrs_macros' line {line}, "
                              "from 'cemrs_capabilities' line "), message
    assert message.endswith("'cemrs_explain.teams.Needs object' has no attribute 'nmae'")
    capabilities = (EN / "cemrs_capabilities.j2").read_text().splitlines()
    called = int(message.split("from 'cemrs_capabilities' line ")[1].split(":")[0])
    assert "m.teams(" in capabilities[called - 1], capabilities[called - 1]  # the call into the macro file


def test_a_syntax_error_in_a_macro_file_names_it_and_the_template_importing_it(plugin_site) -> None:
    env, line = _pack_with_typo(plugin_site, "cemrs_macros", "{% macro km(metres) -%}",
                                "{% macro km(metres) -%}{% if %}")
    message = error_line(explain("--templates", "typo", env=env))
    lead = (EN / "cemrs_lead.j2").read_text().splitlines()
    imports = next(n for n, text in enumerate(lead, 1) if 'import "cemrs_macros.j2"' in text)
    assert message == (f"cemrs: error: template pack 'typo', template 'cemrs_macros' line {line}, "
                       f"from 'cemrs_lead' line {imports}: Expected an expression, got 'end of statement block'")


def test_a_typo_in_the_paper_wordings_macro_file_names_its_folder_too(plugin_site) -> None:
    env, line = _pack_with_typo(plugin_site, "paper/cemrs_macros", "{% macro groups(gs) -%}",
                                "{% macro groups(gs) -%}{{ gs.no_such_field }}")
    message = error_line(run_cli("--templates", "typo", "--explainer-opt", "style=paper", "explain", "sar-1",
                                 "--foil", FOIL, env=env))
    assert f"template pack 'typo', template 'paper/cemrs_macros' line {line}, from 'paper/" in message, message
    assert message.endswith("has no attribute 'no_such_field'"), message


def test_a_missing_included_part_is_named(tmp_path) -> None:
    (tmp_path / "cemrs_explanation.j2").write_text('{% include "cemrs_no_such_part.j2" %}\n')
    line = error_line(explain("--template-dir", str(tmp_path)))
    assert "has no template 'cemrs_no_such_part'" in line


def test_a_template_dir_that_does_not_exist_is_an_error(tmp_path) -> None:
    line = error_line(explain("--template-dir", str(tmp_path / "nope")))
    assert "nope" in line and "does not exist" in line


def test_any_exception_inside_a_template_names_pack_and_template(tmp_path) -> None:
    # a filter given the wrong type raises TypeError inside jinja2, not a TemplateError
    (tmp_path / "cemrs_schedule.j2").write_text("{{ makespan|minutes }}\n")
    line = error_line(explain("--template-dir", str(tmp_path)))
    here = tmp_path / "cemrs_schedule.j2"
    assert f"template pack 'en', template 'cemrs_schedule' ({here} from --template-dir) line 1, " \
           "from 'cemrs_explanation' line " in line and ": TypeError: " in line
    assert "explainer 'cemrs' failed" not in line


def test_the_question_lines_come_from_the_pack(tmp_path) -> None:
    (tmp_path / "questions.j2").write_text("{% for q in questions %}QUESTION {{ q.kind }} {{ q.robot }}\n{% endfor %}")
    result = explain("--template-dir", str(tmp_path))
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("QUESTION why_not dumptruck1\n") and "Q: " not in result.stdout


def test_cemrs_plan_aligns_its_columns_however_long_a_team(tiny, tmp_path) -> None:
    # a team longer than the old fixed 32-character column pushed its numbers out of line
    for robot, name in zip(tiny["robots"], ("truck_with_a_rather_long_name", "arm_with_an_even_longer_name"),
                           strict=True):
        robot["name"] = name
    tiny["tasks"][0]["requires"] = {"capacity": 5, "arm": 1}  # both robots on A
    path = tmp_path / "long.json"
    path.write_text(json.dumps(tiny))
    result = run_cli("plan", str(path))
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    header = next(x for x in lines if x.startswith("task"))
    rows = lines[lines.index(header) + 1:lines.index("(times in minutes from the start)")]
    assert any("truck_with_a_rather_long_name, arm_with_an_even_longer_name" in r for r in rows)
    assert {len(r) for r in rows} == {len(header)}  # every row as wide as the header
    for column in ("start", "finish", "min"):  # each number ends under its heading
        end = header.index(column) + len(column)
        assert all(r[end - 1].isdigit() and (end == len(r) or r[end] == " ") for r in rows), column


def test_marked_values_split_into_segments_whose_texts_are_the_text() -> None:
    from cemrs_core.model.explanation import Segment
    from cemrs_core.plugin.templates import d, render_segments, split_marked

    marked = f"D1 needs {d('tasks.D1.requires.capacity', 'capacity 1150')} and {d('x', d('inner', 'an arm'))}."
    text, segments = split_marked(marked + "\ue001 stray")
    assert text == "D1 needs capacity 1150 and an arm. stray"  # no marker reaches the text
    assert segments == [Segment(text="D1 needs "), Segment(text="capacity 1150", entry="tasks.D1.requires.capacity"),
                        Segment(text=" and "), Segment(text="an arm", entry="x"), Segment(text=". stray")]

    class Plain:  # a renderer of its own, without segments: its text is one plain segment
        def render(self, template: str, **values: object) -> str:
            return "words"

    assert render_segments(Plain(), "t") == ("words", [Segment(text="words")])  # type: ignore[arg-type]
