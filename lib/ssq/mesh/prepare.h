#pragma once
// From a file's polygons to a checked TriMesh, with one precise message per
// problem ("bunny.obj: non-manifold edge (12, 40) is shared by 3 faces").
#include <string>

#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::mesh {

struct PreparePolicy {
  bool allow_boundary = false;    // refuse meshes with boundary edges unless set
  bool allow_components = false;  // refuse several connected components unless set
  bool triangulate_polygons = true;  // fan-triangulate n-gons (with a warning) instead of refusing
  // Refuse larger meshes up front, before any stage allocates per-vertex
  // matrices: a batch job fails in a second instead of exhausting memory.
  long long max_vertices = 20'000'000;
  // A surface that is open but closed once vertices at exactly one position
  // are welded (an unwelded export) is welded, with a warning.
  bool weld_if_open = true;
};

// Checks, in order: the vertex limit, non-finite coordinates, out-of-range
// indices, faces with fewer than 3 or repeated vertices; then removes
// zero-area triangles (twice the area below 1e-12 times the squared longest
// edge) by edge flips and collapses of coincident corners where that keeps the
// surface and the mesh manifold (remove_zero_area.h; refused where it cannot),
// drops unreferenced vertices and builds the adjacency (non-manifold edges and
// vertices, inconsistent orientation). Faces that are not manifold so are
// read again with duplicate faces dropped (manifold_repair.h), and a surface
// still refused, or open, is tried welded (weld_if_open); each repair warns.
// Last, the policy on boundary and components.
// \throw InputError "<source>: <problem>" on the first violation.
TriMesh prepare_mesh(const PolygonSoup& soup, const std::string& source, const PreparePolicy& policy = {});

}  // namespace ssq::mesh
