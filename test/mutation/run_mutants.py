#!/usr/bin/python3
"""The mutation lane (README, Tests): applies each mutant of mutants.txt to the source tree,
rebuilds, runs its layer's tests (stop on the first failure), reverts, and reports.

Usage: run_mutants.py SOURCE_DIR BUILD_DIR [--only ID,ID] [--check] [--jobs N]
  --check  only verify that every mutant's text is found exactly once (no build)

A mutant is *killed* when a test of its own layer fails; if none does, the rest of the non-long
suite is run: a kill there is reported as "killed outside its layer" (a gap in the layer's unit
tests); else it *survived*. A mutant that does not compile is a defect of the list. The source
tree is restored after each mutant, on an error and on Ctrl-C too, and rebuilt at the end.
"""
import argparse
import datetime
import os
import re
import signal
import subprocess
import sys
import time

KEYS = ("id", "file", "find", "replace", "layer", "why", "equivalent")


def read_mutants(path):
    """Blocks of 'key: value' lines; a line that starts no key continues the previous value."""
    mutants, block, key = [], {}, None
    with open(path) as f:
        for raw in f:
            line = raw.rstrip("\n")
            if line.startswith("#"):
                continue
            if not line.strip() and key != "find" and key != "replace":
                if block:
                    mutants.append(block)
                block, key = {}, None
                continue
            m = re.match(r"^(%s): ?(.*)$" % "|".join(KEYS), line)
            if m:
                key = m.group(1)
                block[key] = m.group(2)
            elif key in ("find", "replace"):
                block[key] += "\n" + line
            elif not line.strip():
                if block:
                    mutants.append(block)
                block, key = {}, None
            else:
                sys.exit(f"{path}: '{line}' continues no key")
    if block:
        mutants.append(block)
    for m in mutants:
        missing = [k for k in ("id", "file", "find", "replace", "layer", "why") if k not in m]
        if missing:
            sys.exit(f"{path}: mutant {m.get('id', '?')} lacks {', '.join(missing)}")
    return mutants


def run(cmd, cwd=None, log=None):
    with open(log, "w") if log else open(os.devnull, "w") as out:
        return subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT).returncode


def first_failure(log):
    """The first test ctest reports as failed in `log`, or ''."""
    with open(log, errors="replace") as f:
        text = f.read()
    m = re.search(r"The following tests FAILED:\s*\n\s*\d+ - (.+?) \(", text)
    if m:
        return m.group(1)
    m = re.search(r"Test +#\d+: (.+?) \.+\*+(?:Failed|Timeout|Exception)", text)
    return m.group(1) if m else ""


def ctest(build, regex, log, jobs, exclude=None):
    cmd = ["ctest", "--test-dir", build, "-j", str(jobs), "--stop-on-failure", "-LE", "long|slurm", "-R", regex]
    if exclude:
        cmd += ["-E", exclude]
    rc = run(cmd, log=log)
    return rc, first_failure(log)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("source")
    ap.add_argument("build")
    ap.add_argument("--only", default="")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    a = ap.parse_args()
    mutants = read_mutants(os.path.join(a.source, "test", "mutation", "mutants.txt"))
    if a.only:
        wanted = set(a.only.split(","))
        unknown = wanted - {m["id"] for m in mutants}
        if unknown:
            sys.exit("unknown mutant(s): " + ", ".join(sorted(unknown)))
        mutants = [m for m in mutants if m["id"] in wanted]
    for m in mutants:
        with open(os.path.join(a.source, m["file"])) as f:
            n = f.read().count(m["find"])
        if n != 1:
            sys.exit(f"mutant {m['id']}: its text is found {n} times in {m['file']}, not once")
    print(f"{len(mutants)} mutants, each found once")
    if a.check:
        return 0

    logs = os.path.join(a.build, "mutation_logs")
    os.makedirs(logs, exist_ok=True)
    build_cmd = ["cmake", "--build", a.build, "-j", str(a.jobs)]
    if not os.path.exists(os.path.join(a.build, "CMakeCache.txt")):
        if run(["cmake", "-S", a.source, "-B", a.build, "-DCMAKE_BUILD_TYPE=Release"], log=os.path.join(logs, "configure.log")):
            sys.exit("configure failed: see " + logs + "/configure.log")
    print("building the unmutated tree ...", flush=True)
    if run(build_cmd, log=os.path.join(logs, "baseline_build.log")):
        sys.exit("the unmutated tree does not build: see " + logs + "/baseline_build.log")
    layers = "|".join(sorted({m["layer"] for m in mutants}))
    rc, failed = ctest(a.build, layers, os.path.join(logs, "baseline_tests.log"), a.jobs)
    if rc:
        sys.exit(f"the unmutated tree fails {failed or 'a test'}: fix that first (see {logs}/baseline_tests.log)")

    results = []
    current = {}

    def restore(*_):
        if current:
            with open(current["path"], "w") as f:
                f.write(current["text"])
            current.clear()

    def interrupted(signum, _frame):
        restore()
        sys.exit(f"interrupted (signal {signum}); the source is restored")

    signal.signal(signal.SIGINT, interrupted)
    signal.signal(signal.SIGTERM, interrupted)
    try:
        for k, m in enumerate(mutants, 1):
            t0 = time.time()
            path = os.path.join(a.source, m["file"])
            with open(path) as f:
                text = f.read()
            current.update(path=path, text=text)
            with open(path, "w") as f:
                f.write(text.replace(m["find"], m["replace"], 1))
            log = os.path.join(logs, m["id"])
            try:
                if run(build_cmd, log=log + ".build.log"):
                    verdict, killer = "does not compile", ""
                else:
                    rc, killer = ctest(a.build, m["layer"], log + ".layer.log", a.jobs)
                    if rc:
                        verdict = "killed"
                    else:
                        rc, killer = ctest(a.build, ".", log + ".rest.log", a.jobs, exclude=m["layer"])
                        verdict = "killed outside its layer" if rc else ("equivalent" if "equivalent" in m else "survived")
            finally:
                restore()
            results.append((m, verdict, killer, time.time() - t0))
            print(f"[{k}/{len(mutants)}] {m['id']}: {verdict}{' by ' + killer if killer else ''} ({time.time() - t0:.0f} s)",
                  flush=True)
    finally:
        restore()
        run(build_cmd, log=os.path.join(logs, "restore_build.log"))

    killed = sum(1 for _, v, _, _ in results if v == "killed")
    counted = sum(1 for m, v, _, _ in results if v != "equivalent")
    report = [f"# Mutation lane, {datetime.date.today().isoformat()}", "",
              f"Score: {killed} of {counted} mutants killed by their own layer's tests "
              f"({sum(1 for _, v, _, _ in results if v == 'equivalent')} equivalent).", "",
              "| mutant | file | verdict | killed by | s |", "|---|---|---|---|---|"]
    for m, v, killer, s in results:
        report.append(f"| {m['id']} | {m['file']} | {v} | {killer or '-'} | {s:.0f} |")
    text = "\n".join(report) + "\n"
    with open(os.path.join(a.build, "mutation_report.md"), "w") as f:
        f.write(text)
    print("\n" + text + f"\n(also in {a.build}/mutation_report.md; logs in {logs})")
    return 0 if killed == counted else 1


if __name__ == "__main__":
    sys.exit(main())
