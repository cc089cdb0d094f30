#!/usr/bin/python3
"""The hard-edged spotlight of the Tungsten comparison (docs/results.md, stops 29 and 32):
scenes/spotlight-fog.xml with its spot light replaced by a point light of the same
intensity inside a black diffuse spherical shell of radius 0.05, open over a cap of the
spot's cutoff angle (28 degrees) about its axis, so that (1 - cos 28)/2 = 5.85 % of the
light leaves. Tungsten has no spot light; this scene both renderers can render alike.

    /usr/bin/python3 bench/hard-spot.py OUTDIR    (writes OUTDIR/spot-hard-housing.xml
                                                   and OUTDIR/shell.obj)
"""
import math
import os
import re
import sys

CENTRE, TARGET = (-0.6, 5.6, -0.4), (0.2, 0.0, 0.2)
RADIUS, CUTOFF, RINGS, SEGMENTS = 0.05, math.radians(28), 96, 192


def normalised(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def shell_obj():
    axis = normalised([t - c for t, c in zip(TARGET, CENTRE)])
    u = normalised(cross(axis, (1, 0, 0) if abs(axis[0]) < 0.9 else (0, 1, 0)))
    v = cross(axis, u)
    lines = []
    for i in range(RINGS + 1):  # from the cap's rim to the far pole
        theta = CUTOFF + (math.pi - CUTOFF) * i / RINGS
        for j in range(SEGMENTS):
            phi = 2 * math.pi * j / SEGMENTS
            d = [math.cos(theta) * a + math.sin(theta) * (math.cos(phi) * b + math.sin(phi) * c)
                 for a, b, c in zip(axis, u, v)]
            lines.append("v %.7f %.7f %.7f" % tuple(c + RADIUS * x for c, x in zip(CENTRE, d)))
    for i in range(RINGS):
        for j in range(SEGMENTS):
            p, q = i * SEGMENTS + j + 1, i * SEGMENTS + (j + 1) % SEGMENTS + 1
            lines.append(f"f {p} {q} {q + SEGMENTS}")
            lines.append(f"f {p} {q + SEGMENTS} {p + SEGMENTS}")
    return "\n".join(lines) + "\n"


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    here = os.path.dirname(os.path.abspath(__file__))
    scene = open(os.path.join(here, "..", "scenes", "spotlight-fog.xml")).read()
    housing = (
        '<emitter type="point">\n'
        '    <point name="position" x="%g" y="%g" z="%g"/>\n'
        '    <rgb name="intensity" value="180, 160, 120"/>\n  </emitter>\n'
        '  <bsdf type="diffuse" id="black"><rgb name="reflectance" value="0, 0, 0"/></bsdf>\n'
        '  <shape type="obj"><string name="filename" value="shell.obj"/><ref id="black"/></shape>'
        % CENTRE)
    scene, n = re.subn(r'<emitter type="spot">.*?</emitter>', housing, scene, flags=re.S)
    if n != 1:
        sys.exit("hard-spot.py: scenes/spotlight-fog.xml has no spot light to replace")
    with open(os.path.join(out, "spot-hard-housing.xml"), "w") as f:
        f.write(scene)
    with open(os.path.join(out, "shell.obj"), "w") as f:
        f.write(shell_obj())


if __name__ == "__main__":
    main()
