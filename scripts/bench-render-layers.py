#!/usr/bin/env python3
"""Synthetic complex and parameterization layers for benchmarking ssq-render.

Usage: bench-render-layers.py MESH.obj FINGERPRINT NODES COMPLEX.json PARAM.json

Stands in for ssq-msc / ssq-relax output of realistic size on any mesh: NODES
nodes spread by farthest-point sampling in graph distance, one patch per node
(its graph Voronoi cell), one arc along mesh edges between every two adjacent
cells, and per-patch chart coordinates from the patch's bounding box. The
documents follow schemas/ssq-complex.v1 and the (s, t) layout ssq-render reads.
"""
import json
import sys
from collections import deque


def read_obj(path):
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            if line.startswith('v '):
                vertices.append(tuple(float(x) for x in line.split()[1:4]))
            elif line.startswith('f '):
                faces.append([int(tok.split('/')[0]) - 1 for tok in line.split()[1:]])
    return vertices, faces


def bfs(neighbours, sources):
    """Multi-source BFS: (distance, owner, parent) per vertex."""
    n = len(neighbours)
    distance, owner, parent = [-1] * n, [-1] * n, [-1] * n
    queue = deque()
    for i, s in enumerate(sources):
        distance[s], owner[s] = 0, i
        queue.append(s)
    while queue:
        v = queue.popleft()
        for w in neighbours[v]:
            if distance[w] < 0:
                distance[w], owner[w], parent[w] = distance[v] + 1, owner[v], v
                queue.append(w)
    return distance, owner, parent


def main():
    mesh_path, fingerprint, count, complex_path, param_path = sys.argv[1:6]
    vertices, faces = read_obj(mesh_path)
    n = len(vertices)
    neighbours = [set() for _ in range(n)]
    for face in faces:
        for k in range(len(face)):
            a, b = face[k], face[(k + 1) % len(face)]
            neighbours[a].add(b)
            neighbours[b].add(a)
    neighbours = [sorted(s) for s in neighbours]

    nodes = [0]
    distance, _, _ = bfs(neighbours, nodes)
    for _ in range(int(count) - 1):
        nodes.append(max(range(n), key=lambda v: distance[v]))
        d, _, _ = bfs(neighbours, [nodes[-1]])
        distance = [min(a, b) for a, b in zip(distance, d)]
    _, owner, parent = bfs(neighbours, nodes)

    def path_to_node(v):
        path = [v]
        while parent[path[-1]] >= 0:
            path.append(parent[path[-1]])
        return path

    crossing = {}
    for v in range(n):
        for w in neighbours[v]:
            a, b = owner[v], owner[w]
            if a < b and (a, b) not in crossing:
                crossing[(a, b)] = (v, w)
    arcs = []
    for (a, b), (v, w) in sorted(crossing.items()):
        arcs.append({"nodes": [a, b], "path": path_to_node(v)[::-1] + path_to_node(w)})

    types = ["min", "saddle", "max"]
    vertex_patch = [owner[v] for v in range(n)]
    for s in nodes:
        vertex_patch[s] = -1
    complex_doc = {
        "format": "ssq-complex", "version": 1,
        "generator": {"tool": "bench-render-layers.py", "parameters": {"nodes": int(count)}},
        "mesh_fingerprint": fingerprint, "mesh_vertices": n, "kind": "primal",
        "nodes": [{"vertex": s, "type": types[i % 3], "multiplicity": 1} for i, s in enumerate(nodes)],
        "arcs": arcs, "patches": [], "vertex_patch": vertex_patch,
    }
    with open(complex_path, 'w') as f:
        json.dump(complex_doc, f, separators=(',', ':'))

    # Chart coordinates: each patch's two widest bounding-box axes, scaled to [0, 1].
    lo = [[float('inf')] * 3 for _ in nodes]
    hi = [[float('-inf')] * 3 for _ in nodes]
    for v in range(n):
        p = owner[v]
        for c in range(3):
            lo[p][c] = min(lo[p][c], vertices[v][c])
            hi[p][c] = max(hi[p][c], vertices[v][c])
    uv = []
    for v in range(n):
        p = vertex_patch[v]
        if p < 0:
            uv.append(None)
            continue
        axes = sorted(range(3), key=lambda c: hi[p][c] - lo[p][c], reverse=True)[:2]
        uv.append([(vertices[v][c] - lo[p][c]) / max(hi[p][c] - lo[p][c], 1e-12) for c in axes])
    param_doc = {"format": "ssq-param", "version": 1, "mesh_fingerprint": fingerprint,
                 "vertex_patch": vertex_patch, "uv": uv}
    with open(param_path, 'w') as f:
        json.dump(param_doc, f, separators=(',', ':'))


if __name__ == '__main__':
    main()
