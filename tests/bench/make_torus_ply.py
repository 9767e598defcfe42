#!/usr/bin/env python3
"""Writes a binary PLY torus (major radius 40 mm, tube radius 12 mm, resting
on z = 0) with about N triangles, closed and outward-wound.

Usage: make_torus_ply.py N OUT.ply
Used by the frame benchmark (trigrasp --bench-frames, docs/cli.md):
  python3 tests/bench/make_torus_ply.py 100000 torus100k.ply
  python3 tests/bench/make_torus_ply.py 1000000 torus1m.ply
"""
import math
import struct
import sys


def main():
    n, out = int(sys.argv[1]), sys.argv[2]
    # nu * nv quads, two triangles each; the tube 3.33 times as finely
    # divided around as the ring is around the hole (its circumference ratio).
    nv = max(3, int(round(math.sqrt(n / 2.0 / 3.33))))
    nu = max(3, int(round(n / 2.0 / nv)))
    major, minor = 40.0, 12.0
    verts = []
    for i in range(nu):
        a = 2 * math.pi * i / nu
        for j in range(nv):
            b = 2 * math.pi * (j + 0.5) / nv
            r = major + minor * math.cos(b)
            verts.append((r * math.cos(a), r * math.sin(a), minor + minor * math.sin(b)))
    faces = []
    for i in range(nu):
        for j in range(nv):
            i1, j1 = (i + 1) % nu, (j + 1) % nv
            p, q, r_, s = i * nv + j, i1 * nv + j, i1 * nv + j1, i * nv + j1
            faces.append((p, q, r_))
            faces.append((p, r_, s))
    with open(out, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\ncomment torus for the frame benchmark\n"
                 "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
                 "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
                 % (len(verts), len(faces))).encode("ascii"))
        for v in verts:
            f.write(struct.pack("<3f", *v))
        for t in faces:
            f.write(struct.pack("<B3i", 3, *t))
    print("%s: %d triangles" % (out, len(faces)))


if __name__ == "__main__":
    main()
