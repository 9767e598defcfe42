#!/usr/bin/env python3
"""Generates the example meshes (assets/meshes) and scenes (assets/scenes).

Standard library only. Every object is a closed, outward-wound triangle
mesh resting on the table plane z = 0 with its origin at the bottom centre.
Meshes in OBJ, STL and PLY are written in millimetres (the loader guesses
"mm" from their size, the scene stores unit_scale 0.001); glTF files are in
metres as glTF prescribes (unit_scale 1).

Each scene holds three contacts found by casting rays from outside toward
the vertical (or horizontal) line through the centre of mass, 120 degrees
apart in a plane through the centre of mass; the script checks that an
internal force exists inside all three grasp cones (sf^2 * mu0) before it
writes the scene.

Usage: python3 assets/generate.py   (rewrites assets/meshes and assets/scenes)
"""

import base64
import json
import math
import os
import random
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MESH_DIR = os.path.join(HERE, "meshes")
SCENE_DIR = os.path.join(HERE, "scenes")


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


# ---------------------------------------------------------------- objects (millimetres)

def make_can():
    return revolve([(0.0, 0.0), (35.0, 0.0), (35.0, 120.0), (0.0, 120.0)], 64)


def make_box():
    return box(60.0, 50.0, 100.0)


def make_sphere():
    rings = 25  # odd: the equator through the centre runs mid-band, not along edges
    profile = [(0.0, 0.0)]
    profile += [(40.0 * math.sin(math.pi * i / rings), 40.0 - 40.0 * math.cos(math.pi * i / rings))
                for i in range(1, rings)]
    profile += [(0.0, 80.0)]
    return revolve(profile, 48)


def make_mug():
    outer, inner, height, floor = 40.0, 35.0, 100.0, 6.0
    body = revolve([(0.0, 0.0), (outer, 0.0), (outer, height), (inner, height),
                    (inner, floor), (0.0, floor)], 64)
    # D-shaped handle on +x; both ends are buried in the 5 mm wall.
    cx, cz, rh = outer + 8.0, 55.0, 28.0
    path = [(outer - 2.0, 0.0, cz + rh)]
    path += [(cx + rh * math.cos(a), 0.0, cz + rh * math.sin(a))
             for a in (math.pi / 2 - math.pi * i / 16 for i in range(17))]
    path += [(outer - 2.0, 0.0, cz - rh)]
    body.append(sweep_circle(path, 4.5, 16))
    return body


def make_screwdriver():
    # Profile along the tool axis (z before the turn): blade, shaft, handle.
    profile = [(0.0, 0.0), (2.5, 0.0), (3.0, 6.0), (3.0, 90.0), (9.0, 95.0),
               (14.0, 105.0), (15.0, 150.0), (13.0, 185.0), (9.0, 190.0), (0.0, 190.0)]
    m = revolve(profile, 40)
    # Lay it along +x on the table; the handle (radius 15) touches z = 0.
    m.transform(lambda p: (p[2] - 95.0, p[1], 15.0 - p[0]))
    if m.signed_volume() < 0:
        m.t = [(a, c, b) for a, b, c in m.t]
    return m


def extrude_y(polygon, width):
    """Closed prism of a simple (x, z) polygon, counter-clockwise seen from -y,
    between y = -width/2 and +width/2; caps fanned from the polygon's first
    vertex, which must see every other vertex (star-shaped)."""
    m = Mesh()
    front = [m.vertex((x, -width / 2, z)) for x, z in polygon]
    back = [m.vertex((x, width / 2, z)) for x, z in polygon]
    n = len(polygon)
    for k in range(1, n - 1):
        m.tri(front[0], front[k], front[k + 1])
        m.tri(back[0], back[k + 1], back[k])
    for k in range(n):
        k1 = (k + 1) % n
        m.quad(front[k], back[k], back[k1], front[k1])
    if m.signed_volume() < 0:
        m.t = [(a, c, b) for a, b, c in m.t]
    return m


