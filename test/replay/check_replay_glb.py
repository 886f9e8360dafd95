#!/usr/bin/env python3
"""Checks a replay .glb against the result it replays, by numbers (issue 24):

  - the container: magic 0x46546C67, version 2, lengths, 4-byte chunks, JSON that parses;
  - asset.extras.emusim: frames = the motion's rows, "+y", "m"; the suit's nodes only if suited;
  - the elbow: the forearm node's rotation relative to the upper arm's equals the recorded elbow
    angle (coordinates .mot, degrees) at every frame (float32 quaternions: 1e-4 rad);
  - with --stick (a task's stick_points.csv): each segment node's origin is its joint's recorded
    point (r_forearm at r_elbow, ...) within 1e-5 m (float32 of metre-sized numbers);
  - with --task: the driven body where the hands are: the payload or module node moves by the
    path or pull distance along its direction, each hand's centre of mass lies on the box's
    surface, the wheel's first spoke ends at the knob and the hand holds the knob; the distances
    are printed.
Exit 1 with one line per failure.
"""
import argparse
import csv
import json
import math
import struct
import sys

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def read_glb(path):
    data = open(path, "rb").read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    if magic != 0x46546C67 or version != 2 or length != len(data):
        sys.exit(f"{path}: header magic {magic:#x}, version {version}, length {length} of {len(data)} bytes")
    at, chunks = 12, []
    while at < len(data):
        n, kind = struct.unpack_from("<II", data, at)
        if n % 4:
            sys.exit(f"{path}: chunk length {n} is not a multiple of 4")
        chunks.append((kind, data[at + 8:at + 8 + n]))
        at += 8 + n
    if chunks[0][0] != 0x4E4F534A or chunks[1][0] != 0x004E4942:
        sys.exit(f"{path}: chunks are not JSON then BIN")
    return json.loads(chunks[0][1].decode("utf-8")), chunks[1][1]


def accessor(doc, binary, index):
    a = doc["accessors"][index]
    v = doc["bufferViews"][a["bufferView"]]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[a["type"]]
    values = struct.unpack_from(f"<{a['count'] * width}f", binary, v.get("byteOffset", 0))
    return [values[i:i + width] for i in range(0, len(values), width)]


def quat_mul(a, b):  # x, y, z, w
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def conj(q):
    return (-q[0], -q[1], -q[2], q[3])


def rotate(q, v):
    x, y, z, _ = quat_mul(quat_mul(q, (v[0], v[1], v[2], 0.0)), conj(q))
    return (x, y, z)


def angle(q):
    return 2 * math.atan2(math.sqrt(q[0] ** 2 + q[1] ** 2 + q[2] ** 2), abs(q[3]))


