#!/usr/bin/env python3
"""Mesh building blocks for the asset generators (generate.py, generate_hand.py):
vector helpers, a triangle mesh with its primitives (revolve, box, torus,
swept circle), and writers for OBJ, OFF, STL, PLY and glTF.

Standard library only.
"""

import base64
import json
import math
import os
import struct
import sys

# ---------------------------------------------------------------- vectors

def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def mul(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return (a[0] / n, a[1] / n, a[2] / n)


# ---------------------------------------------------------------- mesh

class Mesh:
    def __init__(self):
        self.v = []  # (x, y, z)
        self.t = []  # (i, j, k), counter-clockwise seen from outside

    def vertex(self, p):
        self.v.append(tuple(float(c) for c in p))
        return len(self.v) - 1

    def tri(self, a, b, c):
        self.t.append((a, b, c))

    def quad(self, a, b, c, d):
        self.tri(a, b, c)
        self.tri(a, c, d)

    def append(self, other):
        base = len(self.v)
        self.v.extend(other.v)
        self.t.extend((a + base, b + base, c + base) for a, b, c in other.t)

    def transform(self, f):
        self.v = [tuple(f(p)) for p in self.v]

    def signed_volume(self):
        return sum(dot(self.v[a], cross(self.v[b], self.v[c])) for a, b, c in self.t) / 6.0

    def center_of_mass(self):
        vol, acc = 0.0, (0.0, 0.0, 0.0)
        for a, b, c in self.t:
            pa, pb, pc = self.v[a], self.v[b], self.v[c]
            dv = dot(pa, cross(pb, pc)) / 6.0
            vol += dv
            acc = add(acc, mul(add(add(pa, pb), pc), dv / 4.0))
        return mul(acc, 1.0 / vol)

    def check_closed(self, name):
        edges = {}
        for a, b, c in self.t:
            for e in ((a, b), (b, c), (c, a)):
                edges[e] = edges.get(e, 0) + 1
        for (a, b), n in edges.items():
            if n != 1 or edges.get((b, a), 0) != 1:
                sys.exit(f"{name}: edge {a}-{b} is not shared by exactly two opposite triangles")
        if self.signed_volume() <= 0:
            sys.exit(f"{name}: winding is not outward (signed volume {self.signed_volume()})")


def revolve(profile, segments):
    """Surface of revolution about z of a closed (r, z) polygon.

    The profile runs so that the material lies to its left when r points
    right and z up (counter-clockwise); points with r == 0 are on the axis.
    """
    m = Mesh()
    rings = []
    for r, z in profile:
        if r == 0.0:
            rings.append([m.vertex((0.0, 0.0, z))] * segments)
        else:
            rings.append([m.vertex((r * math.cos(2 * math.pi * k / segments),
                                    r * math.sin(2 * math.pi * k / segments), z))
                          for k in range(segments)])
    n = len(profile)
    for i in range(n):
        j = (i + 1) % n
        (ri, _), (rj, _) = profile[i], profile[j]
        if ri == 0.0 and rj == 0.0:
            continue
        for k in range(segments):
            k1 = (k + 1) % segments
            a, b, c, d = rings[i][k], rings[i][k1], rings[j][k1], rings[j][k]
            if ri == 0.0:
                m.tri(a, c, d)
            elif rj == 0.0:
                m.tri(a, b, c)
            else:
                m.quad(a, b, c, d)
    if m.signed_volume() < 0:
        m.t = [(a, c, b) for a, b, c in m.t]
    return m


def box(sx, sy, sz):
    m = Mesh()
    idx = {}
    for i in (0, 1):
        for j in (0, 1):
            for k in (0, 1):
                idx[i, j, k] = m.vertex(((i - 0.5) * sx, (j - 0.5) * sy, k * sz))
    for axis in range(3):
        for side in (0, 1):
            def corner(u, v):
                p = [0, 0, 0]
                p[axis] = side
                p[(axis + 1) % 3] = u
                p[(axis + 2) % 3] = v
                return idx[tuple(p)]
            q = [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)]
            if side == 0:
                q.reverse()
            m.quad(*q)
    return m


def torus(major, minor, nu, nv):
    """Tube angles offset by half a step: the outer equator runs mid-face, so
    contacts there have horizontal normals."""
    m = Mesh()
    grid = [[m.vertex(((major + minor * math.cos(2 * math.pi * (j + 0.5) / nv)) * math.cos(2 * math.pi * i / nu),
                       (major + minor * math.cos(2 * math.pi * (j + 0.5) / nv)) * math.sin(2 * math.pi * i / nu),
                       minor + minor * math.sin(2 * math.pi * (j + 0.5) / nv)))
             for j in range(nv)] for i in range(nu)]
    for i in range(nu):
        for j in range(nv):
            i1, j1 = (i + 1) % nu, (j + 1) % nv
            m.quad(grid[i][j], grid[i1][j], grid[i1][j1], grid[i][j1])
    return m


