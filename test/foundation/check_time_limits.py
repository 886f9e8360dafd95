#!/usr/bin/python3
"""Every CTest test of the build has a time limit (TIMEOUT), set from test/TimeLimits.cmake, and
every Catch2 case runs under CTest.

Usage: check_time_limits.py CTEST BUILD_DIR TEST_SOURCE_DIR. Lists the tests with
`ctest --show-only=json-v1` (Catch2 cases included) and fails naming each test without a
TIMEOUT, or with one above 3000 s times EMUSIM_TEST_TIME_SCALE (the longest limit of the table: the
install test that builds the whole project in a fresh copy of the source).
It also fails naming each TEST_CASE whose name holds a ';': catch_discover_tests splits such a
name into two CTest tests that each match no case, run nothing and pass (six cases, the
passivity test among them, never ran that way).
"""
import glob
import json
import re
import subprocess
import sys


def main():
    ctest, build = sys.argv[1], sys.argv[2]
    listing = subprocess.run([ctest, "--test-dir", build, "--show-only=json-v1"], check=True,
                             capture_output=True, text=True).stdout
    scale = 1.0
    with open(f"{build}/CMakeCache.txt") as cache:
        for line in cache:
            if line.startswith("EMUSIM_TEST_TIME_SCALE:"):
                scale = float(line.split("=", 1)[1])
    bad = []
    tests = json.loads(listing)["tests"]
    for t in tests:
        props = {p["name"]: p["value"] for p in t.get("properties", [])}
        limit = props.get("TIMEOUT")
        if limit is None or not 0 < float(limit) <= 3000 * scale:
            bad.append(f"{t['name']}: TIMEOUT {limit}")
    split = []
    for path in glob.glob(f"{sys.argv[3]}/**/*.cpp", recursive=True):
        with open(path, errors="replace") as f:
            for number, line in enumerate(f, 1):
                if re.search(r'TEST_CASE\("[^"]*;', line):
                    split.append(f"{path}:{number}")
    for line in bad:
        print("no valid time limit:", line)
    for where in split:
        print("a TEST_CASE name with ';' (CTest splits it and runs nothing):", where)
    print(f"{len(tests)} tests, {len(bad)} without a valid time limit")
    return 1 if bad or split or not tests else 0


if __name__ == "__main__":
    sys.exit(main())
