#!/usr/bin/python3
"""Every CTest test of the build has a time limit (TIMEOUT), set from test/TimeLimits.cmake.

Usage: check_time_limits.py CTEST BUILD_DIR. Lists the tests with `ctest --show-only=json-v1`
(Catch2 cases included) and fails naming each test without a TIMEOUT, or with one above 600 s
times EMUSIM_TEST_TIME_SCALE (the longest limit of the table).
"""
import json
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
        if limit is None or not 0 < float(limit) <= 600 * scale:
            bad.append(f"{t['name']}: TIMEOUT {limit}")
    for line in bad:
        print("no valid time limit:", line)
    print(f"{len(tests)} tests, {len(bad)} without a valid time limit")
    return 1 if bad or not tests else 0


if __name__ == "__main__":
    sys.exit(main())
