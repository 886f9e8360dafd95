"""The ```python blocks of docs/python.md run as written: each block on its own, as a script in a
scratch folder (as test/docs/run_doc_block.sh runs a marked block), so every block is complete and
works against this build. (README.md's are docs.run.python's; once that test runs this page's
blocks too, this file can go.)"""
import os
import re
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

PAGES = ["docs/python.md"]


def python_blocks(path):
    """(line number, source) of every ```python block of the page."""
    blocks, current, start = [], None, 0
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if current is None and re.match(r"^```python\s*$", line):
            current, start = [], number + 1
        elif current is not None and line.startswith("```"):
            blocks.append((start, "\n".join(current) + "\n"))
            current = None
        elif current is not None:
            current.append(line)
    assert current is None, f"{path}: a ```python block is not closed"
    return blocks


@pytest.mark.parametrize("page", PAGES)
def test_python_blocks_run(tmp_path, page):
    blocks = python_blocks(SOURCE_DIR / page)
    assert blocks, f"{page} has no ```python block"
    env = dict(os.environ, MPLBACKEND="Agg")
    for line, source in blocks:
        script = tmp_path / f"block_{line}.py"
        script.write_text(source)
        done = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env, capture_output=True,
                              text=True, timeout=240)
        assert done.returncode == 0, f"{page}:{line}: the block failed\n{done.stdout}\n{done.stderr}"
