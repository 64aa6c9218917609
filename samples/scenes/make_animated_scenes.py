#!/usr/bin/env python3
"""Writes the animated sample scenes (orbit.gltf, fold.gltf) next to this script.

orbit.gltf: a ground quad and a cube moved by node animation: translation LINEAR (a circle),
rotation LINEAR (a spin), scale CUBICSPLINE (a pulse), and a child cube with a STEP rotation.
fold.gltf: a ground quad and a closed square tube skinned to two joints; the second joint turns
170 degrees about z over two seconds, folding the tube's far half back through its near half
(a self-intersecting deformation).
Run once; the outputs are committed (a few KB each)."""
import base64, json, math, os, struct

class Doc:
    def __init__(self):
        self.blob = bytearray(); self.views = []; self.accessors = []
    def add(self, fmt, values, type_, component=5126, count=None, minmax=False, target=None):
        while len(self.blob) % 4: self.blob.append(0)
        off = len(self.blob)
        self.blob += struct.pack('<%d%s' % (len(values), fmt), *values)
        view = {"buffer": 0, "byteOffset": off, "byteLength": len(self.blob) - off}
        if target: view["target"] = target
        self.views.append(view)
        n = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[type_]
        acc = {"bufferView": len(self.views) - 1, "componentType": component, "count": count or len(values) // n, "type": type_}
        if minmax:
            acc["min"] = [min(values[i::n]) for i in range(n)]; acc["max"] = [max(values[i::n]) for i in range(n)]
        self.accessors.append(acc)
        return len(self.accessors) - 1
    def gltf(self, **parts):
        g = {"asset": {"version": "2.0", "generator": "svgen make_animated_scenes.py"},
             "buffers": [{"byteLength": len(self.blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.blob)).decode()}],
             "bufferViews": self.views, "accessors": self.accessors}
        g.update(parts)
        return g

def ground(doc, half, y=0.0):
    p = [-half, y, -half, -half, y, half, half, y, half, half, y, -half]
    return {"primitives": [{"attributes": {"POSITION": doc.add('f', p, "VEC3", minmax=True)},
                            "indices": doc.add('H', [0, 1, 2, 0, 2, 3], "SCALAR", 5123), "material": 0}]}

def box(lo, hi):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    p = [x0,y0,z0, x1,y0,z0, x1,y1,z0, x0,y1,z0, x0,y0,z1, x1,y0,z1, x1,y1,z1, x0,y1,z1]
    i = [0,2,1, 0,3,2, 4,5,6, 4,6,7, 0,1,5, 0,5,4, 3,7,6, 3,6,2, 0,4,7, 0,7,3, 1,2,6, 1,6,5]
    return p, i

materials = [{"pbrMetallicRoughness": {"baseColorFactor": [0.75, 0.75, 0.72, 1]}},
             {"pbrMetallicRoughness": {"baseColorFactor": [0.85, 0.35, 0.25, 1]}},
             {"pbrMetallicRoughness": {"baseColorFactor": [0.3, 0.5, 0.85, 1]}}]

