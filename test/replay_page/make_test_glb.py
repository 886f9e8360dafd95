#!/usr/bin/env python3
"""A small animated glTF 2.0 binary (.glb) and its curves, standing in for emusim's own export
(replay/, issue 24) while the page and its browser test are developed: a torso, a right upper arm
and forearm that flex at the shoulder and elbow, a translucent suit shell over the upper arm, and a
payload that moves forward, with one animation named "motion" (LINEAR samplers, as the contract
between replay-glb and replay-page says). Standard library only.

usage: make_test_glb.py OUT.glb OUT_curves.csv [FRAMES]
The curves file is a CSV: time_s, then <joint>:torque_Nm and <joint>:work_J per joint.
"""
import json
import math
import struct
import sys


def box(sx, sy, sz):
    """A box centred at the origin: 24 vertices (flat normals), 36 indices."""
    hx, hy, hz = sx / 2, sy / 2, sz / 2
    faces = [((1, 0, 0), [(hx, -hy, -hz), (hx, hy, -hz), (hx, hy, hz), (hx, -hy, hz)]),
             ((-1, 0, 0), [(-hx, -hy, hz), (-hx, hy, hz), (-hx, hy, -hz), (-hx, -hy, -hz)]),
             ((0, 1, 0), [(-hx, hy, -hz), (-hx, hy, hz), (hx, hy, hz), (hx, hy, -hz)]),
             ((0, -1, 0), [(-hx, -hy, hz), (-hx, -hy, -hz), (hx, -hy, -hz), (hx, -hy, hz)]),
             ((0, 0, 1), [(-hx, -hy, hz), (hx, -hy, hz), (hx, hy, hz), (-hx, hy, hz)]),
             ((0, 0, -1), [(hx, -hy, -hz), (-hx, -hy, -hz), (-hx, hy, -hz), (hx, hy, -hz)])]
    pos, nor, idx = [], [], []
    for n, quad in faces:
        base = len(pos)
        pos += quad
        nor += [n] * 4
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nor, idx


class Builder:
    def __init__(self):
        self.bin = bytearray()
        self.gltf = {"asset": {"version": "2.0", "generator": "emusim test/replay_page/make_test_glb.py"},
                     "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "materials": [],
                     "nodes": [], "scenes": [{"nodes": []}], "scene": 0, "animations": []}

    def view(self, data, target=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target:
            view["target"] = target
        self.bin += data
        self.gltf["bufferViews"].append(view)
        return len(self.gltf["bufferViews"]) - 1

    def accessor(self, values, kind, target=None, component=5126, minmax=False):
        width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[kind]
        flat = [v for item in values for v in (item if width > 1 else (item,))]
        fmt = "<%d%s" % (len(flat), "f" if component == 5126 else "H")
        acc = {"bufferView": self.view(struct.pack(fmt, *flat), target), "componentType": component,
               "count": len(values), "type": kind}
        if minmax:
            cols = [[(item if width > 1 else (item,))[k] for item in values] for k in range(width)]
            acc["min"] = [min(c) for c in cols]
            acc["max"] = [max(c) for c in cols]
        self.gltf["accessors"].append(acc)
        return len(self.gltf["accessors"]) - 1

    def material(self, name, rgba, blend=False):
        m = {"name": name, "pbrMetallicRoughness": {"baseColorFactor": rgba, "metallicFactor": 0.0,
                                                     "roughnessFactor": 0.7}}
        if blend:
            m["alphaMode"] = "BLEND"
        self.gltf["materials"].append(m)
        return len(self.gltf["materials"]) - 1

    def mesh(self, name, size, material):
        pos, nor, idx = box(*size)
        prim = {"attributes": {"POSITION": self.accessor(pos, "VEC3", 34962, minmax=True),
                               "NORMAL": self.accessor(nor, "VEC3", 34962)},
                "indices": self.accessor(idx, "SCALAR", 34963, component=5123), "material": material}
        self.gltf["meshes"].append({"name": name, "primitives": [prim]})
        return len(self.gltf["meshes"]) - 1

    def node(self, name, translation, mesh=None, children=()):
        n = {"name": name, "translation": list(translation)}
        if mesh is not None:
            n["mesh"] = mesh
        if children:
            n["children"] = list(children)
        self.gltf["nodes"].append(n)
        return len(self.gltf["nodes"]) - 1

    def glb(self):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.gltf["buffers"] = [{"byteLength": len(self.bin)}]
        js = json.dumps(self.gltf, separators=(",", ":")).encode()
        js += b" " * (-len(js) % 4)
        total = 12 + 8 + len(js) + 8 + len(self.bin)
        return (struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(js), 0x4E4F534A) + js +
                struct.pack("<II", len(self.bin), 0x004E4942) + bytes(self.bin))


