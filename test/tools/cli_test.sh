#!/usr/bin/env bash
# One program's command line (foundation CommandLine.h): --help exits 0 and lists every option
# the program's source declares (add_option, add_flag, addNumber), each numeric one (addNumber)
# with its bounds and its default or unit; --version prints "<program> <version>"; and every
# numeric option refuses nan, inf, 1e999 and abc with exit 2 and one error line naming the
# option and the value. EXTRA options are numeric ones parsed by the program itself (lists,
# ranges): they get the number-rule check too.
# usage: cli_test.sh TOOL SOURCE VERSION SCRATCH_DIR [EXTRA_NUMERIC_OPTION...]
set -u
tool=$1 source=$2 version=$3 dir=$4
shift 4
extra=("$@")
name=$(basename "$tool")
failures=0
fail() { echo "FAIL: $name: $*"; failures=$((failures + 1)); }
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1

# The options of the source: the name is the first string literal of the call that starts with --.
mapfile -t options < <(tr -d '\n' < "$source" | grep -oE '(add_option|add_flag|addNumber)\([^"]*"--[a-z0-9-]+"' |
                        grep -oE '"--[a-z0-9-]+"' | tr -d '"' | sort -u)
mapfile -t numeric < <(tr -d '\n' < "$source" | grep -oE 'addNumber\([^"]*"--[a-z0-9-]+"' |
                        grep -oE '"--[a-z0-9-]+"' | tr -d '"' | sort -u)
[[ ${#options[@]} -ge 2 ]] || fail "found only ${#options[@]} options in $source: the pattern no longer matches the code"

"$tool" --help > help.txt 2> help.err
rc=$?
[[ $rc -eq 0 ]] || fail "--help: exit $rc"
[[ -s help.err ]] && fail "--help wrote on stderr: $(cat help.err)"
head -1 help.txt | grep -q "^$name: " || fail "--help: the first line is not '$name: what it does': $(head -1 help.txt)"
grep -q "^Options:$" help.txt || fail "--help: no Options: section"
for o in --help --version "${options[@]}"; do
  grep -qE "^  (-h,)?$o( |$)" help.txt || fail "--help does not list $o"
done
# The lines of one option in --help: its own line and the indented continuation lines.
block() { awk -v o="$1" '$1 == o || $1 == "-h," o { on = 1; print; next } on && /^  +[^ -]/ && !/^  --/ { print; next } { on = 0 }' help.txt; }
for o in "${numeric[@]}"; do
  b=$(block "$o")
  grep -qE "in [[(]|> 0|>= " <<< "$b" || fail "--help: numeric $o shows no bounds: $b"
  grep -qE "\(default |, (deg|s)[,) ]" <<< "$b" || fail "--help: numeric $o shows neither a default nor a unit: $b"
done

"$tool" --version > version.txt 2> version.err
rc=$?
[[ $rc -eq 0 ]] || fail "--version: exit $rc"
[[ "$(cat version.txt)" == "$name $version" ]] || fail "--version printed '$(cat version.txt)', expected '$name $version'"

for o in "${numeric[@]}" "${extra[@]}"; do
  for v in nan inf 1e999 abc; do
    "$tool" "$o" "$v" > out.txt 2> err.txt
    rc=$?
    [[ $rc -eq 2 ]] || fail "$o $v: exit $rc, expected 2 (stderr: $(cat err.txt))"
    [[ "$(wc -l < err.txt)" -eq 1 ]] || fail "$o $v: expected one stderr line, got: $(cat err.txt)"
    grep -qF -- "$o" err.txt && grep -qF -- "'$v'" err.txt && grep -q "^error: .*(see --help)$" err.txt ||
      fail "$o $v: the error does not name the option and the value: $(cat err.txt)"
  done
done
[[ -z "$(ls -A | grep -vxE 'help.txt|help.err|version.txt|version.err|out.txt|err.txt')" ]] ||
  fail "the refused command lines left files: $(ls -A)"

echo "$name: ${#options[@]} options, ${#numeric[@]} numeric (+${#extra[@]} parsed by the program)"
if [[ $failures -eq 0 ]]; then echo "cli_test $name: passed"; else echo "cli_test $name: $failures failure(s)"; exit 1; fi
