"""Checks docs/python-tour.ipynb.

check_notebook.py clean FILE: valid nbformat 4, every code cell without outputs or execution count
  (the notebook is kept in git as written, not as run).
check_notebook.py executed FILE PYTHON: valid, every code cell ran (an execution count), no error
  output, nothing on stderr that holds a traceback, every figure cell produced an image, and the
  kernel was PYTHON (EMUSIM_PYTHON, not the first python3 on PATH): the first cell prints
  "Python <sys.executable>".
"""
import os
import sys

import nbformat


def main():
    mode, path = sys.argv[1], sys.argv[2]
    nb = nbformat.read(path, as_version=nbformat.NO_CONVERT)
    problems = []
    if nb.nbformat != 4:
        problems.append(f"nbformat {nb.nbformat}, not 4")
    try:
        nbformat.validate(nb)
    except nbformat.ValidationError as e:
        problems.append(f"not valid nbformat: {e.message}")
    code = [(i, c) for i, c in enumerate(nb.cells) if c.cell_type == "code"]
    if not code:
        problems.append("no code cells")
    for i, cell in code:
        where = f"cell {i}"
        if mode == "clean":
            if cell.get("outputs"):
                problems.append(f"{where}: has outputs (clear them before committing)")
            if cell.get("execution_count") is not None:
                problems.append(f"{where}: has an execution count")
        else:
            if cell.get("execution_count") is None:
                problems.append(f"{where}: did not run")
            for out in cell.get("outputs", []):
                if out.output_type == "error":
                    problems.append(f"{where}: {out.ename}: {out.evalue}")
                if out.output_type == "stream" and out.name == "stderr" and "Traceback" in out.text:
                    problems.append(f"{where}: a traceback on stderr")
            if "plt.show()" in cell.source and not any(
                    "image/png" in out.get("data", {}) for out in cell.get("outputs", [])):
                problems.append(f"{where}: draws a figure but has no image output")
    if mode == "executed" and code:
        expected = os.path.realpath(sys.argv[3])
        printed = [line.split(" ", 1)[1] for out in code[0][1].get("outputs", [])
                   if out.output_type == "stream" for line in out.text.splitlines()
                   if line.startswith("Python ")]
        if not printed or os.path.realpath(printed[0]) != expected:
            problems.append(f"the kernel's Python is {printed[:1]}, not {expected}")
    for p in problems:
        print(f"{path}: {p}")
    print(f"{path}: {len(code)} code cells, {len(problems)} problems ({mode})")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
