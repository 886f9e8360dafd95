#!/usr/bin/python3
"""Writes the two-link-arm motion fixtures (run from this folder; stdlib only).

q_shoulder(t) = 0.5 sin(pi t),  q_elbow(t) = 0.8 + 0.4 sin(2 pi t + 0.3)   (rad), t in [0, 1] s,
101 frames at 10 ms. Files:
  two_link_arm_motion.csv      radians, with exact _speed and _acceleration columns
  two_link_arm_motion_rad.csv  radians, coordinates only (derivatives from the spline)
  two_link_arm_motion_deg.mot  OpenSim .mot, inDegrees=yes, coordinates only
  bad_motion_missing_column.csv  no elbow column
  astronaut_motion.mot         all astronaut coordinates, degrees (see the end of this file)
"""
import math

T = [i * 0.01 for i in range(101)]


def q(t):
    return (0.5 * math.sin(math.pi * t), 0.8 + 0.4 * math.sin(2 * math.pi * t + 0.3))


def qd(t):
    return (0.5 * math.pi * math.cos(math.pi * t),
            0.4 * 2 * math.pi * math.cos(2 * math.pi * t + 0.3))


def qdd(t):
    return (-0.5 * math.pi ** 2 * math.sin(math.pi * t),
            -0.4 * (2 * math.pi) ** 2 * math.sin(2 * math.pi * t + 0.3))


def g(x):
    return "%.17g" % x


with open("two_link_arm_motion.csv", "w") as f:
    f.write("# two-link arm test motion, radians; exact derivatives (make_motion_fixtures.py)\n")
    f.write("time,shoulder,elbow,shoulder_speed,elbow_speed,shoulder_acceleration,"
            "elbow_acceleration\n")
    for t in T:
        f.write(",".join(g(x) for x in (t,) + q(t) + qd(t) + qdd(t)) + "\n")
with open("two_link_arm_motion_rad.csv", "w") as f:
    f.write("# two-link arm test motion, radians, coordinates only (make_motion_fixtures.py)\n")
    f.write("time,shoulder,elbow\n")
    for t in T:
        f.write(",".join(g(x) for x in (t,) + q(t)) + "\n")
with open("two_link_arm_motion_deg.mot", "w") as f:
    f.write("Coordinates\nversion=1\nnRows=%d\nnColumns=3\ninDegrees=yes\n" % len(T))
    f.write("Units are S.I. units (second, meters, Newtons, ...)\nAngles are in degrees.\n")
    f.write("endheader\ntime\tshoulder\telbow\n")
    for t in T:
        a, b = q(t)
        f.write("\t".join(g(x) for x in (t, math.degrees(a), math.degrees(b))) + "\n")
with open("bad_motion_missing_column.csv", "w") as f:
    f.write("# bad: no elbow column\ntime,shoulder\n")
    for t in T[:10]:
        f.write("%s,%s\n" % (g(t), g(q(t)[0])))

# astronaut_motion.mot: every coordinate of models/astronaut/astronaut.urdf, 21 frames at 50 ms,
# q_i(t) = 10 deg * sin(2 pi 0.5 t + i) + 5 deg, degrees (inDegrees=yes), no speeds.
import re

with open("../../../models/astronaut/astronaut.urdf") as f:
    names = re.findall(r'<joint name="([^"]+)" type="revolute">', f.read())
TA = [i * 0.05 for i in range(21)]
with open("astronaut_motion.mot", "w") as f:
    f.write("Coordinates\nversion=1\nnRows=%d\nnColumns=%d\ninDegrees=yes\n"
            % (len(TA), len(names) + 1))
    f.write("Angles are in degrees.\nendheader\n")
    f.write("\t".join(["time"] + names) + "\n")
    for t in TA:
        vals = [t] + [10.0 * math.sin(math.pi * t + i) + 5.0 for i in range(len(names))]
        f.write("\t".join(g(x) for x in vals) + "\n")
