#pragma once
// Globally smooth parameterization (§5.1, Eqs. 6–7) and iterative relaxation
// of the complex (§5.2): solve, swap out-of-range vertices across patch
// boundaries, relocate nodes, until nothing improves; then, while merged
// paths or folds remain, refine the complex once by anti-cancellation at a
// branch point (§5.2.3) and relax again, keeping the best parameterization,
// whose folds are finally untangled (untangle.h).
#include <memory>
#include <vector>

#include "ssq/complex/complex.h"
#include "ssq/mesh/tri_mesh.h"
#include "ssq/param/atlas.h"
#include "ssq/param/chart_locator.h"
#include "ssq/param/param_solver.h"
#include "ssq/param/trace_arcs.h"

namespace ssq::param {

// Parametric distortion of the chart maps, per triangle J = d(s,t)/d(surface):
// d = σ1/σ2 + σ2/σ1 with σ1 ≥ σ2 its singular values (2 for a conformal map);
// a flipped (det J ≤ 0) or degenerate triangle counts as kDistortionCap, and
// d is capped there. The measure is the area-weighted mean of d over all
// triangles; lower is better.
constexpr double kDistortionCap = 100.0;
struct Distortion {
  double mean = 0;     // area-weighted mean of d
  double max = 0;      // largest d
  int flipped = 0;     // triangles with det J ≤ 0 in their chart
};
Distortion measure_distortion(const Atlas& atlas);

// The face charts for point location: each face in the chart of its first
// regular vertex (so that faces follow their vertices' patches after swaps).
FaceCharts face_charts(const Atlas& atlas);
std::vector<SideGluing> side_gluings(const Atlas& atlas);

struct IterationRecord {
  int iteration = 0;
  Distortion distortion;
  int swaps = 0;
  int relocations = 0;      // node moves (by one mesh edge each)
  int refinements = 0;
  int merged_edges = 0;
  double solve_seconds = 0;
  bool reused_symbolic = false;
};

struct RelaxOptions {
  int max_iterations = 30;   // per relaxation of one complex
  bool relocate = true;
  // Refinements by anti-cancellation (§5.2.3) when relaxation converges with
  // merged paths or flipped triangles left; 0 relaxes the input complex only.
  int max_refinements = 8;
  // Untangle the folds of the returned parameterization (untangle.h). The
  // selection (§5.4) ranks complexes by one step as the paper does, without.
  bool untangle = true;
  // Rounds of stretch-minimizing reweighting (stretch.h) of the relaxed
  // charts, each kept while the L2 stretch falls with no more flipped
  // triangles left after untangling; 0: the harmonic charts of the paper.
  int stretch_rounds = 0;
};

struct RelaxResult {
  std::unique_ptr<Atlas> atlas;            // final charts and coordinates
  complex::Complex relaxed;                // nodes moved, arcs re-traced
  std::vector<IterationRecord> iterations;
  Distortion distortion;                   // of the returned parameterization
  Distortion relaxed_distortion;           // of the same before untangling, which refinements are judged by
  int merged_edges = 0;                    // of the re-traced arcs
  int mean_value_vertices = 0;
  int chart_defects = 0;                   // Atlas::chart_defects() of the input complex
  bool converged = false;                  // the returned one's relaxation stopped because nothing improved
  int refinements = 0;                     // anti-cancellations performed
  int unknowns = 0;
  int stretch_rounds = 0;                  // reweighting rounds kept
  double stretch_before = 0;               // L2 stretch of the relaxed harmonic charts (measure_stretch) ...
  double stretch_after = 0;                // ... and of the returned ones, before untangling
};

// \pre mesh closed; complex valid for mesh.
// \throw InputError for an inconsistent complex, NumericalError for a singular system.
RelaxResult relax(const mesh::TriMesh& mesh, const complex::Complex& complex, const RelaxOptions& options = {});

}  // namespace ssq::param