def orbit():
    d = Doc()
    cp, ci = box((-0.5, -0.5, -0.5), (0.5, 0.5, 0.5))
    cube = {"primitives": [{"attributes": {"POSITION": d.add('f', cp, "VEC3", minmax=True)},
                            "indices": d.add('H', ci, "SCALAR", 5123), "material": 1}]}
    small = {"primitives": [{"attributes": {"POSITION": d.add('f', [0.4 * v for v in cp], "VEC3", minmax=True)},
                             "indices": d.add('H', ci, "SCALAR", 5123), "material": 2}]}
    times = [i * 0.5 for i in range(9)]
    tin = d.add('f', times, "SCALAR", minmax=True)
    trans = []
    for t in times:
        a = t / 4.0 * 2 * math.pi
        trans += [1.8 * math.cos(a), 1.4 + 0.3 * math.sin(2 * a), 1.8 * math.sin(a)]
    rot = []
    for t in times:
        a = t / 4.0 * math.pi  # half a turn per 4 s keeps slerp on the short arc between keys
        axis = (0.0, 1.0, 0.0)
        rot += [axis[0] * math.sin(a / 2), axis[1] * math.sin(a / 2), axis[2] * math.sin(a / 2), math.cos(a / 2)]
    stimes = [0.0, 2.0, 4.0]
    scale = []  # CUBICSPLINE: in-tangent, value, out-tangent per key
    for k, s in enumerate([1.0, 1.3, 1.0]):
        tan = [0.0, 0.0, 0.0] if k != 1 else [0.0, 0.0, 0.0]
        scale += tan + [s, s, s] + tan
    step_times = [0.0, 1.0, 2.0, 3.0]
    step = []
    for k in range(4):
        a = k * math.pi / 4
        step += [math.sin(a / 2), 0.0, 0.0, math.cos(a / 2)]
    samplers = [{"input": tin, "output": d.add('f', trans, "VEC3"), "interpolation": "LINEAR"},
                {"input": tin, "output": d.add('f', rot, "VEC4"), "interpolation": "LINEAR"},
                {"input": d.add('f', stimes, "SCALAR", minmax=True), "output": d.add('f', scale, "VEC3"), "interpolation": "CUBICSPLINE"},
                {"input": d.add('f', step_times, "SCALAR", minmax=True), "output": d.add('f', step, "VEC4"), "interpolation": "STEP"}]
    channels = [{"sampler": 0, "target": {"node": 1, "path": "translation"}},
                {"sampler": 1, "target": {"node": 1, "path": "rotation"}},
                {"sampler": 2, "target": {"node": 1, "path": "scale"}},
                {"sampler": 3, "target": {"node": 2, "path": "rotation"}}]
    nodes = [{"name": "ground", "mesh": 0}, {"name": "cube", "mesh": 1, "translation": trans[0:3], "children": [2]},
             {"name": "moon", "mesh": 2, "translation": [0.0, 0.9, 0.0]}]
    return d.gltf(scene=0, scenes=[{"nodes": [0, 1]}], nodes=nodes, meshes=[ground(d, 4.0), cube, small], materials=materials,
                  animations=[{"name": "orbit", "samplers": samplers, "channels": channels}])

def fold():
    d = Doc()
    segments, length, half, y = 16, 4.0, 0.25, 1.5
    pos, joints, weights = [], [], []
    for s in range(segments + 1):
        x = length * s / segments
        w1 = min(1.0, max(0.0, (x - 1.75) / 0.5))
        for (dy, dz) in [(-half, -half), (half, -half), (half, half), (-half, half)]:
            pos += [x, y + dy, dz]; joints += [0, 1, 0, 0]; weights += [1.0 - w1, w1, 0.0, 0.0]
    idx = []
    for s in range(segments):
        a, b = 4 * s, 4 * (s + 1)
        for k in range(4):
            k1 = (k + 1) % 4
            idx += [a + k, a + k1, b + k1, a + k, b + k1, b + k]
    idx += [0, 2, 1, 0, 3, 2]
    e = 4 * segments
    idx += [e, e + 1, e + 2, e, e + 2, e + 3]
    tube = {"primitives": [{"attributes": {"POSITION": d.add('f', pos, "VEC3", minmax=True), "JOINTS_0": d.add('B', joints, "VEC4", 5121),
                                           "WEIGHTS_0": d.add('f', weights, "VEC4")},
                            "indices": d.add('H', idx, "SCALAR", 5123), "material": 1}]}
    ibm = [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,-y,0,1,  1,0,0,0, 0,1,0,0, 0,0,1,0, -2.0,-y,0,1]
    skin = {"joints": [2, 3], "inverseBindMatrices": d.add('f', ibm, "MAT4"), "skeleton": 2}
    times = [0.0, 1.0, 2.0]
    rot = []
    for deg in [0.0, 85.0, 170.0]:
        a = math.radians(deg)
        rot += [0.0, 0.0, math.sin(a / 2), math.cos(a / 2)]
    samplers = [{"input": d.add('f', times, "SCALAR", minmax=True), "output": d.add('f', rot, "VEC4"), "interpolation": "LINEAR"}]
    nodes = [{"name": "ground", "mesh": 0}, {"name": "tube", "mesh": 1, "skin": 0},
             {"name": "root", "translation": [0.0, y, 0.0], "children": [3]}, {"name": "hinge", "translation": [2.0, 0.0, 0.0]}]
    return d.gltf(scene=0, scenes=[{"nodes": [0, 1, 2]}], nodes=nodes, meshes=[ground(d, 4.0), tube], skins=[skin],
                  materials=materials, animations=[{"name": "fold", "samplers": samplers, "channels": [{"sampler": 0, "target": {"node": 3, "path": "rotation"}}]}])

here = os.path.dirname(os.path.abspath(__file__))
for name, g in [("orbit.gltf", orbit()), ("fold.gltf", fold())]:
    with open(os.path.join(here, name), "w") as f:
        json.dump(g, f, separators=(",", ":"))
        f.write("\n")
