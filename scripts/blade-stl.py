#!/usr/bin/env python3
"""Writes the ASCII STL of a recoater blade with a rounded lower edge, in the blade's frame of a
`[[wall]] motion = "blade"` (docs/process-model.md): front face at x = 0, lowest line at z = 0,
spanning y from -overhang to width + overhang; coordinates in millimetres.

The section (x-z) is a half circle of radius r under a rectangle 2 r thick and `height` tall;
the prism over it is closed by its two end caps (a welded, manifold surface).

  python3 scripts/blade-stl.py --radius 0.1 --width 0.6 > campaigns/examples/rounded_blade.stl
"""
import argparse
import math


def section(radius, height, segments):
    # Counter-clockwise seen from +y: from the back under the curve to the front, then up.
    points = []
    for k in range(segments + 1):
        angle = math.pi * (1.0 + k / segments)
        points.append((-radius + radius * math.cos(angle), radius + radius * math.sin(angle)))
    points.append((0.0, height))
    points.append((-2.0 * radius, height))
    return points


def triangles(points, y0, y1):
    n = len(points)
    for k in range(n):
        (ax, az), (bx, bz) = points[k], points[(k + 1) % n]
        yield (ax, y0, az), (bx, y0, bz), (bx, y1, bz)
        yield (ax, y0, az), (bx, y1, bz), (ax, y1, az)
    (cx, cz) = points[0]
    for k in range(1, n - 1):
        (ax, az), (bx, bz) = points[k], points[k + 1]
        yield (cx, y0, cz), (bx, y0, bz), (ax, y0, az)
        yield (cx, y1, cz), (ax, y1, az), (bx, y1, bz)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--radius", type=float, default=0.1, help="edge radius, mm")
    parser.add_argument("--height", type=float, default=1.0, help="blade height, mm")
    parser.add_argument("--width", type=float, required=True, help="bed width, mm")
    parser.add_argument("--overhang", type=float, default=0.05, help="beyond each side, mm")
    parser.add_argument("--segments", type=int, default=16, help="facets of the half circle")
    a = parser.parse_args()
    print("solid rounded_blade")
    for tri in triangles(section(a.radius, a.height, a.segments), -a.overhang,
                         a.width + a.overhang):
        print("  facet normal 0 0 0\n    outer loop")
        for x, y, z in tri:
            print(f"      vertex {x:.9g} {y:.9g} {z:.9g}")
        print("    endloop\n  endfacet")
    print("endsolid rounded_blade")


if __name__ == "__main__":
    main()
