#!/usr/bin/env bash
# Runs documentation command blocks as they are written, so the page is what the test runs.
# The blocks are the ```sh (and ```python) blocks right after a line `<!-- run-by-test: NAME -->`, of each PAGE in
# the order given, top to bottom. They run in WORK, a scratch folder that holds a link to every
# top-level entry of the source tree, with `build` a link to the build tree; `/tmp/` in a block
# is WORK/tmp/ (so parallel runs share nothing). Each command (a line, with its `\` continuations)
# runs on its own with bash, in order, and must exit 0, or N when the line ends in a comment that
# says `exits N`.
# usage: run_doc_block.sh SOURCE_DIR BUILD_DIR WORK NAME PAGE...
set -euo pipefail
src=$1 build=$2 work=$3 name=$4
shift 4
(($#)) || { echo "usage: run_doc_block.sh SOURCE_DIR BUILD_DIR WORK NAME PAGE..." >&2; exit 2; }

# DOC_BLOCK_REUSE_WORK=1: go on in the WORK of an earlier test (its outputs kept; a CTest fixture).
if [[ "${DOC_BLOCK_REUSE_WORK:-}" != 1 ]]; then rm -rf "$work"; fi
mkdir -p "$work/tmp"
for entry in "$src"/* "$src"/.[!.]*; do
  base=${entry##*/}
  [[ -e "$entry" ]] || continue
  case "$base" in build | build-* | results | .git) continue ;; esac
  ln -sfn "$entry" "$work/$base"
done
ln -sfn "$build" "$work/build"
# ```python blocks: the configured Python (the test sets EMUSIM_PYTHON) and the build tree's package.
export EMUSIM_PYTHON=${EMUSIM_PYTHON:-/usr/bin/python3}
export PYTHONPATH="$build/python${PYTHONPATH:+:$PYTHONPATH}"

total=0
for page in "$@"; do
  # The marked blocks, each command on one line (continuations joined, comment lines dropped),
  # a blank line between blocks.
  # A ```python block is written whole to WORK/tmp/NAME-K.py and run as one script (its command
  # line is "$EMUSIM_PYTHON" tmp/NAME-K.py).
  mapfile -t commands < <(awk -v marker="<!-- run-by-test: $name -->" -v work="$work/" -v scripts="tmp/${name}-${page##*/}" '
    state == 1 && /^```sh[ \t]*$/ { state = 2; next }
    state == 1 && /^```python[ \t]*$/ { state = 3; script = scripts "-" ++pythons ".py"; printf "" > (work script); next }
    state == 1 && NF              { state = 0 }
    state == 3 && /^```[ \t]*$/   { state = 0; blocks++; close(work script); print "\"$EMUSIM_PYTHON\" " script; next }
    state == 3                    { print $0 > (work script); next }
    state == 2 && /^```[ \t]*$/   { state = 0; blocks++; next }
    state == 2 && (/^[ \t]*#/ || !NF) { next }
    state == 2                    { line = line $0; if (line ~ /\\$/) { sub(/\\$/, "", line); next }
                                    print line; line = ""; next }
    $0 == marker                  { state = 1 }
    END { if (!blocks) exit 1 }
  ' "$page") || { echo "error: $page: no \`\`\`sh or \`\`\`python block after '<!-- run-by-test: $name -->'" >&2; exit 1; }
  n=0
  for command in "${commands[@]}"; do
    n=$((n + 1))
    command=${command//\/tmp\//$work/tmp/}
    expected=0
    if [[ "$command" =~ \#.*exits\ ([0-9]+) ]]; then expected=${BASH_REMATCH[1]}; fi
    echo "[$name: ${page##*/} $n/${#commands[@]}] $command"
    status=0
    (cd "$work" && bash -c "$command") || status=$?
    if ((status != expected)); then
      echo "error: $page, a block of '$name', command $n exited $status ($expected expected): $command" >&2
      exit 1
    fi
  done
  total=$((total + n))
done
echo "$name: $total commands of $# pages ran as written"