def sweep_circle(path, radius, sides):
    """Closed tube of circular section along an open polyline in the x-z plane,
    mitred at the joints and capped at both ends."""
    m = Mesh()
    rings = []
    y = (0.0, 1.0, 0.0)
    for i, p in enumerate(path):
        t_in = unit(sub(p, path[i - 1])) if i > 0 else None
        t_out = unit(sub(path[i + 1], p)) if i + 1 < len(path) else None
        t = unit(add(t_in or t_out, t_out or t_in))
        side = cross(y, t)                       # in-plane normal of the path
        seg = t_in or t_out
        stretch = 1.0 / max(dot(t, seg), 1e-9)   # mitre keeps the wall thickness
        rings.append([m.vertex(add(p, add(mul(y, radius * math.cos(2 * math.pi * k / sides)),
                                          mul(side, stretch * radius * math.sin(2 * math.pi * k / sides)))))
                      for k in range(sides)])
    for i in range(len(rings) - 1):
        for k in range(sides):
            k1 = (k + 1) % sides
            m.quad(rings[i][k], rings[i][k1], rings[i + 1][k1], rings[i + 1][k])
    first, last = rings[0], rings[-1]
    for k in range(1, sides - 1):
        m.tri(first[0], first[k + 1], first[k])
        m.tri(last[0], last[k], last[k + 1])
    if m.signed_volume() < 0:
        m.t = [(a, c, b) for a, b, c in m.t]
    return m


# ---------------------------------------------------------------- writers

def write_obj(m, path, title):
    with open(path, "w", newline="\n") as f:
        f.write(f"# {title}: generated by assets/generate.py, millimetres\n")
        f.write(f"o {os.path.splitext(os.path.basename(path))[0]}\n")
        for p in m.v:
            f.write("v %.6f %.6f %.6f\n" % p)
        for a, b, c in m.t:
            f.write(f"f {a + 1} {b + 1} {c + 1}\n")


def write_off(m, path, title):
    with open(path, "w", newline="\n") as f:
        f.write("OFF\n")
        f.write(f"# {title}: generated by assets/generate.py, millimetres\n")
        f.write(f"{len(m.v)} {len(m.t)} 0\n")
        for p in m.v:
            f.write("%.6f %.6f %.6f\n" % p)
        for a, b, c in m.t:
            f.write(f"3 {a} {b} {c}\n")


def face_normal(m, t):
    a, b, c = (m.v[i] for i in t)
    n = cross(sub(b, a), sub(c, a))
    return unit(n) if norm(n) > 0 else (0.0, 0.0, 0.0)


def write_stl_binary(m, path, title):
    with open(path, "wb") as f:
        f.write(f"{title}: generated by assets/generate.py, millimetres".encode()[:80].ljust(80, b" "))
        f.write(struct.pack("<I", len(m.t)))
        for t in m.t:
            f.write(struct.pack("<3f", *face_normal(m, t)))
            for i in t:
                f.write(struct.pack("<3f", *m.v[i]))
            f.write(b"\0\0")


def write_stl_ascii(m, path, title):
    with open(path, "w", newline="\n") as f:
        f.write(f"solid {title}\n")
        for t in m.t:
            f.write("  facet normal %.6f %.6f %.6f\n    outer loop\n" % face_normal(m, t))
            for i in t:
                f.write("      vertex %.6f %.6f %.6f\n" % m.v[i])
            f.write("    endloop\n  endfacet\n")
        f.write(f"endsolid {title}\n")


def write_ply_binary(m, path, title):
    head = ("ply\nformat binary_little_endian 1.0\n"
            f"comment {title}: generated by assets/generate.py, millimetres\n"
            f"element vertex {len(m.v)}\nproperty float x\nproperty float y\nproperty float z\n"
            f"element face {len(m.t)}\nproperty list uchar int vertex_indices\nend_header\n")
    with open(path, "wb") as f:
        f.write(head.encode())
        for p in m.v:
            f.write(struct.pack("<3f", *p))
        for t in m.t:
            f.write(struct.pack("<B3i", 3, *t))


def gltf_document(m, title, buffer_uri=None):
    """glTF 2.0 JSON and the binary buffer (float32 positions, uint32 indices), metres."""
    pos = b"".join(struct.pack("<3f", *(c * 0.001 for c in p)) for p in m.v)
    ind = b"".join(struct.pack("<3I", *t) for t in m.t)
    lo = [min(p[k] for p in m.v) * 0.001 for k in range(3)]
    hi = [max(p[k] for p in m.v) * 0.001 for k in range(3)]
    data = pos + ind
    buf = {"byteLength": len(data)}
    if buffer_uri is not None:
        buf["uri"] = buffer_uri
    doc = {
        "asset": {"version": "2.0", "generator": "TriGrasp assets/generate.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": title}],
        "meshes": [{"name": title, "primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "buffers": [buf],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
            {"buffer": 0, "byteOffset": len(pos), "byteLength": len(ind), "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(m.v), "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5125, "count": 3 * len(m.t), "type": "SCALAR"},
        ],
    }
    return doc, data


def write_gltf_embedded(m, path, title):
    doc, data = gltf_document(m, title)
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    with open(path, "w", newline="\n") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def write_glb(m, path, title):
    doc, data = gltf_document(m, title)
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    data += b"\0" * (-len(data) % 4)
    total = 12 + 8 + len(js) + 8 + len(data)
    with open(path, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, total))
        f.write(struct.pack("<I4s", len(js), b"JSON") + js)
        f.write(struct.pack("<I4s", len(data), b"BIN\0") + data)
