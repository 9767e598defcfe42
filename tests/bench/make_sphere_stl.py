#!/usr/bin/env python3
"""Writes a binary STL UV sphere of radius 40 mm with about N triangles.

Usage: make_sphere_stl.py N OUT.stl
Used by the frame benchmark (trigrasp --bench-frames) for a large mesh.
"""
import math
import struct
import sys


def main():
    n, out = int(sys.argv[1]), sys.argv[2]
    # slices * (2 * stacks - 2) triangles with slices = 2 * stacks.
    stacks = max(4, int(round(math.sqrt(n / 4.0))))
    slices = 2 * stacks
    r = 40.0

    def point(i, j):
        # The seam and the poles repeat exactly, so that the loader welds
        # them and the sphere is closed (watertight), as a real scan would be.
        if i == 0 or i == stacks:
            return (0.0, 0.0, r if i == 0 else -r)
        phi, th = math.pi * i / stacks, 2 * math.pi * (j % slices) / slices
        return (r * math.sin(phi) * math.cos(th), r * math.sin(phi) * math.sin(th), r * math.cos(phi))

    tris = []
    for i in range(stacks):
        for j in range(slices):
            a, b = point(i, j), point(i + 1, j)
            c, d = point(i + 1, j + 1), point(i, j + 1)
            if i > 0:
                tris.append((a, b, d))
            if i < stacks - 1:
                tris.append((b, c, d))
    with open(out, "wb") as f:
        f.write(b"trigrasp benchmark sphere".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", 0.0, 0.0, 0.0))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")
    print(len(tris))


if __name__ == "__main__":
    main()
