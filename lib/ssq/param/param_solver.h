#pragma once
// The linear system of Eqs. 6–7 (§5.1): every regular vertex is the weighted
// average of its neighbours, each brought into its chart by the transition
// between their charts; node vertices are fixed at their patch corners.
#include <vector>

#include "ssq/mesh/tri_mesh.h"
#include "ssq/param/atlas.h"

namespace ssq::param {

// Edge weights of Eq. 6, normalised per vertex to sum to 1. Cotangent weights
// (Eq. 2) where they are all positive; a vertex with a non-positive cotangent
// weight (obtuse or sliver triangles, which can fold the map) uses mean-value
// weights (Floater 2003), which are always positive, for its whole row.
struct EdgeWeights {
  std::vector<double> weight;       // per half-edge h = i→j: w̄_ij
  int mean_value_vertices = 0;      // rows that fell back to mean-value weights
};
EdgeWeights harmonic_weights(const mesh::TriMesh& mesh);

// Solves Eq. 7 for the coordinates of every regular vertex in its own chart
// with UMFPACK (the system is not symmetric), as an n×n complex system in
// z = s + it (the transitions' rotations are powers of i). Node vertices keep decoupled
// identity rows, so the sparsity pattern is the mesh's for every complex on
// it: the symbolic analysis (a fill-reducing ordering) is done once and
// reused by every later solve on the same mesh, by any solver of the process.
class ParamSolver {
 public:
  // \throw NumericalError when the matrix is singular.
  void solve(Atlas& atlas, const EdgeWeights& weights);
  // Whether the last solve reused the symbolic analysis of an earlier one.
  bool last_reused_pattern() const { return reused_; }
  double last_seconds() const { return seconds_; }

 private:
  bool reused_ = false;
  double seconds_ = 0;
};

}  // namespace ssq::param
