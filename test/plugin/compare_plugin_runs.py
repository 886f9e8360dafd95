#!/usr/bin/python3
"""The plugin example's checks (test/plugin/run_plugin_example.cmake).

compare_plugin_runs.py TASK_DIR DIRECT_DIR CONDITIONS STRENGTH_CSV
  TASK_DIR: emusim_task's output (summary.csv, checks.csv) of the plugin's task; DIRECT_DIR:
  tether_reel_run's (summary.csv, reel.csv) of the same task file; CONDITIONS: c1,c2,...
  1. Both have exactly the rows CONDITIONS x coordinates, and per condition and coordinate the
     same work_J and peak |net torque| (emusim_task's max/min torque): both run the same code on
     the same input, so they agree to the last digit; allowed 1e-12 of the column's largest
     value (round-off of a different summation order, should one appear; measured: 0).
  2. Physics: every run valid (checks.csv verdict, reel.csv); the drive reached its target; the
     work the reel's spring takes, F0 d + k d^2/2 from the task's parameters, equals minus the
     environment's work of the run to 1e-3 of itself + 1 uJ (trapezoidal integral of the power
     over 10 ms frames; zero gravity, the reel the only environment force); emusim_task's
     environment work equals the direct program's; every peak net torque is below that joint's
     maximal voluntary torque (STRENGTH_CSV, models/astronaut/joint_strength.csv).
compare_plugin_runs.py --sweep SWEEP_CSV PARAMETER "V1 V2 ..." CONDITIONS
  The sweep's tidy table: every row ok, PARAMETER a column holding exactly the values V1 V2 ...,
  each with every condition.
Prints what it compared and the worst differences; exit 1 on any failure."""
import csv
import sys


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def fail(message):
    print("error:", message, file=sys.stderr)
    sys.exit(1)


def compare_runs(task_dir, direct_dir, conditions, strength_csv):
    task = {(r["condition"], r["coordinate"]): r for r in rows(f"{task_dir}/summary.csv")}
    direct = {(r["condition"], r["coordinate"]): r for r in rows(f"{direct_dir}/summary.csv")}
    if set(task) != set(direct):
        fail(f"the two summaries have different rows: {sorted(set(task) ^ set(direct))[:5]} ...")
    if {c for c, _ in task} != set(conditions):
        fail(f"conditions {sorted({c for c, _ in task})}, expected {conditions}")
    columns = {
        "work_J": (lambda r: float(r["work_J"]), lambda r: float(r["work_J"])),
        "peak_torque_Nm": (lambda r: max(abs(float(r["max_torque_Nm"])), abs(float(r["min_torque_Nm"]))),
                           lambda r: float(r["peak_torque_Nm"])),
    }
    for name, (of_task, of_direct) in columns.items():
        scale = max(abs(of_task(r)) for r in task.values()) or 1.0
        worst, where = 0.0, None
        for key in task:
            d = abs(of_task(task[key]) - of_direct(direct[key]))
            if d > worst:
                worst, where = d, key
        print(f"{name}: {len(task)} rows, largest difference {worst:.3g} ({worst / scale:.3g} of the column's "
              f"largest value {scale:.6g}){' at ' + str(where) if where else ''}")
        if worst > 1e-12 * scale:
            fail(f"{name} differs between emusim_task and the direct program by {worst:.3g} at {where}")

    checks = {r["condition"]: r for r in rows(f"{task_dir}/checks.csv")}
    reel = {r["condition"]: r for r in rows(f"{direct_dir}/reel.csv")}
    strength = {r["coordinate"]: float(r["max_torque_Nm"]) for r in rows(strength_csv)}
    for c in conditions:
        k, r = checks[c], reel[c]
        if k["verdict"] != "valid" or r["verdict"] != "valid":
            fail(f"{c}: the run is not valid (checks.csv: {k['verdict']}, reel.csv: {r['verdict']})")
        if abs(float(k["drive_final"]) - float(k["drive_target"])) > 1e-9:
            fail(f"{c}: the handle ended at {k['drive_final']} m, not {k['drive_target']} m")
        expected, environment = float(r["reel_work_J"]), float(r["environment_work_J"])
        if abs(environment + expected) > 1e-3 * expected + 1e-6:
            fail(f"{c}: the environment's work {environment} J is not minus the reel's F0 d + k d^2/2 = {expected} J")
        if environment != float(k["environment_work_J"]):
            fail(f"{c}: environment work {k['environment_work_J']} J (emusim_task) vs {environment} J (direct)")
        over = [(co, float(direct[(c, co)]["peak_torque_Nm"]), s) for co, s in strength.items()
                if (c, co) in direct and float(direct[(c, co)]["peak_torque_Nm"]) > s]
        if over:
            fail(f"{c}: peak torque above the joint's strength: {over}")
        arm = sorted(((float(direct[(c, co)]["peak_torque_Nm"]), co) for (cc, co) in direct
                      if cc == c and co.startswith("r_") and any(j in co for j in ("shoulder", "elbow", "wrist", "forearm"))),
                     reverse=True)
        print(f"{c}: tension {float(r['tension_start_N']):.4g} -> {float(r['tension_end_N']):.4g} N, reel work "
              f"{expected:.6g} J, environment work {environment:.6g} J, net joint energy {float(r['joint_energy_net_J']):.6g} J, "
              f"energy residual {float(r['energy_residual_J']):.3g} J; right arm peak |tau|: "
              + ", ".join(f"{co} {t:.3g} N m" for t, co in arm))
    print("agree: work and peak torque per condition and coordinate equal; physics checks passed")


def check_sweep(sweep_csv, parameter, values, conditions):
    table = rows(sweep_csv)
    if not table:
        fail(f"{sweep_csv} is empty")
    if parameter not in table[0]:
        fail(f"{sweep_csv} has no column {parameter}: {list(table[0])}")
    bad = [r for r in table if r["status"] != "ok"]
    if bad:
        fail(f"{len(bad)} rows not ok, the first: {bad[0]}")
    seen = {(float(r[parameter]), r["condition"]) for r in table}
    wanted = {(float(v), c) for v in values.split() for c in conditions}
    if seen != wanted:
        fail(f"runs {sorted(seen)}, expected {sorted(wanted)}")
    print(f"sweep: {len(table)} rows ok, {parameter} = {values} under {', '.join(conditions)}")


def main():
    if sys.argv[1] == "--sweep":
        check_sweep(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5].split(","))
    else:
        compare_runs(sys.argv[1], sys.argv[2], sys.argv[3].split(","), sys.argv[4])


if __name__ == "__main__":
    main()