def quat_z(angle):
    """Rotation about +z (the astronaut's right): positive turns +x (anterior) towards +y (up)."""
    return (0.0, 0.0, math.sin(angle / 2), math.cos(angle / 2))


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    frames = int(sys.argv[3]) if len(sys.argv) == 4 else 41
    if frames < 2:
        sys.exit("make_test_glb.py: FRAMES must be at least 2, got %d" % frames)
    duration_s = 2.0
    b = Builder()
    body = b.material("body", [0.93, 0.76, 0.62, 1.0])
    suit = b.material("suit", [0.95, 0.95, 0.97, 0.35], blend=True)
    payload_mat = b.material("payload", [0.85, 0.35, 0.1, 1.0])
    # Segment meshes hang below their joint (the node's origin), as a URDF link below its joint.
    # A child node holds each mesh's offset, so the segment node's origin stays at its joint.
    fmesh = b.node("r_forearm_mesh", (0.0, -0.14, 0.0), b.mesh("r_forearm_geom", (0.08, 0.28, 0.08), body))
    forearm = b.node("r_forearm", (0.0, -0.30, 0.0), children=(fmesh,))
    umesh = b.node("r_upper_arm_mesh", (0.0, -0.15, 0.0), b.mesh("r_upper_arm_geom", (0.10, 0.30, 0.10), body))
    ushell = b.node("r_upper_arm_suit", (0.0, -0.15, 0.0), b.mesh("r_upper_arm_suit", (0.14, 0.33, 0.14), suit))
    upper = b.node("r_upper_arm", (0.0, 0.22, 0.2), children=(umesh, ushell, forearm))
    head = b.node("head", (0.0, 0.36, 0.0), b.mesh("head", (0.18, 0.22, 0.18), body))
    torso = b.node("torso", (0.0, 1.1, 0.0), b.mesh("torso", (0.25, 0.55, 0.36), body), children=(upper, head))
    pelvis_legs = b.node("legs", (0.0, 0.42, 0.0), b.mesh("legs", (0.2, 0.84, 0.3), body))
    payload = b.node("payload", (0.45, 1.0, 0.2), b.mesh("payload", (0.2, 0.2, 0.2), payload_mat))
    b.gltf["scenes"][0]["nodes"] = [torso, pelvis_legs, payload]

    times = [duration_s * i / (frames - 1) for i in range(frames)]
    phase = [math.sin(math.pi * t / duration_s) for t in times]  # 0 -> 1 -> 0
    shoulder = [1.2 * p for p in phase]  # flexion (rad)
    elbow = [0.9 * p for p in phase]
    t_acc = b.accessor(times, "SCALAR", minmax=True)
    samplers, channels = [], []
    for node, values in ((upper, [quat_z(a) for a in shoulder]), (forearm, [quat_z(a) for a in elbow])):
        samplers.append({"input": t_acc, "output": b.accessor(values, "VEC4"), "interpolation": "LINEAR"})
        channels.append({"sampler": len(samplers) - 1, "target": {"node": node, "path": "rotation"}})
    moves = [(0.45 + 0.25 * (t / duration_s), 1.0 + 0.1 * p, 0.2) for t, p in zip(times, phase)]
    samplers.append({"input": t_acc, "output": b.accessor(moves, "VEC3"), "interpolation": "LINEAR"})
    channels.append({"sampler": len(samplers) - 1, "target": {"node": payload, "path": "translation"}})
    b.gltf["animations"] = [{"name": "motion", "samplers": samplers, "channels": channels}]
    b.gltf["asset"]["extras"] = {"emusim": {"task": "test_arm", "condition": "suited", "frames": frames,
                                            "duration_s": duration_s, "up": "+y", "units": "m"}}
    with open(sys.argv[1], "wb") as f:
        f.write(b.glb())

    # Curves: torque of a spring-like joint and its cumulative work (trapezoid of torque * dq).
    def curves(q, stiffness):
        tau = [stiffness * a for a in q]
        work = [0.0]
        for i in range(1, len(q)):
            work.append(work[-1] + 0.5 * (tau[i] + tau[i - 1]) * (q[i] - q[i - 1]))
        return tau, work
    cols = [("r_shoulder_flexion", *curves(shoulder, 8.0)), ("r_elbow_flexion", *curves(elbow, 4.0))]
    with open(sys.argv[2], "w") as f:
        f.write(",".join(["time_s"] + ["%s:torque_Nm,%s:work_J" % (c[0], c[0]) for c in cols]) + "\n")
        for i, t in enumerate(times):
            f.write(",".join(["%.6g" % t] + ["%.6g,%.6g" % (c[1][i], c[2][i]) for c in cols]) + "\n")


if __name__ == "__main__":
    main()