def make_bracket():
    # L-bracket: a 60 mm foot and a 50 mm upright, 8 mm thick, 40 mm wide (non-convex).
    return extrude_y([(0.0, 0.0), (60.0, 0.0), (60.0, 8.0), (8.0, 8.0), (8.0, 50.0), (0.0, 50.0)], 40.0)


def make_torus():
    return torus(40.0, 12.0, 48, 20)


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


# ---------------------------------------------------------------- contacts

def ray_hit(m, origin, direction):
    """First hit of a ray with the mesh (Moller-Trumbore): (t, point, triangle)."""
    best = None
    for ti, (a, b, c) in enumerate(m.t):
        pa, pb, pc = m.v[a], m.v[b], m.v[c]
        e1, e2 = sub(pb, pa), sub(pc, pa)
        p = cross(direction, e2)
        det = dot(e1, p)
        if abs(det) < 1e-12:
            continue
        s = sub(origin, pa)
        u = dot(s, p) / det
        if u < -1e-9 or u > 1 + 1e-9:
            continue
        q = cross(s, e1)
        v = dot(direction, q) / det
        if v < -1e-9 or u + v > 1 + 1e-9:
            continue
        t = dot(e2, q) / det
        if t > 1e-9 and (best is None or t < best[0]):
            best = (t, add(origin, mul(direction, t)), ti)
    return best


def place_contacts(m, axis, phase_deg, through=None):
    """Three contacts 120 degrees apart around the line through the centre of
    mass (or THROUGH) along AXIS, rays cast from outside toward that line."""
    com = m.center_of_mass()
    line = com if through is None else through
    axis = unit(axis)
    helper = (1.0, 0.0, 0.0) if abs(axis[0]) < 0.9 else (0.0, 1.0, 0.0)
    u = unit(cross(axis, helper))
    w = cross(axis, u)
    if axis == (0.0, 0.0, 1.0):
        u, w = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)
    far = 10.0 * max(max(abs(c) for c in p) for p in m.v)
    contacts = []
    for k in range(3):
        a = math.radians(phase_deg + 120.0 * k)
        d = add(mul(u, math.cos(a)), mul(w, math.sin(a)))
        hit = ray_hit(m, add(line, mul(d, far)), mul(d, -1.0))
        if hit is None:
            sys.exit(f"no surface at {phase_deg + 120 * k} degrees")
        n = face_normal(m, m.t[hit[2]])
        contacts.append((hit[1], mul(n, -1.0)))  # inward
    return com, contacts


def grasp_margin(contacts, mu_g, samples=20000):
    """Best smallest grasp-cone margin over unit internal forces (random search)."""
    r = [c[0] for c in contacts]
    n = [c[1] for c in contacts]
    pairs = ((0, 1), (0, 2), (1, 2))
    rng = random.Random(4)
    best = -math.inf
    for _ in range(samples):
        lam = [rng.uniform(-1, 1) for _ in range(3)]  # internal forces may pull along a pair line
        f = [(0.0, 0.0, 0.0)] * 3
        for (i, j), l in zip(pairs, lam):
            d = mul(sub(r[j], r[i]), l)     # finger i pushes toward j and j toward i
            f[i] = add(f[i], d)
            f[j] = sub(f[j], d)
        size = math.sqrt(sum(dot(x, x) for x in f))
        if size == 0:
            continue
        margin = math.inf
        for fj, nj in zip(f, n):
            fn = dot(fj, nj)
            ft = norm(sub(fj, mul(nj, fn)))
            margin = min(margin, (mu_g * fn - ft) / size)
        best = max(best, margin)
    return best


# ---------------------------------------------------------------- scenes

def rounded(v, digits=6):
    return [round(c, digits) + 0.0 for c in v]  # + 0.0 turns -0.0 into 0.0


