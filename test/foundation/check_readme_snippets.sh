#!/usr/bin/env bash
# The documentation's C++ is code that runs: every ```cpp block of README.md and docs/**/*.md
# must start with a comment line naming its file, `// test/consumer/snippets/<name>.cpp`, listed
# in test/consumer/snippets/snippets.cmake, and must equal that file byte for byte; every listed
# snippet must be shown exactly once across all pages. (The install test builds and runs the
# same files.)
# usage: check_readme_snippets.sh ROOT SNIPPETS_DIR
set -euo pipefail
root=$1 dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
error() { echo "doc snippets: $*" >&2; fail=1; }

# The one list of snippet files: the names inside set(EMUSIM_README_SNIPPETS ...).
mapfile -t listed < <(sed -En '/^set\(EMUSIM_README_(PLUGIN_)?SNIPPETS/,/\)/p' "$dir/snippets.cmake" |
                     grep -o '[A-Za-z0-9_]*\.cpp')
((${#listed[@]})) || error "no snippet listed in $dir/snippets.cmake"

# Each ```cpp block of each page into $tmp/block_<n>.cpp, with the page and line it starts on.
mapfile -t pages < <(cd "$root" && { echo README.md; find docs -name '*.md' 2>/dev/null | LC_ALL=C sort; })
count=0
for page in "${pages[@]}"; do
  count=$(awk -v out="$tmp" -v n="$count" -v page="$page" '
    !inblock && /^```cpp[ \t]*$/ { n++; inblock = 1; file = out "/block_" n ".cpp"; printf "" > file;
                                   print page " line " NR > (out "/line_" n); close(out "/line_" n); next }
    inblock && /^```[ \t]*$/     { inblock = 0; close(file); next }
    inblock                      { print > file }
    END { print n; if (inblock) { print page ": an unterminated ```cpp block" > "/dev/stderr"; exit 1 } }
  ' "$root/$page") || error "$page: an unterminated \`\`\`cpp block"
done

declare -A shown=()
for block in "$tmp"/block_*.cpp; do
  [[ -e "$block" ]] || break
  n=${block##*/block_}; n=${n%.cpp}
  line=$(cat "$tmp/line_$n")
  first=$(head -n 1 "$block")
  if [[ ! "$first" =~ ^//\ test/consumer/snippets/([A-Za-z0-9_]+\.cpp)$ ]]; then
    error "$line: a \`\`\`cpp block must start with '// test/consumer/snippets/<name>.cpp' (found '$first')"
    continue
  fi
  name=${BASH_REMATCH[1]}
  shown[$name]=$((${shown[$name]:-0} + 1))
  if [[ ! " ${listed[*]} " == *" $name "* ]]; then
    error "$line: $name is not listed in $dir/snippets.cmake"
  elif [[ ! -f "$dir/$name" ]]; then
    error "$line: $dir/$name does not exist"
  elif ! diff -u --label "$dir/$name" --label "$line" "$dir/$name" "$block" >&2; then
    error "$line: the block differs from $dir/$name (diff above; copy the file into the page)"
  fi
done
for name in "${listed[@]}"; do
  count=${shown[$name]:-0}
  ((count == 1)) || error "$name is shown $count times in README.md and docs/ (once expected)"
done
if ((fail == 0)); then echo "doc snippets: ${#listed[@]} blocks in ${#pages[@]} pages match their files"; fi
exit $fail
