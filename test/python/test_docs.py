"""The ```python blocks of docs/python.md (and of README.md, once it has some) run as written, in
order, in one namespace per page, in a scratch folder: the page's examples are code that works
against this build, not prose."""
import os
import re
import subprocess
import sys
import textwrap

import pytest

from conftest import SOURCE_DIR

PAGES = ["docs/python.md", "README.md"]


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


RUNNER = textwrap.dedent("""
    import json, sys
    page, blocks = sys.argv[1], json.load(open(sys.argv[2]))
    namespace = {"__name__": "__main__"}
    for line, source in blocks:
        exec(compile(source, f"{page}:{line}", "exec"), namespace)
    print(f"{page}: {len(blocks)} python blocks ran")
""")


@pytest.mark.parametrize("page", PAGES)
def test_python_blocks_run(tmp_path, page):
    path = SOURCE_DIR / page
    blocks = python_blocks(path)
    if page == "README.md" and not blocks:
        pytest.skip("README.md has no ```python block yet")
    assert blocks, f"{page} has no ```python block"
    import json
    (tmp_path / "blocks.json").write_text(json.dumps(blocks))
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, "-c", RUNNER, page, str(tmp_path / "blocks.json")],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=240)
    assert done.returncode == 0, f"{page}: a block failed\n{done.stdout}\n{done.stderr}"
    print(done.stdout)
