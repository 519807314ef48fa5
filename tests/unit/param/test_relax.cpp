#include <catch2/catch.hpp>

#include <tuple>

#include "morse/morse_fixtures.h"
#include "param/grid_complex.h"
#include "ssq/complex/quasi_dual.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/mesh/generate.h"
#include "ssq/param/atlas.h"
#include "ssq/param/param_solver.h"
#include "ssq/param/relax.h"
#include "ssq/param/transition.h"

using namespace ssq;

TEST_CASE("transitions compose, invert and glue squares as in Eq. 5", "[param]") {
  // α's side 1 (s = 1) glued to β's side 3 (s = 0): β lies to the right, φ_βα adds 1 to s.
  const param::Transition T = param::side_transition(1, 3);
  CHECK(T.rotation == 0);
  CHECK((T.apply({0.25, 0.5}) - Eigen::Vector2d(1.25, 0.5)).norm() < 1e-12);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const param::Transition S = param::side_transition(a, b);
      // β's side b runs backwards onto α's side a.
      CHECK((S.apply(param::square_corner(b + 1)) - param::square_corner(a)).norm() < 1e-12);
      CHECK((S.apply(param::square_corner(b)) - param::square_corner(a + 1)).norm() < 1e-12);
      // β's square lies outside α's: its centre maps outside the unit square.
      CHECK_FALSE(param::in_unit_square(S.apply({0.5, 0.5})));
      CHECK((S * S.inverse()).is_identity());
    }
}

TEST_CASE("the solve satisfies Eq. 7 in every chart, across rotated transitions too", "[param]") {
  // Solved as complex numbers z = s + it; checked here in the real 2×2 form
  // of Eq. 7: each regular vertex is the weighted mean of its neighbours,
  // each brought into its chart by the transition (or, for a node, its corner).
  const auto mesh = mesh::make_icosphere(3);
  const auto vectors = test::low_eigenvectors(mesh, 12);
  const auto primal = morse::morse_smale_complex(mesh, test::column(vectors, 9));
  for (const auto& c : {primal, complex::quasi_dual_complex(mesh, primal)}) {
    param::Atlas atlas(mesh, c, "test", false);
    const param::EdgeWeights weights = param::harmonic_weights(mesh);
    param::ParamSolver solver;
    solver.solve(atlas, weights);
    int rotated = 0;
    double worst = 0;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      if (atlas.is_node_vertex(v)) continue;
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (int h : mesh.outgoing_halfedges(v)) {
        const int j = mesh.head(h);
        if (atlas.is_node_vertex(j)) {
          mean += weights.weight[h] * atlas.node_point(h);
        } else {
          const param::Transition T = atlas.transition(h);
          rotated += T.rotation % 4 != 0;
          mean += weights.weight[h] * T.apply(atlas.uv(j));
        }
      }
      worst = std::max(worst, (atlas.uv(v) - mean).norm());
    }
    CHECK(rotated > 0);  // the real and complex forms differ only where charts turn
    CHECK(worst < 1e-9);
    // The pattern is the mesh's whatever the complex: the second solve reuses
    // the analysis, and so does another solver's first (ssq-select's candidates).
    solver.solve(atlas, weights);
    CHECK(solver.last_reused_pattern());
    param::ParamSolver another;
    another.solve(atlas, weights);
    CHECK(another.last_reused_pattern());
  }
}

TEST_CASE("a regular torus complex parameterizes without distortion of orientation", "[param]") {
  const auto mesh = mesh::make_torus(40, 40);
  const auto complex = test::torus_grid_complex(mesh, 40, 10);
  const auto result = param::relax(mesh, complex);
  CHECK(result.distortion.flipped == 0);
  CHECK(result.merged_edges == 0);
  CHECK(result.distortion.mean < 3.0);  // the inner ring's patches are far from square
  // Every regular vertex lies in its own patch's square.
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (!result.atlas->is_node_vertex(v)) CHECK(param::in_unit_square(result.atlas->uv(v), 1e-9));
}

TEST_CASE("merged paths are gone after relaxation and the charts are bijective", "[param]") {
  const auto mesh = mesh::make_torus(40, 40);
  const auto complex = test::torus_grid_complex(mesh, 40, 10, true);
  // The input really has merged paths: two arcs share the first two edges.
  std::vector<std::vector<int>> input_paths;
  for (const auto& a : complex.arcs) input_paths.push_back(a.path);
  REQUIRE(param::count_merged_edges(mesh, input_paths) == 2);
  const auto result = param::relax(mesh, complex);
  CHECK(result.merged_edges == 0);
  CHECK(result.distortion.flipped == 0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (!result.atlas->is_node_vertex(v)) CHECK(param::in_unit_square(result.atlas->uv(v), 1e-9));
}

TEST_CASE("refinement by anti-cancellation: kept only when it improves, logged and valid", "[param]") {
  // Relaxation alone leaves merged paths and folds on these complexes of a
  // genus-2 surface (on a sphere it needs no refinement).
  int refined = 0;
  {
    const auto mesh = mesh::make_genus_surface(2, 10);
    const auto vectors = test::low_eigenvectors(mesh, 24);
    for (int column : {17, 23}) {
      const auto primal = morse::morse_smale_complex(mesh, test::column(vectors, column));
      for (const auto& c : {primal, complex::quasi_dual_complex(mesh, primal)}) {
        param::RelaxOptions plain;
        plain.max_refinements = 0;
        const auto without = param::relax(mesh, c, plain);
        const auto with = param::relax(mesh, c);
        CHECK(without.refinements == 0);
        // Never worse than relaxing the input complex alone (as relaxed, before the untangling).
        CHECK(std::make_tuple(with.relaxed_distortion.flipped, with.merged_edges) <=
              std::make_tuple(without.relaxed_distortion.flipped, without.merged_edges));
        CHECK(with.distortion.flipped <= with.relaxed_distortion.flipped);
        // Each kept refinement added one extremum (and a saddle in the primal) and is in the log.
        const bool primal_kind = c.kind == complex::ComplexKind::Primal;
        CHECK(with.relaxed.nodes.size() == c.nodes.size() + (primal_kind ? 2 : 1) * with.refinements);
        int logged = 0;
        for (const auto& record : with.iterations) logged += record.refinements;
        CHECK(logged == with.refinements);
        CHECK_NOTHROW(complex::validate_complex(mesh, with.relaxed, "relaxed"));
        refined += with.refinements;
      }
    }
  }
  CHECK(refined > 0);
}
