"""Fixtures: a fresh copy of the small problem, and the peers' folder (or a skip)."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import pytest
from import_problems import PEERS, PROBLEM


@pytest.fixture
def problem() -> dict[str, Any]:
    return copy.deepcopy(PROBLEM)


@pytest.fixture
def peers() -> Path:
    if not (PEERS / "itags-survivor-6r20t.json").is_file():
        pytest.skip(f"the peers' ITAGS problem files are not here ({PEERS}); they are never copied into the repository")
    return PEERS
