#!/usr/bin/env bash
# The two shipped sweeps in full, each one command, then their figures: the workspace map (under
# 2 minutes on 2 cores is the target; the wall time is printed) and the sensitivity sweep (its
# tornado plots and findings table). Labelled long.
# Usage: shipped_sweeps_test.sh EMUSIM_SWEEP PLOT_SWEEP_PY WORK_DIR
set -euo pipefail
sweep=$1 plot=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
start=$(date +%s.%N)
# The rigid conditions cannot reach every grasp of the map (by design: the map shows where they
# fail): the sweep completes and exits 3, the count of failed runs on stderr.
status=0
"$sweep" --sweep spartan_workspace_map --output "$work/map" > "$work/map.log" 2> "$work/map.err" || status=$?
end=$(date +%s.%N)
[ "$status" = 3 ] || { echo "workspace map exited $status, expected 3: $(cat "$work/map.err")"; exit 1; }
grep -q "^[1-9][0-9]* of 49 runs failed: see $work/map/sweep.csv$" "$work/map.err"
echo "workspace map: $(echo "$end - $start" | bc) s wall on $(nproc) cores"
test "$(awk -F, 'NR > 2' "$work/map/manifest.csv" | wc -l)" = 49
/usr/bin/python3 "$plot" "$work/map"
test -s "$work/map/figures/workspace_work.png"; test -s "$work/map/figures/workspace_premium.png"
# The thesis's grasp (offset exactly 0, 0: run r0045 of the 7 x 7 grid) ran in all four
# conditions: 4 x 31 coordinate rows, all ok.
grep -q '^r0045,0,0$' "$work/map/manifest.csv"
test "$(grep -c '^r0045,0,0,[a-z_]*,ok,' "$work/map/sweep.csv")" = 124
# The whole grid is valid or says why (issue 18). Every ok cell: each coordinate's first and last
# angle inside its URDF range + the 5 deg stop allowance; every other cell: unreachable, no
# in-range posture, or a joint out of range, named. Rigid suited, no two neighbouring ok cells
# differ in total work by more than 25 % (landed main: up to 10.6x, from wrapped postures). The
# quoted cells: (-0.20, +0.10) has an in-range start and leaves the wrist's range in the pull;
# (-0.30, +0.10) has no in-range posture; (-0.20, -0.05), once a hyperextended elbow, is valid.
/usr/bin/python3 - "$work/map/sweep.csv" "$(dirname "$0")/../../models/astronaut/astronaut.urdf" <<'PY'
import csv, math, sys, xml.etree.ElementTree as ET
limits = {j.get("name"): (float(j.find("limit").get("lower")), float(j.find("limit").get("upper")))
          for j in ET.parse(sys.argv[2]).getroot().iter("joint") if j.find("limit") is not None}
allow = 5.0
work, status, bad = {}, {}, []
for r in csv.DictReader(open(sys.argv[1])):
    key = (round(float(r["grasp_offset_x"]), 3), round(float(r["grasp_offset_y"]), 3), r["condition"])
    if r["status"] != "ok":
        e = r["error"]
        # As plot_sweep.py's failure_kind: the start (assembly or equilibrium) or the motion.
        kind = ("unreachable" if "unreachable target" in e
                else "no_posture" if ("no posture inside the joint ranges" in e or "initial posture is out of range" in e
                                      or "equilibrium start is out of range" in e)
                else "out_of_range" if "invalid result" in e and "max_range_excess_deg" in e else None)
        if kind is None:
            bad.append(f"{key}: failed for another reason: {e[:200]}")
        status[key] = kind
        continue
    status[key] = "ok"
    work[key] = work.get(key, 0.0) + float(r["work_J"])
    lo, hi = limits[r["coordinate"]]
    for col in ("initial_angle_deg", "final_angle_deg"):
        a = math.radians(float(r[col]))
        if not lo - math.radians(allow) <= a <= hi + math.radians(allow):
            bad.append(f"{key} {r['coordinate']} {col} = {r[col]} deg outside [{math.degrees(lo):.1f}, {math.degrees(hi):.1f}]")
worst = (0.0, None)
for (x, y, c), w in work.items():
    if c != "rigid_suited":
        continue
    for n in ((round(x + 0.05, 3), y, c), (x, round(y + 0.05, 3), c)):
        if n in work:
            ratio = max(w, work[n]) / min(w, work[n]) - 1
            worst = max(worst, (ratio, ((x, y), n[:2], round(w, 2), round(work[n], 2))))
print(f"rigid suited: {sum(1 for k in work if k[2] == 'rigid_suited')} valid cells, largest neighbour difference "
      f"{100 * worst[0]:.1f} % {worst[1]}")
if worst[0] > 0.25:
    bad.append(f"rigid suited neighbours differ by {100 * worst[0]:.1f} %: {worst[1]}")
for key, want in (((-0.2, 0.1, "rigid_suited"), "out_of_range"), ((-0.3, 0.1, "rigid_suited"), "no_posture"),
                  ((-0.2, -0.05, "rigid_suited"), "ok")):
    if status.get(key) != want:
        bad.append(f"{key}: {status.get(key)}, expected {want}")
counts = {}
for v in status.values():
    counts[v] = counts.get(v, 0) + 1
print("cells per outcome:", dict(sorted(counts.items())))
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY
"$sweep" --sweep spartan_sensitivity --output "$work/sens" > "$work/sens.log"
/usr/bin/python3 "$plot" "$work/sens"
test -s "$work/sens/figures/tornado_totals.png"; test -s "$work/sens/findings_robustness.md"
grep -q "robust\|fragile\|not reproduced" "$work/sens/findings_robustness.csv"
echo "shipped sweeps: all checks passed"
