"""Open factor kinds: a third-party comparator adds a kind; the JSON and the text carry it."""

from __future__ import annotations

import json

from conftest import run_cli

ENERGY = """
    from cemrs_core.plugin import ComparatorSpec, Factor, hookimpl, relative_change

    class Energy:
        '''The comparator cemrs gives, plus the energy each robot spends (1 kJ per metre).'''

        def compare(self, domain, system, foil):
            from cemrs_explain.comparator import CemrsComparator
            factors = CemrsComparator().compare(domain, system, foil)
            for robot in domain.robots:
                a = sum(leg.length for leg in system.robots[robot.name].legs) if robot.name in system.robots else 0.0
                b = sum(leg.length for leg in foil.robots[robot.name].legs) if robot.name in foil.robots else 0.0
                factors.append(Factor(kind="energy", subject=robot.name, system=a / 1000, foil=b / 1000,
                                      change=relative_change(a, b), label="energy use", unit="MJ"))
            return factors

    @hookimpl
    def cemrs_comparators():
        return [ComparatorSpec(name="energy", description="adds energy use", factory=Energy)]
"""


def test_a_comparators_own_factor_kind_reaches_the_json_and_the_text(plugin_site):
    env = plugin_site("cemrs-energy", {"cemrs_energy.py": ENERGY}, {"energy": "cemrs_energy"})
    args = ["--comparator", "energy", "explain", "sar-1", "--foil", "dumptruck1 -> D1", "--no-timings"]
    result = run_cli(*args, "--format", "json", env=env)
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    energy = [f for f in data["factors"] if f["kind"] == "energy"]
    assert len(energy) == 4 and all(f["label"] == "energy use" and f["unit"] == "MJ" for f in energy)
    shown = [f for f in energy if f["critical"]]
    assert shown, energy
    text = run_cli(*args, env=env).stdout
    for f in shown:
        # the factor's own label and unit, and the change in words ("(359% more)")
        line = f"  energy use of {f['subject']}: {f['system']:g} -> {f['foil']:g} MJ ("
        assert line in text and "more)" in text.split(line)[1].split("\n")[0], text
    # the built-in kinds' JSON stays as it was: no label or unit keys
    assert all("label" not in f for f in data["factors"] if f["kind"] != "energy")
