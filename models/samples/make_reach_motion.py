#!/usr/bin/env python3
"""Writes reach_cycles_synthetic.mot: a SYNTHETIC motion of the bundled astronaut (no person was
recorded), shaped like an OpenSim motion file, for the README's worked example of
`inverse_dynamics --suit`.

The motion: standing in the foot restraint in the thesis's initial posture (knees 47 deg, hips
52 deg), the astronaut bobs at the knees, hips and ankles (both legs alike, so both feet stay in
the restraint: the pelvis weld holds) and reaches forward and back with both arms: shoulders
60 +- 25 deg, elbows 40 +- 30 deg, the trunk bending 0 +- 8 deg. 6 s at 100 frames/s. Values are
rounded to 1e-4 deg, as a motion-capture pipeline's export would be; speeds and accelerations are
left to the reader (inverse_dynamics fits a smoothing spline). Python 3 standard library only;
the output is byte-for-byte reproducible.

usage: make_reach_motion.py [OUTPUT]   (default: reach_cycles_synthetic.mot beside this script)
"""
import argparse
import math
import os

COORDINATES = [
    'r_ankle_rotation', 'r_ankle_inversion', 'r_ankle_flexion', 'r_knee_flexion', 'r_hip_rotation',
    'r_hip_adduction', 'r_hip_flexion', 'lumbar_flexion', 'lumbar_bending', 'lumbar_rotation',
    'r_shoulder_flexion', 'r_shoulder_adduction', 'r_shoulder_rotation', 'r_elbow_flexion', 'r_wrist_flexion',
    'r_wrist_deviation', 'r_wrist_rotation', 'l_shoulder_flexion', 'l_shoulder_adduction', 'l_shoulder_rotation',
    'l_elbow_flexion', 'l_wrist_flexion', 'l_wrist_deviation', 'l_wrist_rotation', 'l_ankle_rotation',
    'l_ankle_inversion', 'l_ankle_flexion', 'l_knee_flexion', 'l_hip_rotation', 'l_hip_adduction', 'l_hip_flexion']

# coordinate suffix -> (mean deg, amplitude deg, period s, phase rad); both sides alike.
WAVES = {
    'knee_flexion': (47, 8, 3.0, 0.0),
    'hip_flexion': (52, 6, 3.0, 0.0),
    'ankle_flexion': (0, 4, 3.0, 0.0),
    'shoulder_flexion': (60, 25, 2.0, 0.0),
    'elbow_flexion': (40, 30, 2.0, 0.6),
    'lumbar_flexion': (0, 8, 4.0, 0.0),
}
DURATION_S, RATE_HZ = 6.0, 100


def angle_deg(coordinate, t):
    key = coordinate[2:] if coordinate[:2] in ('r_', 'l_') else coordinate
    if key not in WAVES:
        return 0.0
    mean, amplitude, period, phase = WAVES[key]
    return mean + amplitude * math.sin(2 * math.pi * t / period + phase)


def main():
    default = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'reach_cycles_synthetic.mot')
    ap = argparse.ArgumentParser(description='Writes a SYNTHETIC sample motion of the bundled astronaut (no person '
                                             'was recorded) as an OpenSim .mot file, byte-for-byte reproducible.')
    ap.add_argument('output', nargs='?', default=default,
                    help='the .mot file to write (default: reach_cycles_synthetic.mot beside this script)')
    out = ap.parse_args().output
    if out.startswith('-'):
        ap.error(f'the output file name {out!r} starts with "-"')
    frames = int(round(DURATION_S * RATE_HZ)) + 1
    lines = ['Coordinates', 'version=1', f'nRows={frames}', f'nColumns={len(COORDINATES) + 1}', 'inDegrees=yes',
             'SYNTHETIC sample motion (no person was recorded): models/samples/make_reach_motion.py.',
             'Both legs alike (both feet in the foot restraint), both arms reaching forward and back.',
             'endheader', '\t'.join(['time'] + COORDINATES)]
    for k in range(frames):
        t = k / RATE_HZ
        lines.append('\t'.join([f'{t:.2f}'] + [f'{angle_deg(c, t):.4f}' for c in COORDINATES]))
    with open(out, 'w') as f:
        f.write('\n'.join(lines) + '\n')


if __name__ == '__main__':
    main()
