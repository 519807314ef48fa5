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
// mean edge. Then, up to 4 rounds, the vertices whose quads came further
// from the input (a feature, which the sagitta does not describe) or got a
// flipped face, inverted corner or degenerate side are put back; the whole
// step is undone unless the two-sided distance ssq-quality measures (the same
// samples) is no larger and the RMS distance smaller, with no new defect.
// Deterministic, whatever `threads`. Connectivity untouched.
#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::remesh {

struct OffsetResult {
  bool kept = false;  // false: nothing moved
  double hausdorff_before = 0, hausdorff_after = 0;  // two-sided, absolute (after = before when undone)
  double rms_before = 0, rms_after = 0;
};

// \pre quads: faces of 4 vertices lying on (or near) `surface`, as
// smooth_on_surface.h leaves them.
OffsetResult offset_fit(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps, int threads = 1);

}  // namespace ssq::remesh
