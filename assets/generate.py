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

import json
import math
import os
import random
import sys

from meshgen import (
    sub,
    add,
    mul,
    dot,
    cross,
    norm,
    unit,
    Mesh,
    revolve,
    box,
    torus,
    sweep_circle,
    write_obj,
    write_off,
    face_normal,
    write_stl_binary,
    write_stl_ascii,
    write_ply_binary,
    write_gltf_embedded,
    write_glb,
)

HERE = os.path.dirname(os.path.abspath(__file__))
MESH_DIR = os.path.join(HERE, "meshes")
SCENE_DIR = os.path.join(HERE, "scenes")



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