def write_scene(name, mesh_file, unit_scale, m, contacts, com, mass=None, density=None,
                mu0=0.8, sf=0.9, boxes=()):
    mu_g = sf * sf * mu0
    margin = grasp_margin(contacts, mu_g)
    if margin <= 0:
        sys.exit(f"{name}: no internal force inside all three grasp cones (margin {margin:.3f})")
    s = 0.001  # contacts from the millimetre mesh to metres
    size = max(max(p[k] for p in m.v) - min(p[k] for p in m.v) for k in range(3)) * s
    obj = {"mesh": "../meshes/" + mesh_file, "unit_scale": unit_scale,
           "pose": {"position": [0.0, 0.0, 0.0], "rotation_axis_angle": [0.0, 0.0, 1.0, 0.0]}}
    if mass is not None:
        obj["mass_kg"] = mass
    if density is not None:
        obj["density_kg_m3"] = density
    scene = {
        "format": "trigrasp.scene/1",
        "object": obj,
        "contacts": [{"position": rounded(mul(p, s)), "normal": rounded(nv)} for p, nv in contacts],
        "friction": {"mu0": mu0, "safety_factor": sf},
        "fingers": [{"capsule_radius": 0.008, "capsule_length": 0.08, "max_force": 20.0} for _ in range(3)],
        "external_wrench": [0.0] * 6,
        "environment": {"table": True, "table_height": 0.0, "gravity": [0.0, 0.0, -9.81],
                        "boxes": list(boxes)},
        "camera": {"target": rounded(mul(com, s)), "distance": round(4.0 * size, 3),
                   "yaw_deg": 30.0, "pitch_deg": 25.0},
    }
    with open(os.path.join(SCENE_DIR, name + ".trigrasp.json"), "w", newline="\n") as f:
        json.dump(scene, f, indent=2)
        f.write("\n")
    print(f"{name:12s} {len(m.t):6d} triangles, grasp-cone margin {margin:.3f}")


def main():
    os.makedirs(MESH_DIR, exist_ok=True)
    os.makedirs(SCENE_DIR, exist_ok=True)
    up = (0.0, 0.0, 1.0)
    objects = [
        # name, mesh, file, writer, unit scale, grasp axis, phase, mass / density
        ("default", make_can(), "can.obj", write_obj, 0.001, up, 180.0 / 64, {"mass": 0.4}),
        ("box", make_box(), "box.stl", write_stl_ascii, 0.001, up, 0.0, {"density": 600.0}),
        ("sphere", make_sphere(), "sphere.ply", write_ply_binary, 0.001, up, 180.0 / 48, {"mass": 0.25}),
        ("mug", make_mug(), "mug.gltf", write_gltf_embedded, 1.0, up, 60.0 + 180.0 / 64, {"mass": 0.3}),
        ("screwdriver", make_screwdriver(), "screwdriver.glb", write_glb, 1.0, up, 180.0 / 40, {"mass": 0.12}),
        ("torus", make_torus(), "torus.stl", write_stl_binary, 0.001, up, 180.0 / 48, {"mass": 0.2}),
        # Squeezed through the upright, above the foot so the fingers clear it.
        ("bracket", make_bracket(), "bracket.off", write_off, 0.001, up, 0.0, {"density": 2700.0}),
    ]
    through = {"bracket": (10.0 / math.sqrt(3.0), 0.0, 30.0)}  # grasp line off the centre of mass (which lies outside the material)
    for name, m, fname, writer, scale, axis, phase, massinfo in objects:
        m.check_closed(name)
        floor = min(p[2] for p in m.v)
        m.transform(lambda p, floor=floor: (p[0], p[1], p[2] - floor))  # rest on the table
        writer(m, os.path.join(MESH_DIR, fname), name)
        com, contacts = place_contacts(m, axis, phase, through.get(name))
        write_scene(name, fname, scale, m, contacts, com, **massinfo)
    return 0


if __name__ == "__main__":
    sys.exit(main())
