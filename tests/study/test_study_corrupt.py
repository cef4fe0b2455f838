"""cemrs corrupt: the study's errors injected into D, with the truth recorded beside them."""

from __future__ import annotations

import json

import pytest
import yaml
from study_support import cemrs, error_line

from cemrs_core.app import load_with_truth
from cemrs_core.plugin import all_entries, binary_traits, differences, load_scenario, save_scenario, value_of
from cemrs_study.corrupt import FACTORS, STUDY_ERRORS, candidates, inject


@pytest.fixture(scope="module")
def sar2():
    return load_scenario("sar-2")


def _groups(truth):
    groups = [e.group for e in truth.injected()]
    return tuple(groups.count(g) for g in ("robot", "task", "speed"))


@pytest.mark.parametrize("errors", [(3, 1, 1), (0, 5, 0), (2, 2, 1), (12, 0, 3), (0, 0, 0)])
def test_each_kind_gets_as_many_errors_as_asked_and_each_really_changed(sar2, errors):
    for seed in range(5):
        wrong, truth = inject(sar2, errors, seed)
        assert _groups(truth) == errors
        changed = {e for e, _, _ in differences(wrong, sar2)}
        assert changed == set(truth.injected())  # every injected entry differs, nothing else does
        assert differences(truth.domain(wrong), sar2) == []  # the truth block undoes the corruption exactly


def test_binary_traits_are_flipped_and_amounts_and_speeds_scaled_by_a_listed_factor(sar2):
    binary = binary_traits(sar2)
    assert binary == {"stretcher", "arm", "forklift"}
    seen_flips = seen_scales = 0
    for seed in range(40):
        wrong, truth = inject(sar2, (3, 5, 2), seed)
        for entry, true in truth.entries:
            assert true == value_of(sar2, entry)
            now = value_of(wrong, entry)
            if entry.trait in binary:
                assert now == 1 - true
                seen_flips += 1
            else:
                assert true != 0 and now / true in FACTORS
                seen_scales += 1
    assert seen_flips and seen_scales


def test_only_entries_whose_change_is_real_are_candidates(sar2):
    binary = binary_traits(sar2)
    for group in ("robot", "task", "speed"):
        pool = set(candidates(sar2, group))
        for entry in (e for e in all_entries(sar2) if e.group == group):
            real = entry.kind == "speed" or entry.trait in binary or value_of(sar2, entry) != 0
            assert (entry in pool) == real, entry
    assert len(candidates(sar2, "speed")) == 3 and len(candidates(sar2, "robot")) == 12


def test_no_entry_is_changed_twice(sar2):
    for seed in range(40):
        _, truth = inject(sar2, (6, 8, 3), seed)
        assert len(set(truth.injected())) == len(truth.injected()) == 17


def test_the_file_is_a_valid_scenario_with_its_truth_and_the_same_seed_writes_the_same_bytes(tmp_path, capsys):
    args = ["corrupt", "sar-2", "--robot-errors", "3", "--task-errors", "1", "--speed-errors", "1", "--seed", "7"]
    first, again, other = tmp_path / "a.yaml", tmp_path / "b.yaml", tmp_path / "c.yaml"
    ran = cemrs(capsys, *args, "-o", str(first))
    assert ran.code == 0 and f"wrote {first} (3 robot, 1 task, 1 speed errors, seed 7)" in ran.err
    assert cemrs(capsys, *args, "-o", str(again)).code == 0
    assert cemrs(capsys, *args[:-1], "8", "-o", str(other)).code == 0
    assert first.read_bytes() == again.read_bytes() != other.read_bytes()
    domain, truth = load_with_truth(first)
    assert truth is not None and _groups(truth) == (3, 1, 1)
    assert differences(truth.domain(domain), load_scenario("sar-2")) == []
    block = yaml.safe_load(first.read_text())["truth"]
    assert [b["entry"] for b in block] == [e.path for e in truth.injected()]
    assert all(b["corrupted"] == value_of(domain, e) for b, e in zip(block, truth.injected(), strict=True))
    assert not list(tmp_path.glob("*.tmp"))  # written through a temporary file, renamed into place


