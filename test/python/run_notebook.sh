#!/bin/bash
# python.notebook: executes docs/python-tour.ipynb with EMUSIM_PYTHON's kernel (the kernelspec
# test/python/CMakeLists.txt writes; JUPYTER_PATH points at it) and checks the result.
# Usage: run_notebook.sh PYTHON NOTEBOOK WORK_DIR CHECKER
set -euo pipefail
python=$1 notebook=$2 work=$3 checker=$4

# The notebook in git: valid nbformat 4, no outputs.
"$python" "$checker" clean "$notebook"

# Executed on a copy in WORK_DIR: the kernel runs in the notebook's folder, and what the notebook
# writes belongs in the build tree, not in docs/. Jupyter's own state stays there too.
rm -rf "$work"
mkdir -p "$work/runtime" "$work/data" "$work/config" "$work/ipython" "$work/tmp"
cp "$notebook" "$work/python-tour.ipynb"
export JUPYTER_RUNTIME_DIR="$work/runtime" JUPYTER_DATA_DIR="$work/data"
export JUPYTER_CONFIG_DIR="$work/config" IPYTHONDIR="$work/ipython"
# The kernel's debugger warns about frozen modules on stderr at every start: not ours to fix.
export PYDEVD_DISABLE_FILE_VALIDATION=1
# The notebook writes its sweep into a temporary folder: in the build tree here.
export TMPDIR="$work/tmp"
start=$(date +%s%N)
"$python" -m nbconvert --to notebook --execute --output-dir "$work" --output executed \
  --ExecutePreprocessor.kernel_name=emusim-python --ExecutePreprocessor.timeout=600 \
  "$work/python-tour.ipynb"
end=$(date +%s%N)
echo "executed in $(( (end - start) / 1000000 )) ms"
"$python" "$checker" executed "$work/executed.ipynb" "$python"
