#pragma once
// Least-squares offset of a quad mesh from the surface it samples (the
// distance energy of Hoppe et al., "Mesh Optimization", 1993): with every
// vertex on the input, a quad spanning a curved region lies inside it by
// the sagitta e²/8R all along its middle, so the two-sided distance is that
// sagitta. Moving each vertex along its normal by the area-weighted least-
// squares solution of the residuals of both ways (input points to their
// nearest quad, quad points to the input) splits it between the vertices
// (outside) and the quads' middles (inside).
//
// Each sweep takes the closest points afresh and moves every vertex by its
// own Gauss-Newton step along its normal (Jacobi), at most a quarter of its
// mean edge. The whole step is undone unless it lowers the two-sided
// distance ssq-quality measures (same samples, fewer of them) and adds no
// flipped face, inverted corner or degenerate quad. Connectivity untouched.
#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::remesh {

struct OffsetResult {
  bool kept = false;
  double hausdorff_before = 0, hausdorff_after = 0;  // two-sided, absolute (after = before when undone)
  double rms_before = 0, rms_after = 0;
};

OffsetResult offset_fit(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps, int threads = 1);

}  // namespace ssq::remesh
