#pragma once
// Delaunay edge flips where the surface is flat.
//
// Bisection (split_long_edges.h) shortens slivers but keeps their small
// angles: a needle cut in two is two needles. Within a flat region, though,
// an edge between two coplanar triangles can be flipped without moving the
// surface, and Lawson's flips (flip every edge whose opposite angles sum to
// more than π until none is left) give that region its Delaunay
// triangulation, which maximises the smallest angle. A CAD tessellation is
// flat across each of its original facets, so after bisection the flips
// turn every facet's needles into well-shaped triangles.
#include "ssq/mesh/tri_mesh.h"

namespace ssq::mesh {

struct FlipResult {
  TriMesh mesh;
  int flips = 0;
};

// Flips edges whose two triangles' normals differ by at most
// `max_dihedral_degrees` (the surface moves by at most about that angle in
// radians times the edge length: 0.01° keeps it within 2·10⁻⁴ of an edge)
// and whose opposite angles sum to more than π, and whose flipped edge is
// not an edge already, until none is left. Vertices are unchanged;
// deterministic.
FlipResult flip_flat_edges_to_delaunay(const TriMesh& mesh, double max_dihedral_degrees = 0.01);

}  // namespace ssq::mesh
