"""The README's Python example runs as written."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_readme_example_runs(capsys):
    text = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks, "README has no python example"
    namespace: dict = {}
    for code in blocks:  # run in order in one namespace, as a reader would
        exec(compile(code, "README.md", "exec"), namespace)
    assert "from its goal" in capsys.readouterr().out
