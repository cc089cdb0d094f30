#!/usr/bin/env python3
"""Writes a torus as a Mitsuba .serialized mesh (format version 4, single precision,
with normals and uvs): test material for haze's serialized reader, made here.

Usage: tools/write-serialized.py OUT [R r segments rings]
"""
import math
import struct
import sys
import zlib


def torus(R, r, nu, nv):
    pos, nrm, uv, idx = [], [], [], []
    for i in range(nu + 1):
        u = 2 * math.pi * i / nu
        for j in range(nv + 1):
            v = 2 * math.pi * j / nv
            n = (math.cos(u) * math.cos(v), math.sin(v), math.sin(u) * math.cos(v))
            c = (R * math.cos(u), 0.0, R * math.sin(u))
            pos.append(tuple(c[k] + r * n[k] for k in range(3)))
            nrm.append(n)
            uv.append((i / nu, j / nv))
    for i in range(nu):
        for j in range(nv):
            a, b = i * (nv + 1) + j, (i + 1) * (nv + 1) + j
            idx += [(a, a + 1, b), (b, a + 1, b + 1)]
    return pos, nrm, uv, idx


def main():
    out = sys.argv[1]
    R, r, nu, nv = 0.8, 0.3, 96, 48
    if len(sys.argv) > 2:
        R, r, nu, nv = float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
    pos, nrm, uv, idx = torus(R, r, nu, nv)
    flags = 0x0001 | 0x0002 | 0x1000  # vertex normals, texture coordinates, single precision
    body = struct.pack("<I", flags) + b"torus\0" + struct.pack("<QQ", len(pos), len(idx))
    body += b"".join(struct.pack("<3f", *p) for p in pos)
    body += b"".join(struct.pack("<3f", *n) for n in nrm)
    body += b"".join(struct.pack("<2f", *t) for t in uv)
    body += b"".join(struct.pack("<3I", *t) for t in idx)
    data = struct.pack("<HH", 0x041C, 4) + zlib.compress(body, 9)
    data += struct.pack("<QI", 0, 1)  # the offset dictionary: mesh 0 at 0; one mesh
    with open(out, "wb") as f:
        f.write(data)


if __name__ == "__main__":
    main()
