#!/usr/bin/python3
"""A program's console summary against the CSVs it wrote: every number of the printed table must
be the CSV's value rounded by ConsoleTable's rule (ConsoleTable.h), and every "wrote: PATH" line
must name a file or folder that exists.

The rule, reimplemented here: 3 significant digits; 0 for a magnitude below 1e-9 of the column's
scale (its largest magnitude); fixed notation for rounded exponents in [-4, 6), else %.2e. Each
printed cell is compared twice: as text with the rule's text, and as a number (parsed) with the
CSV's value parsed and rounded (equal exactly: both are the same decimal).

Usage: check_console_summary.py task STDOUT OUTPUT_DIR
       check_console_summary.py inverse_dynamics STDOUT SUIT_COST_CSV
       check_console_summary.py sweep STDOUT SWEEP_DIR
       check_console_summary.py spartan STDOUT STUDY_DIR
       check_console_summary.py quantities STDOUT REPORT_CSV
(quantities: a quantity,value,unit report; no common scale, so no zero rule, and a whole
number, a count, prints exactly.)
"""
import csv
import math
import os
import sys

DIGITS = 3
ZERO_FRACTION = 1e-9


def fail(message):
    print(f"console summary: {message}", file=sys.stderr)
    sys.exit(1)


def fmt(v, zero):
    if v == 0 or abs(v) < zero:
        return "0"
    e = f"{v:.{DIGITS - 1}e}"
    exponent = int(e.split("e")[1])
    if exponent < -4 or exponent >= 6:
        return e
    return f"{float(e):.{max(0, DIGITS - 1 - exponent)}f}"


def table(stdout_path, first_header, maxsplit=-1):
    """The printed table (header, rows) that starts with a line whose first word is first_header,
    and the paths of the wrote: lines."""
    lines = open(stdout_path).read().splitlines()
    start = next((i for i, l in enumerate(lines) if l.split()[:1] == [first_header]), None)
    if start is None:
        fail(f"{stdout_path}: no table starting with '{first_header}'")
    header = lines[start].split()
    rows = []
    for l in lines[start + 1:]:
        if not l.strip():
            break
        cells = l.split(None, maxsplit)
        if len(cells) != len(header):
            fail(f"{stdout_path}: row '{l}' has {len(cells)} cells for {len(header)} columns")
        rows.append(dict(zip(header, cells)))
    wrote = [l[len("wrote: "):] for l in lines if l.startswith("wrote: ")]
    if not wrote:
        fail(f"{stdout_path}: no 'wrote: PATH' line")
    for p in wrote:
        if not os.path.exists(p):
            fail(f"{stdout_path}: 'wrote: {p}' names nothing that exists")
    return header, rows, wrote