def dist(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def read_mot(path):
    lines = open(path).read().splitlines()
    k = lines.index("endheader")
    degrees = any(line.strip() == "inDegrees=yes" for line in lines[:k])
    labels = lines[k + 1].split("\t")
    rows = [[float(x) for x in line.split("\t")] for line in lines[k + 2:] if line.strip()]
    return labels, rows, degrees


def read_task(path):
    rows = csv.reader(line for line in open(path) if not line.startswith("#"))
    next(rows)
    return {r[0]: r[1] for r in rows if len(r) >= 2}


def box_distance(point, centre, q, size):
    """Distance (m) from a point to the surface of a box (centre, orientation q, edge lengths)."""
    local = rotate(conj(q), [p - c for p, c in zip(point, centre)])
    d = [abs(x) - s / 2 for x, s in zip(local, size)]
    outside = math.sqrt(sum(max(x, 0.0) ** 2 for x in d))
    return outside if outside > 0 else -max(d)  # inside: the depth below the nearest face


def main():
    p = argparse.ArgumentParser()
    p.add_argument("glb")
    p.add_argument("--mot", required=True, help="the coordinates the replay shows (.mot)")
    p.add_argument("--suited", choices=("yes", "no"), required=True)
    p.add_argument("--stick", help="stick_points.csv of the condition")
    p.add_argument("--task", help="the task file of the run")
    a = p.parse_args()
    doc, binary = read_glb(a.glb)
    e = doc["asset"]["extras"]["emusim"]
    labels, mot, degrees = read_mot(a.mot)
    print(f"{a.glb}: {len(doc['nodes'])} nodes, {len(doc['meshes'])} meshes, {len(binary)} bytes of buffer, "
          f"{e['frames']} frames over {e['duration_s']:.6g} s")
    if e["frames"] != len(mot) or e["up"] != "+y" or e["units"] != "m":
        fail(f"extras {e}: expected {len(mot)} frames, +y, m")
    names = {n["name"]: i for i, n in enumerate(doc["nodes"])}
    if ("suit:trunk" in names) != (a.suited == "yes"):
        fail(f"suit:trunk present: {'suit:trunk' in names}, suited: {a.suited}")
    track = {}
    anim = doc["animations"][0]
    times = None
    for ch in anim["channels"]:
        s = anim["samplers"][ch["sampler"]]
        times = accessor(doc, binary, s["input"])
        track.setdefault(doc["nodes"][ch["target"]["node"]]["name"], {})[ch["target"]["path"]] = accessor(doc, binary, s["output"])
    if len(times) != len(mot) or abs(times[0][0]) > 0 or abs(times[-1][0] - (mot[-1][0] - mot[0][0])) > 1e-5:
        fail(f"animation times: {len(times)} from {times[0][0]} to {times[-1][0]}; motion {len(mot)} rows")
    worst_unit = max(abs(math.sqrt(sum(c * c for c in q)) - 1) for t in track.values() for q in t.get("rotation", []))
    if worst_unit > 1e-6:
        fail(f"a rotation quaternion is off unit length by {worst_unit}")

    # The elbows: the forearm's rotation relative to the upper arm is the elbow angle.
    for side in "rl":
        col = labels.index(f"{side}_elbow_flexion")
        worst = 0.0
        for f, row in enumerate(mot):
            elbow = math.radians(row[col]) if degrees else row[col]
            rel = quat_mul(conj(track[f"{side}_upper_arm"]["rotation"][f]), track[f"{side}_forearm"]["rotation"][f])
            worst = max(worst, abs(angle(rel) - abs(elbow)))
        print(f"  {side}_forearm against {side}_upper_arm: the recorded elbow angle within {worst:.2e} rad")
        if worst > 1e-4:
            fail(f"{side} elbow: the nodes' relative rotation differs from the recorded angle by {worst} rad")
    joints = [n for n in doc["nodes"] if n["name"].startswith("joint:") and n["name"].count(":") == 1]  # not their meshes
    if bool(joints) != (a.suited == "yes"):
        fail(f"{len(joints)} joint nodes on a{'' if a.suited == 'yes' else 'n un'}suited replay")
    if "joint:r_elbow_flexion" in track:  # at the elbow, the forearm's origin
        worst = max(dist(p, q) for p, q in zip(track["joint:r_elbow_flexion"]["translation"], track["r_forearm"]["translation"]))
        peaks = ", ".join(f"{n['name'][6:]} {n['extras']['peak_abs_torque_Nm']:.3g}" for n in joints)
        print(f"  {len(joints)} suit joints, peak |torque| (N m): {peaks}; the elbow's at the forearm's origin within {worst:.1e} m")
        if worst > 1e-6 or any(len(n["extras"]["torque_Nm"]) != len(mot) for n in joints):
            fail("joint:r_elbow_flexion is not at the forearm's origin, or a joint's torques are not one per frame")
    ua, fa = track["r_upper_arm"]["translation"][0], track["r_forearm"]["translation"][0]
    print(f"  upper arm length (shoulder to elbow node): {dist(ua, fa):.4f} m")

    if a.stick:
        rows = list(csv.reader(open(a.stick)))
        head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
        point = lambda name, f: [data[f][head.index(f"{name}_{k}_m")] for k in "xyz"]  # noqa: E731
        pairs = [(f"{s}_{seg}", f"{s}_{joint}") for s in "rl" for seg, joint in
                 (("shank", "ankle"), ("thigh", "knee"), ("upper_arm", "shoulder"), ("forearm", "elbow"), ("hand", "wrist"))]
        pairs += [("trunk", "lumbar"), ("pelvis_r", "r_hip"), ("pelvis_l", "l_hip")]
        worst = max(dist(track[n]["translation"][f], point(j, f)) for n, j in pairs for f in range(len(data)))
        print(f"  segment nodes at their recorded joint centres within {worst:.2e} m")
        if worst > 1e-5:
            fail(f"a segment node is {worst} m from its recorded joint centre")
        if a.task:
            t = read_task(a.task)
            kind = t["driven_body"]
            hands = ["r_hand_cm", "l_hand_cm"] if kind != "wheel" else [t.get("hand", "r_hand") + "_cm"]
            if kind in ("payload", "module"):
                size = [float(t[f"{kind}_size_{k}"]) for k in "xyz"]
                tr, rot = track[kind]["translation"], track[kind]["rotation"]
                key = "path" if kind == "payload" else "rail"
                direction = [float(t[f"{key}_direction_{k}"]) for k in "xyz"]
                n = math.sqrt(sum(c * c for c in direction))
                distance = float(t["path_distance" if kind == "payload" else "pull_distance"])
                moved = [b - c for b, c in zip(tr[-1], tr[0])]
                along = sum(m * d / n for m, d in zip(moved, direction))
                print(f"  {kind} node moved {along:.6f} m along its direction ({distance} m in the task file), "
                      f"{dist(moved, [along * d / n for d in direction]):.2e} m across")
                if abs(along - distance) > 1e-5 or dist(moved, [along * d / n for d in direction]) > 1e-5:
                    fail(f"{kind}: moved {moved}, expected {distance} m along {direction}")
                if kind == "module":  # the rail under the module (static: the node's own translation)
                    rail = doc["nodes"][names["rail"]]["translation"]
                    below = tr[0][1] - rail[1]
                    print(f"  rail {below:.3f} m below the module's centre (the box: {min(size) / 2:.2f} to {max(size) / 2:.2f} m half size)")
                    if not min(size) / 2 < below < max(size) / 2 + 0.1:
                        fail(f"the rail is {below} m below the module's centre")
                worst = max(abs(box_distance(point(h, f), tr[f], rot[f], size)) for h in hands for f in range(len(data)))
                print(f"  hand-to-{kind} distance (each hand's centre of mass to the box's surface): at most {worst:.2e} m")
                if worst > 1e-4:
                    fail(f"a hand is {worst} m from the {kind}'s surface")
            elif kind == "wheel":
                radius = float(t["wheel_radius"])
                w, k = track["wheel"], track["knob"]["translation"]
                spoke = max(dist([c + r for c, r in zip(w["translation"][f], rotate(w["rotation"][f], (radius, 0, 0)))], k[f])
                            for f in range(len(data)))
                hand = max(dist(point(hands[0], f), k[f]) for f in range(len(data)))
                turned = angle(quat_mul(conj(w["rotation"][0]), w["rotation"][-1]))
                print(f"  wheel turned {math.degrees(turned):.4f} deg (task: {t['turn_angle']} deg); spoke end to knob "
                      f"{spoke:.2e} m; hand-to-knob distance at most {hand:.2e} m")
                if spoke > 1e-5 or hand > 1e-4 or abs(math.degrees(turned) - float(t["turn_angle"])) > 1e-3:
                    fail(f"wheel: spoke {spoke} m, hand {hand} m from the knob, turned {math.degrees(turned)} deg")
    if failures:
        print(f"check_replay_glb: {len(failures)} failure(s)")
        return 1
    print("check_replay_glb: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
