#!/usr/bin/env bash
# Every script parses its arguments: --help prints a usage and exits 0, writes nothing (once,
# make_reach_motion.py --help wrote a 140 KB motion file named --help), and an unknown option
# exits 2 with a usage error (argparse names a missing DIR before an unknown option).
# usage: scripts_help_test.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
scripts=("$bin"/*.py "$src/models/astronaut/generate_astronaut.py" "$src/models/samples/make_reach_motion.py")
before=$(cd "$src" && git status --porcelain 2>/dev/null | sort || true)
for s in "${scripts[@]}"; do
  name=${s##*/}
  mkdir "$work/$name" && cd "$work/$name"
  /usr/bin/python3 "$s" --help > out.txt 2> err.txt || fail "$name --help exited $? ($(head -c 300 err.txt))"
  grep -q '^usage:' out.txt || fail "$name --help printed no 'usage:' line"
  rm out.txt err.txt
  [[ -z "$(ls -A .)" ]] || fail "$name --help wrote files: $(ls -A .)"
  rc=0
  /usr/bin/python3 "$s" --no-such-option > out.txt 2> err.txt || rc=$?
  ((rc == 2)) || fail "$name --no-such-option exited $rc, not 2"
  grep -q '^usage:' err.txt || fail "$name --no-such-option: no usage line on stderr"
  if [[ "$s" == "$bin"/* ]]; then  # a figure script needs its folder: none given is a usage error
    rc=0
    "$s" > out.txt 2> err.txt || rc=$?
    ((rc == 2)) || fail "$name without arguments exited $rc, not 2"
    grep -q "^usage: $name" err.txt || fail "$name without arguments: no usage on stderr"
  fi
  rm -f out.txt err.txt
  [[ -z "$(ls -A .)" ]] || fail "$name wrote files: $(ls -A .)"
  cd "$work"
done
after=$(cd "$src" && git status --porcelain 2>/dev/null | sort || true)
[[ "$before" == "$after" ]] || fail "a script's --help changed the source tree"
echo "ok: ${#scripts[@]} scripts answer --help and refuse an unknown option"