def compare(rows, expected, numeric, key):
    """rows: printed (dicts of text); expected: dicts of the CSVs' values (float or text)."""
    if [r[key] for r in rows] != [e[key] for e in expected]:
        fail(f"rows {[r[key] for r in rows]}, the CSVs have {[e[key] for e in expected]}")
    checked = 0
    for column in numeric:
        values = [e[column] for e in expected if isinstance(e[column], float)]
        zero = ZERO_FRACTION * max((abs(v) for v in values), default=0.0)
        for r, e in zip(rows, expected):
            want = e[column] if isinstance(e[column], str) else fmt(e[column], zero)
            if r[column] != want:
                fail(f"{r[key]} {column}: printed {r[column]}, the CSV's {e[column]!r} by the rule is {want}")
            if not isinstance(e[column], str) and float(r[column]) != float(want):
                fail(f"{r[key]} {column}: printed {r[column]} is not {want} as a number")
            checked += 1
    return checked


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def check_task(stdout_path, out):
    header, rows, wrote = table(stdout_path, "condition")
    summary, checks = rows_of(f"{out}/summary.csv"), rows_of(f"{out}/checks.csv")
    expected = []
    for c in checks:
        name = c["condition"]
        mine = [r for r in summary if r["condition"] == name]
        peak, joint = 0.0, "n/a"
        for r in mine:  # in file order, the first of equal peaks, as the program
            p = max(abs(float(r["max_torque_Nm"])), abs(float(r["min_torque_Nm"])))
            if p > peak:
                peak, joint = p, r["coordinate"]
        work, suit = 0.0, 0.0
        for r in mine:  # summed in file order, as the program sums them: the same double
            work += float(r["work_J"])
            suit += float(r["suit_work_J"])
        expected.append({"condition": name, "verdict": c["verdict"], "peak_abs_torque_Nm": peak, "peak_joint": joint,
                         "work_J": work, "suit_work_J": suit, "premium_J": "n/a"})
    by_name = {e["condition"]: e for e in expected}
    for e in expected:
        lower, suit = e["condition"].split("_")
        partner = by_name.get(f"{lower}_unsuited")
        if suit == "suited" and partner:
            e["premium_J"] = e["work_J"] - partner["work_J"]
    n = compare(rows, expected, ["peak_abs_torque_Nm", "work_J", "suit_work_J", "premium_J"], "condition")
    for key in ("verdict", "peak_joint"):
        for r, e in zip(rows, expected):
            if r[key] != e[key]:
                fail(f"{r['condition']} {key}: printed {r[key]}, the CSVs say {e[key]}")
    for f in ("summary.csv", "checks.csv"):
        if os.path.join(out, f) not in wrote:
            fail(f"no 'wrote: {out}/{f}' line")
    print(f"emusim_task summary: {len(rows)} conditions, {n} numbers equal the CSVs' by the rule")


def check_inverse_dynamics(stdout_path, suit_cost):
    header, rows, wrote = table(stdout_path, "coordinate")
    listed = {r["coordinate"]: r for r in rows_of(suit_cost)}
    numeric = [h for h in header if h != "coordinate"]
    expected = []
    for r in rows:
        if r["coordinate"] not in listed:
            fail(f"printed coordinate {r['coordinate']} is not in {suit_cost}")
        expected.append({"coordinate": r["coordinate"], **{h: float(listed[r["coordinate"]][h]) for h in numeric}})
    if "total" not in [r["coordinate"] for r in rows]:
        fail("no total row")
    # The scale of each column is that of the printed rows (the table's own rows).
    n = compare(rows, expected, numeric, "coordinate")
    if suit_cost not in wrote:
        fail(f"no 'wrote: {suit_cost}' line")
    print(f"inverse_dynamics summary: {len(rows)} rows, {n} numbers equal {os.path.basename(suit_cost)}'s by the rule")


def check_sweep(stdout_path, sweep_dir):
    header, rows, wrote = table(stdout_path, "condition")
    sweep = rows_of(f"{sweep_dir}/sweep.csv")
    expected = []
    for name in dict.fromkeys(s["condition"] for s in sweep):  # in file order
        mine = [s for s in sweep if s["condition"] == name]
        runs = list(dict.fromkeys(s["run_id"] for s in mine))
        work, peak = {}, 0.0
        for s in mine:  # a run's work_J summed in file order, as the program sums it
            if s["status"] == "ok":
                work[s["run_id"]] = work.get(s["run_id"], 0.0) + float(s["work_J"])
                peak = max(peak, abs(float(s["max_torque_Nm"])), abs(float(s["min_torque_Nm"])))
        e = {"condition": name, "runs": str(len(runs)), "ok": str(len(work)), "min_work_J": "n/a", "max_work_J": "n/a",
             "max_peak_abs_torque_Nm": "n/a"}
        if work:
            e.update(min_work_J=min(work.values()), max_work_J=max(work.values()), max_peak_abs_torque_Nm=peak)
        expected.append(e)
    n = compare(rows, expected, ["min_work_J", "max_work_J", "max_peak_abs_torque_Nm"], "condition")
    for r, e in zip(rows, expected):
        if (r["runs"], r["ok"]) != (e["runs"], e["ok"]):
            fail(f"{r['condition']}: printed {r['runs']} runs, {r['ok']} ok; sweep.csv has {e['runs']}, {e['ok']}")
    if f"{sweep_dir}/sweep.csv" not in wrote:
        fail(f"no 'wrote: {sweep_dir}/sweep.csv' line")
    print(f"emusim_sweep summary: {len(rows)} conditions, {n} numbers equal sweep.csv's by the rule")


