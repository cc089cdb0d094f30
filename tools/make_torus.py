#!/usr/bin/env python3
"""Writes a torus as a Wavefront OBJ (scenes/meshes/torus.obj for scenes/subsurface.xml):
tools/make_torus.py OUT.obj [MAJOR MINOR SEG_U SEG_V]. Axis y, centred at the origin,
outward normals, consistently wound triangles; deterministic."""
import math
import sys

out = sys.argv[1]
R, r = (float(sys.argv[2]), float(sys.argv[3])) if len(sys.argv) > 3 else (1.0, 0.32)
nu, nv = (int(sys.argv[4]), int(sys.argv[5])) if len(sys.argv) > 5 else (48, 20)
with open(out, "w") as f:
    f.write(f"# torus R={R} r={r} {nu}x{nv}, made by tools/make_torus.py\n")
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            x, y, z = (R + r * math.cos(v)) * math.cos(u), r * math.sin(v), (R + r * math.cos(v)) * math.sin(u)
            f.write(f"v {x:.4f} {y:.4f} {z:.4f}\n")
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            f.write(f"vn {math.cos(v) * math.cos(u):.4f} {math.sin(v):.4f} {math.cos(v) * math.sin(u):.4f}\n")
    for i in range(nu):
        for j in range(nv):
            a = i * nv + j + 1
            b = ((i + 1) % nu) * nv + j + 1
            c = ((i + 1) % nu) * nv + (j + 1) % nv + 1
            d = i * nv + (j + 1) % nv + 1
            f.write(f"f {a}//{a} {d}//{d} {c}//{c}\nf {a}//{a} {c}//{c} {b}//{b}\n")
