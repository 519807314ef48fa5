#!/usr/bin/env python3
"""Writes a mesh with zero-area triangles: a face's first side split at a new vertex.

usage: split_side.py IN.obj OUT.obj cap|needle [FACE]

FACE (0-based, default 0) is the face whose side (a, b) is split.
cap: the new vertex at the side's midpoint, splitting that face only;
the zero-area triangle (a, b, m) closes the slit against the face beyond.
needle: the new vertex at the side's first corner a, splitting both faces:
(a, m, c) and (m, a, d) have two corners at one point.
"""
import sys

vertices, faces = [], []
for line in open(sys.argv[1]):
    t = line.split()
    if t and t[0] == "v":
        vertices.append([float(x) for x in t[1:4]])
    elif t and t[0] == "f":
        faces.append([int(x.split("/")[0]) - 1 for x in t[1:4]])
face = int(sys.argv[4]) if len(sys.argv) > 4 else 0
a, b, c = faces[face]
beyond = next(i for i, f in enumerate(faces) if any(f[k] == b and f[(k + 1) % 3] == a for k in range(3)))
d = next(v for v in faces[beyond] if v not in (a, b))
m = len(vertices)
if sys.argv[3] == "cap":
    vertices.append([(p + q) / 2 for p, q in zip(vertices[a], vertices[b])])
    faces[face] = [a, m, c]
    faces += [[m, b, c], [a, b, m]]
else:
    vertices.append(list(vertices[a]))
    faces[face] = [a, m, c]
    faces[beyond] = [b, m, d]
    faces += [[m, b, c], [m, a, d]]
with open(sys.argv[2], "w") as out:
    for v in vertices:
        out.write("v %.17g %.17g %.17g\n" % tuple(v))
    for f in faces:
        out.write("f %d %d %d\n" % tuple(x + 1 for x in f))
