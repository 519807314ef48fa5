#pragma once
// Mesh generation (§5.3): a regular N×N grid of quadrilaterals in every
// patch's chart, mapped back onto the surface by barycentric interpolation.
//
// Validity comes from the construction, not from the parameterization: every
// patch has the same N×N grid, the N−1 samples of an arc are computed once
// (in the chart of the patch on its left) and shared by both patches along
// it, and each node is one vertex. So the output is watertight, edge-manifold
// and oriented like the input (charts are right-handed with the outward
// normal), with the genus and components of the complex's surface, and only
// nodes can be extraordinary (valence = number of patch corners at the node).
// Element quality is what the parameterization decides (smooth_on_surface.h
// then repairs inverted corners and fairs the angles without changing
// connectivity or moving the quads further from the input).
#include <vector>

#include "ssq/complex/complex.h"
#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/tri_mesh.h"
#include "ssq/param/chart_locator.h"

namespace ssq::remesh {

struct RemeshInput {
  const complex::Complex* complex = nullptr;        // nodes, arcs, patches (combinatorics)
  const param::FaceCharts* charts = nullptr;        // every face in a patch chart
  std::vector<param::SideGluing> sides;              // 4 per patch
  std::vector<char> side_forward;                    // 4 per patch: side runs along its arc
};

struct RemeshResult {
  mesh::PolygonSoup quads;      // counter-clockwise w.r.t. the outward normal
  std::vector<int> face_patch;  // patch of each quad
  int samples = 0;              // grid points located in a chart
  int uncovered_samples = 0;    // of those, found no triangle (snapped to the nearest one)
};

// \pre density ≥ 1; input consistent with mesh (as read by param::read_param).
// \throw UsageError for density < 1, InputError when a patch has no triangle in its chart.
RemeshResult remesh(const mesh::TriMesh& mesh, const RemeshInput& input, int density);

// N for a target face count: round(sqrt(F / #patches)), at least 1.
int density_for_faces(long target_faces, int num_patches);

}  // namespace ssq::remesh
