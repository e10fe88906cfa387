"""ruff's checks (pyproject.toml) over the package and the tests.

Every check of pyproject.toml's [tool.ruff] holds, line length (120) included; the tests are exempt
from the line length only (one case per line in their tables).
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_ruff_finds_nothing():
    ruff = shutil.which("ruff", path=str(Path(sys.executable).parent)) or shutil.which("ruff")
    if ruff is None:
        pytest.skip("ruff is in the dev extra")
    res = subprocess.run([ruff, "check", "apf_marl", "tests", "benchmarks", "examples"], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stdout + res.stderr
