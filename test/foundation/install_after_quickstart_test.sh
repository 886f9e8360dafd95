#!/usr/bin/env bash
# The install from where the Quick start leaves a newcomer: in a fresh copy of the source,
# `bash cmake/quickstart.sh run` (which builds only the study program), then
#   1. a plain `cmake --install build --prefix P` refuses, names a missing file, copies nothing;
#   2. `bash cmake/quickstart.sh install P` builds what is missing and installs, and the installed
#      programs run (--version; a short task with its figures, from the installed scripts), and
#      `import emusim` works from P (the Python package on P's libraries and models);
#   3. a failing `quickstart.sh install` into a new prefix leaves no prefix behind.
# usage: install_after_quickstart_test.sh SOURCE_DIR
set -euo pipefail
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# A fresh copy: the repository's files (tracked and new, not ignored), no build, no results.
mkdir "$work/clone"
(cd "$src" && git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf -) | tar -xf - -C "$work/clone"
cd "$work/clone"
[[ ! -e build && ! -e results ]] || fail "the copy is not fresh"

bash cmake/quickstart.sh run > "$work/run.log" 2>&1 || { tail -20 "$work/run.log" >&2; fail "quickstart.sh run failed"; }
[[ -s results/spartan_payload/summary.csv ]] || fail "quickstart.sh run wrote no results/spartan_payload/summary.csv"
[[ ! -e build/bin/hysteresis_trace ]] || fail "the Quick start built more than the study (bin/hysteresis_trace exists)"

# 1. The plain install right after it: one clear refusal, nothing copied.
rc=0
cmake --install build --prefix "$work/plain" > "$work/plain.log" 2>&1 || rc=$?
((rc != 0)) || fail "cmake --install after the Quick start succeeded though programs are not built"
grep -q "not installing, nothing was copied" "$work/plain.log" || { cat "$work/plain.log" >&2; fail "no clear refusal"; }
grep -q "bin/hysteresis_trace" "$work/plain.log" || fail "the refusal does not name the missing bin/hysteresis_trace"
grep -q "quickstart.sh install PREFIX" "$work/plain.log" || fail "the refusal does not say how to install"
if [[ -e "$work/plain" ]] && [[ -n "$(find "$work/plain" -type f | head -n 1)" ]]; then
  fail "the refused install copied files: $(find "$work/plain" -type f | head -n 3)"
fi

# 2. The install command of the README.
bash cmake/quickstart.sh install "$work/prefix" > "$work/install.log" 2>&1 || { tail -20 "$work/install.log" >&2; fail "quickstart.sh install failed"; }
for p in emusim_task emusim_sweep inverse_dynamics identify_suit_joint hysteresis_trace spartan_payload elbow_hysteresis_test \
         plot_task.py plot_sweep.py; do
  [[ -x "$work/prefix/bin/$p" ]] || fail "the install has no bin/$p"
done
[[ -f "$work/prefix/lib/cmake/emusim/emusimConfig.cmake" ]] || [[ -n "$(find "$work/prefix" -name emusimConfig.cmake)" ]] ||
  fail "the install has no CMake package"
ls "$work"/prefix.partial-* > /dev/null 2>&1 && fail "a staging folder was left beside the prefix"
"$work/prefix/bin/emusim_task" --task handwheel --conditions rigid_unsuited --jobs 1 --output "$work/task" > "$work/task.log" 2>&1 ||
  { tail -5 "$work/task.log" >&2; fail "the installed emusim_task failed"; }
[[ -s "$work/task/figures/figure_torques.png" ]] || fail "the installed emusim_task drew no figures"

# The Python package (quickstart.sh install installs pybind11 first): importable from the prefix
# with the one line docs/python.md gives, on the installed libraries and models (not the build's).
site=$(echo "$work"/prefix/lib/python3*/site-packages)
[[ -f "$site/emusim/__init__.py" ]] || fail "the install has no Python package under lib/python3*/site-packages"
models=$(cd "$work" && PYTHONPATH="$site" /usr/bin/python3 -c "import emusim; print(emusim.models_dir())") ||
  fail "python3 -c 'import emusim' fails from the installed prefix"
[[ "$models" == "$work/prefix/share/emusim/models" ]] || fail "the installed package uses the models in $models"
(cd "$work" && PYTHONPATH="$site" /usr/bin/python3 -c "
import emusim
t = emusim.SuitJointModel.from_major_loop('elbow').trace(angle_deg=[0.0, 60.0, 30.0])
assert t.shape == (3,), t") || fail "the installed Python package cannot trace the elbow"

# 3. A failing install into a new prefix leaves nothing: a prefix whose parent is a file.
touch "$work/not_a_folder"
rc=0
bash cmake/quickstart.sh install "$work/not_a_folder/prefix" > "$work/bad.log" 2>&1 || rc=$?
((rc != 0)) || fail "an install under a file succeeded"
ls "$work"/not_a_folder/prefix* > /dev/null 2>&1 && fail "a failed install left files"
echo "ok: refused plain install after the Quick start, then quickstart.sh install PREFIX installed and ran"
