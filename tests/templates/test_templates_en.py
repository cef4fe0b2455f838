"""Pack ``en`` through the CLI: overriding single templates, and clear template errors."""

from __future__ import annotations

import json

from conftest import run_cli

FOIL = "dumptruck1 -> D1"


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
    assert text.startswith("Task and Robot Capabilities Comparison")  # still the pack's part
    assert "User's solution" not in text  # the pack's schedule part is replaced
    d1 = next(f for f in data["factors"] if f["kind"] == "task_time" and f["subject"] == "D1")
    assert d1["critical"] and f"D1: {d1['system'] / 60:.2f} -> {d1['foil'] / 60:.2f} min" in text


def test_a_pack_without_the_explainers_template_is_named(plugin_site) -> None:
    env = plugin_site("cemrs-bare", {
        "cemrs_bare/__init__.py": "",
        "cemrs_bare/plugin.py": """
            from cemrs_core import TemplatePackSpec, hookimpl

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
    assert f"template pack 'en', template 'cemrs_schedule' ({here} from --template-dir): TypeError" in line
    assert "explainer 'cemrs' failed" not in line


def test_the_question_lines_come_from_the_pack(tmp_path) -> None:
    (tmp_path / "questions.j2").write_text("{% for q in questions %}QUESTION {{ q.kind }} {{ q.robot }}\n{% endfor %}")
    result = explain("--template-dir", str(tmp_path))
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("QUESTION why_not dumptruck1\n") and "Q: " not in result.stdout
