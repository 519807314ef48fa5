#pragma once
// Meshes with known answers, for tests, benchmarks and ssq-generate.
#include "ssq/mesh/tri_mesh.h"

namespace ssq::mesh {

// Unit icosphere: an icosahedron subdivided `subdivisions` times, projected to
// the sphere (10·4^s + 2 vertices; s = 5 gives 10242).
TriMesh make_icosphere(int subdivisions, double radius = 1.0);

// Torus of revolution sampled on an n_major × n_minor grid (vertices = product),
// each grid quad split along the same diagonal.
TriMesh make_torus(int n_major, int n_minor, double major_radius = 1.0, double minor_radius = 0.35);

// Flat n × n vertex grid on [0, 1]² in the z = 0 plane (has a boundary).
TriMesh make_grid(int n);

// A closed surface of the given genus ≥ 0: the boundary of a slab with `genus`
// square holes, sampled `resolution` vertices per unit cell, then smoothed so
// that it is round. Deterministic.
TriMesh make_genus_surface(int genus, int resolution = 6);

}  // namespace ssq::mesh