def _without_stats(data):
    """The output without its counters (the second plan in a process hits the motion cache)."""
    if isinstance(data, dict):
        return {k: _without_stats(v) for k, v in data.items() if k != "stats"}
    return [_without_stats(v) for v in data] if isinstance(data, list) else data


def test_plan_and_explain_ignore_the_truth_block(tmp_path, capsys):
    with_truth = tmp_path / "wrong.yaml"
    assert cemrs(capsys, "corrupt", "sar-2", "--robot-errors", "2", "--speed-errors", "1", "--seed", "2",
                 "-o", str(with_truth)).code == 0
    without = tmp_path / "plain.yaml"
    save_scenario(load_scenario(with_truth), without)  # the same corrupted D, no truth block
    assert "truth" not in yaml.safe_load(without.read_text())

    def output(*args):
        ran = cemrs(capsys, *args, "--format", "json", "--no-timings")
        assert ran.code == 0, ran.err
        data = json.loads(ran.out)
        data.pop("scenario")
        return _without_stats(data)

    assert output("plan", str(with_truth)) == output("plan", str(without))
    foil = ("--foil", "ambulance1 -> D1")
    assert output("explain", str(with_truth), *foil) == output("explain", str(without), *foil)


def test_too_many_errors_is_one_line_naming_what_is_available(tmp_path, capsys):
    ran = cemrs(capsys, "corrupt", "sar-2", "--speed-errors", "4", "-o", str(tmp_path / "x.yaml"))
    assert error_line(ran) == ("cemrs: error: sar-2: 4 speed errors asked for, but only 3 robot-type speeds "
                               "(robot_types.T.speed) can change")
    assert not (tmp_path / "x.yaml").exists()


def test_an_existing_file_is_kept_unless_forced(tmp_path, capsys):
    out = tmp_path / "x.yaml"
    out.write_text("mine\n")
    ran = cemrs(capsys, "corrupt", "sar-1", "--robot-errors", "1", "-o", str(out))
    assert error_line(ran) == f"cemrs: error: {out} exists; give --force to overwrite"
    assert out.read_text() == "mine\n"
    assert cemrs(capsys, "corrupt", "sar-1", "--robot-errors", "1", "-o", str(out), "--force").code == 0
    assert load_with_truth(out)[1] is not None


def test_a_scenario_that_already_has_a_truth_block_is_refused(tmp_path, capsys):
    first = tmp_path / "a.yaml"
    assert cemrs(capsys, "corrupt", "sar-1", "--task-errors", "1", "-o", str(first)).code == 0
    ran = cemrs(capsys, "corrupt", str(first), "--task-errors", "1", "-o", str(tmp_path / "b.yaml"))
    assert "already has injected errors" in error_line(ran)


def test_study_writes_the_six_study_types(tmp_path, capsys):
    ran = cemrs(capsys, "corrupt", "--study", str(tmp_path / "s"), "--seed", "4")
    assert ran.code == 0, ran.err
    files = sorted((tmp_path / "s").iterdir())
    assert [f.name for f in files] == [f"study-{i}.yaml" for i in range(1, 7)]
    for i, (path, errors) in enumerate(zip(files, STUDY_ERRORS, strict=True), 1):
        domain, truth = load_with_truth(path)
        assert truth is not None and _groups(truth) == errors
        assert differences(truth.domain(domain), load_scenario(f"sar-{i}")) == []
        assert (domain, truth) == inject(load_scenario(f"sar-{i}"), errors, 4)  # what a study run with seed 4 uses
    again = cemrs(capsys, "corrupt", "--study", str(tmp_path / "s"), "--seed", "4")
    assert "exists (and 5 more); give --force to overwrite" in error_line(again)
