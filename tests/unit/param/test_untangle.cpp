#include <catch2/catch.hpp>

#include "morse/morse_fixtures.h"
#include "param/grid_complex.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/mesh/generate.h"
#include "ssq/param/atlas.h"
#include "ssq/param/param_solver.h"
#include "ssq/param/relax.h"
#include "ssq/param/untangle.h"

using namespace ssq;

TEST_CASE("untangling mends a folded vertex and moves nothing else", "[param]") {
  const auto mesh = mesh::make_torus(40, 40);
  param::RelaxResult relaxed = param::relax(mesh, test::torus_grid_complex(mesh, 40, 10));
  param::Atlas& atlas = *relaxed.atlas;
  REQUIRE(param::measure_distortion(atlas).flipped == 0);
  // Fold a vertex deep inside its patch over a neighbour of the same chart.
  int v = -1, w = -1;
  for (int x = 0; x < mesh.num_vertices() && v < 0; ++x) {
    if (atlas.is_node_vertex(x) || !param::in_unit_square(atlas.uv(x), -0.3)) continue;
    for (int y : mesh.one_ring(x))
      if (atlas.vertex_patch(y) == atlas.vertex_patch(x) && atlas.transition(mesh.halfedge(x, y)).is_identity()) {
        v = x, w = y;
        break;
      }
  }
  REQUIRE(v >= 0);
  std::vector<Eigen::Vector2d> before;
  for (int x = 0; x < mesh.num_vertices(); ++x) before.push_back(atlas.uv(x));
  atlas.set_uv(v, 2.5 * atlas.uv(w) - 1.5 * atlas.uv(v));
  const int folded = param::measure_distortion(atlas).flipped;
  REQUIRE(folded > 0);

  const param::UntangleResult result = param::untangle_charts(atlas);
  CHECK(result.flipped_before == folded);
  CHECK(result.flipped_after == 0);
  CHECK(param::measure_distortion(atlas).flipped == 0);
  for (int x = 0; x < mesh.num_vertices(); ++x)
    if (x != v) CHECK(atlas.uv(x) == before[x]);
  // Back inside the ring of its neighbours, near where the solve had put it.
  CHECK((atlas.uv(v) - before[v]).norm() < (before[w] - before[v]).norm());
}

TEST_CASE("untangling leaves a bijective parameterization as it is and mends a raw solve's folds", "[param]") {
  const auto mesh = mesh::make_torus(40, 40);
  const auto complex = test::torus_grid_complex(mesh, 40, 10);
  param::RelaxResult relaxed = param::relax(mesh, complex);
  const param::UntangleResult none = param::untangle_charts(*relaxed.atlas);
  CHECK(none.flipped_before == 0);
  CHECK(none.moves == 0);
  CHECK(none.sweeps == 0);
  // One solve, before the swaps of §5.2.1 put vertices in the charts where they are in range.
  param::Atlas atlas(mesh, complex, "test", false);
  param::ParamSolver solver;
  solver.solve(atlas, param::harmonic_weights(mesh));
  const param::UntangleResult mended = param::untangle_charts(atlas);
  CHECK(mended.flipped_before > 0);
  CHECK(mended.flipped_after < mended.flipped_before);
  CHECK(param::measure_distortion(atlas).flipped == mended.flipped_after);
}

TEST_CASE("relax untangles its result unless told not to, and reports what the relaxation reached", "[param]") {
  // Relaxation alone leaves folds on this complex of a genus-2 surface.
  const auto mesh = mesh::make_genus_surface(2, 10);
  const auto vectors = test::low_eigenvectors(mesh, 24);
  const auto primal = morse::morse_smale_complex(mesh, test::column(vectors, 17));
  param::RelaxOptions options;
  options.max_refinements = 0;
  options.untangle = false;
  const auto raw = param::relax(mesh, primal, options);
  options.untangle = true;
  const auto untangled = param::relax(mesh, primal, options);
  CHECK(raw.distortion.flipped == raw.relaxed_distortion.flipped);
  CHECK(untangled.relaxed_distortion.flipped == raw.distortion.flipped);  // the same relaxation
  REQUIRE(raw.distortion.flipped > 0);
  CHECK(untangled.distortion.flipped < raw.distortion.flipped);
  // Only vertices of folds move: the other coordinates are the relaxation's.
  int moved = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) moved += untangled.atlas->uv(v) != raw.atlas->uv(v);
  CHECK(moved > 0);
  CHECK(moved <= 3 * raw.distortion.flipped * 20);
}
