#!/usr/bin/env python3
"""Compares inverse_dynamics --suit's suit moments, power and work (from a task's recorded .mot)
with the suit torques the task itself applied (its suit_joints.csv).

usage: compare_suit_moments.py SUIT_CSV TASK_SUIT_JOINTS_CSV ID_STO MOMENT_TOL_NM POWER_TOL_W WORK_TOL_J

moment = sign * (hysteresis + damping) per suit joint (sign from the suit file); prints the
largest differences and exits 1 if one exceeds its tolerance."""
import csv
import sys


def read_suit(path):
    rows = [r for r in open(path) if not r.startswith('#')]
    return {r['suit_joint']: r for r in csv.DictReader(rows)}


def read_task(path):
    rows = [r for r in open(path) if not r.startswith('#')]
    return list(csv.DictReader(rows))


def read_sto(path):
    lines = open(path).read().splitlines()
    start = lines.index('endheader') + 1
    labels = lines[start].split('\t')
    return [dict(zip(labels, map(float, l.split('\t')))) for l in lines[start + 1:]]


def main():
    suit_path, task_path, sto_path = sys.argv[1:4]
    tol = dict(moment=float(sys.argv[4]), power=float(sys.argv[5]), work=float(sys.argv[6]))
    suit, task, sto = read_suit(suit_path), read_task(task_path), read_sto(sto_path)
    if len(task) != len(sto):
        sys.exit(f'frame counts differ: task {len(task)}, inverse_dynamics {len(sto)}')
    worst = dict(moment=(0.0, ''), power=(0.0, ''), work=(0.0, ''))
    compared = 0
    for joint, row in suit.items():
        if f'{joint}_hysteresis_torque_Nm' not in task[0]:
            continue
        coord, sign = row['coordinate'], float(row['sign'])
        compared += 1
        for t, s in zip(task, sto):
            if abs(float(t['time_s']) - s['time']) > 1e-9:
                sys.exit(f'times differ at {t["time_s"]}')
            expected = dict(
                moment=sign * (float(t[f'{joint}_hysteresis_torque_Nm']) + float(t[f'{joint}_damping_torque_Nm'])),
                power=float(t[f'{joint}_suit_power_W']), work=float(t[f'{joint}_suit_work_J']))
            got = dict(moment=s[f'{coord}_suit_moment'], power=s[f'{coord}_suit_power'], work=s[f'{coord}_suit_work'])
            for k in worst:
                d = abs(got[k] - expected[k])
                if d > worst[k][0]:
                    worst[k] = (d, f'{joint} at t = {s["time"]} s: {got[k]} against {expected[k]}')
    if compared == 0:
        sys.exit('no suit joint to compare')
    failed = False
    for k, (d, where) in worst.items():
        print(f'largest {k} difference {d:.3g} (tolerance {tol[k]:g}) {where}')
        failed |= d > tol[k]
    print(f'{compared} suit joints, {len(sto)} frames')
    sys.exit(1 if failed else 0)


if __name__ == '__main__':
    main()
