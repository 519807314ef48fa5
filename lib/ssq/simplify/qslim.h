#pragma once
// Quadric-error edge collapse (Garland & Heckbert 1997, "QSlim") to a target
// vertex count, keeping the topological type: the coarse mesh of the
// multiresolution spectral analysis of §3.2.
#include <vector>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::simplify {

struct SimplifyOptions {
  int target_vertices = 1000;
  // A collapse is refused when it turns a surrounding face's normal by more
  // than this angle (degrees): no fold-overs.
  double max_normal_change_degrees = 60.0;
};

struct SimplifyResult {
  mesh::TriMesh mesh;
  // For each input vertex, the output vertex it was merged into; lets a caller
  // carry per-vertex quantities (e.g. lumped mass) to the coarse mesh.
  std::vector<int> fine_to_coarse;
  int collapses = 0;
  double max_quadric_error = 0;  // largest quadric cost of an accepted collapse
  bool reached_target = true;    // false when no valid collapse remained first
};

// Collapses edges in order of quadric error (area-weighted face-plane
// quadrics; optimal position when the 3×3 system is well conditioned, else the
// best of the two ends and the midpoint). A collapse is taken only when it
// satisfies the link condition (so manifoldness, genus and the number of
// components are kept), turns no neighbouring face by more than the limit and
// creates no degenerate face. Deterministic: ties are broken by vertex index.
// \pre mesh is closed and manifold (prepare_mesh).
SimplifyResult simplify_qslim(const mesh::TriMesh& mesh, const SimplifyOptions& options);

// Per-vertex lumped masses of the coarse mesh: each coarse vertex carries the
// sum of the masses of the fine vertices merged into it (total mass kept).
std::vector<double> transfer_mass(const std::vector<double>& fine_mass, const std::vector<int>& fine_to_coarse,
                                  int coarse_vertices);

}  // namespace ssq::simplify
