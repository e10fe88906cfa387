"""ruff's checks (pyproject.toml) over the package and the tests.

Line length (E501, 120 columns) is not enforced yet: 75 lines are longer; every other check is.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_ruff_finds_nothing_but_long_lines():
    ruff = shutil.which("ruff", path=str(Path(sys.executable).parent)) or shutil.which("ruff")
    if ruff is None:
        pytest.skip("ruff is in the dev extra")
    res = subprocess.run([ruff, "check", "--extend-ignore", "E501", "apf_marl", "tests"], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stdout + res.stderr
