#!/usr/bin/env bash
# The Khronos glTF-Validator on .glb files: installs the pinned npm package (replay/validator's
# package-lock.json) into NODE_DIR with `npm ci` once (a lock keeps parallel tests from
# installing at the same time), then runs validate_glb.js, which fails on any error.
# Exit 77 (CTest's skip) when npm or node is missing, or the registry cannot be reached.
# usage: validate.sh VALIDATOR_SRC NODE_DIR FILE.glb...
set -uo pipefail
src=$1 dir=$2
shift 2
if ! command -v npm > /dev/null || ! command -v node > /dev/null; then
  echo "SKIPPED: the glTF-Validator needs node and npm (apt-get install nodejs npm; cmake/install_packages.sh)"
  exit 77
fi
mkdir -p "$dir"
(
  flock 9
  if ! cmp -s "$src/package-lock.json" "$dir/package-lock.json" || [[ ! -d "$dir/node_modules/gltf-validator" ]]; then
    cp "$src/package.json" "$src/package-lock.json" "$src/validate_glb.js" "$dir/"
    if ! (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error > npm-ci.log 2>&1); then
      cat "$dir/npm-ci.log"
      rm -f "$dir/package-lock.json"  # installed again next time
      echo "SKIPPED: npm ci of gltf-validator failed (no registry?): see above"
      exit 77
    fi
  fi
  cp "$src/validate_glb.js" "$dir/"
) 9> "$dir.lock"
rc=$?
[[ $rc -eq 0 ]] || exit $rc
node "$dir/validate_glb.js" "$@"