def check_spartan(stdout_path, study):
    header, rows, wrote = table(stdout_path, "start")
    expected = []
    for s in rows_of(f"{study}/summary.csv"):
        key = (s["start"], s["lower_body"], s["suit"])
        if not expected or expected[-1]["key"] != key:
            expected.append({"key": key, "start": s["start"], "lower_body": s["lower_body"], "suit": s["suit"], "work_J": 0.0,
                             "active_work_J": 0.0, "suit_work_J": 0.0, "peak_abs_torque_Nm": 0.0, "peak_joint": "n/a",
                             "premium_J": "n/a"})
        e = expected[-1]
        for c in ("work_J", "active_work_J", "suit_work_J"):  # in file order, as the program sums
            e[c] += float(s[c])
        for v in (float(s["max_torque_Nm"]), float(s["min_torque_Nm"])):
            if abs(v) > e["peak_abs_torque_Nm"]:
                e["peak_abs_torque_Nm"], e["peak_joint"] = abs(v), s["joint"]
    for e in expected:
        for u in expected:
            if e["suit"] == "suited" and u["suit"] == "unsuited" and u["key"][:2] == e["key"][:2]:
                e["premium_J"] = e["work_J"] - u["work_J"]
    for r, e in zip(rows, expected):
        r["row"] = e["row"] = "/".join(e["key"])
        if (r["start"], r["lower_body"], r["suit"], r["peak_joint"]) != (e["start"], e["lower_body"], e["suit"], e["peak_joint"]):
            fail(f"row {r} is not the CSV's {e}")
    if len(rows) != len(expected):
        fail(f"{len(rows)} rows printed, summary.csv has {len(expected)} starts x conditions")
    n = compare(rows, expected, ["work_J", "active_work_J", "suit_work_J", "premium_J", "peak_abs_torque_Nm"], "row")
    if f"{study}/summary.csv" not in wrote:
        fail(f"no 'wrote: {study}/summary.csv' line")
    print(f"spartan_payload summary: {len(rows)} rows, {n} numbers equal summary.csv's by the rule")


def check_quantities(stdout_path, report):
    header, rows, wrote = table(stdout_path, "quantity", maxsplit=2)
    listed = {r["quantity"]: r for r in rows_of(report)}
    for r in rows:
        if r["quantity"] not in listed:
            fail(f"printed quantity {r['quantity']} is not in {report}")
        v, unit = float(listed[r["quantity"]]["value"]), listed[r["quantity"]]["unit"]
        want = str(int(v)) if v == int(v) and abs(v) < 1e15 else fmt(v, 0.0)
        if (r["value"], r["unit"]) != (want, unit) or float(r["value"]) != float(want):
            fail(f"{r['quantity']}: printed {r['value']} {r['unit']}, {report} by the rule {want} {unit}")
    if not rows:
        fail("an empty quantity table")
    print(f"quantity summary: {len(rows)} quantities equal {os.path.basename(report)}'s by the rule")


def main():
    checks = {"task": check_task, "inverse_dynamics": check_inverse_dynamics, "sweep": check_sweep, "spartan": check_spartan,
              "quantities": check_quantities}
    if len(sys.argv) != 4 or sys.argv[1] not in checks:
        fail("usage: check_console_summary.py task|inverse_dynamics|sweep|spartan|quantities STDOUT PATH")
    checks[sys.argv[1]](sys.argv[2], sys.argv[3])


if __name__ == "__main__":
    main()
