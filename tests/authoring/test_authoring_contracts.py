"""The contract suites, applied to the built-in plugins: each is a real, passing suite."""

from __future__ import annotations

from cemrs_core.testing import (
    comparator_contract,
    explainer_contract,
    filter_contract,
    operator_contract,
    planner_contract,
    template_pack_contract,
)

TestItagsContract = planner_contract("itags")
TestCemrsExplainerContract = explainer_contract("cemrs")
TestCmaoeExplainerContract = explainer_contract("cmaoe")
TestEnglishPackContract = template_pack_contract("en", explainers=("cemrs", "cmaoe"))
TestExpectantContract = operator_contract("expectant")
TestHumanContract = operator_contract("human", options={"extraneous": "0.5"})  # slips often: still the protocol
TestCemrsComparatorContract = comparator_contract("cemrs")
TestThresholdFilterContract = filter_contract("threshold")
