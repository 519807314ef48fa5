// Complex selection (§5.4): ranking by distortion after one relaxation step,
// complexes with valence-2 nodes after all others.
#include <algorithm>
#include <catch2/catch.hpp>

#include "morse/morse_fixtures.h"
#include "ssq/complex/quasi_dual.h"
#include "ssq/mesh/generate.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/select/select_complex.h"

using namespace ssq;

namespace {

bool has_valence_two_node(const complex::Complex& c) {
  for (int valence : c.node_valences())
    if (valence < 3) return true;
  return false;
}

}  // namespace

TEST_CASE("complexes with a valence-2 node rank after every other relaxed one", "[select]") {
  // Distinct axes: no degenerate eigenspaces, so the candidates do not depend on the BLAS.
  mesh::TriMesh sphere = mesh::make_icosphere(3);
  mesh::Vertices V = sphere.V();
  V.col(1) *= 0.9;
  V.col(2) *= 0.8;
  const mesh::TriMesh ellipsoid(V, sphere.F());
  const spectral::EigenFile eigs = test::smallest_eigen_file(ellipsoid, 16);

  select::SelectOptions options;
  for (int i = 4; i < 16; ++i) options.vectors.push_back(i);  // from the second harmonics on: all have saddles
  options.threads = 2;
  const select::Selection selection = select::select_complex(ellipsoid, eigs, "ellipsoid eigs", options);

  int with_valence_two = 0, without = 0;
  bool seen_valence_two = false;
  double last_distortion = 0;
  for (const select::Candidate& c : selection.ranking) {
    if (!c.relaxed) continue;
    INFO("vector " << c.vector << (c.kind == complex::ComplexKind::Dual ? " dual" : " primal"));
    const complex::Complex primal = morse::morse_smale_complex(ellipsoid, test::column(eigs.vectors, c.vector));
    const bool low = has_valence_two_node(c.kind == complex::ComplexKind::Dual
                                              ? complex::quasi_dual_complex(ellipsoid, primal)
                                              : primal);
    REQUIRE((!seen_valence_two || low));  // nothing free of them after the first one with one
    if (low != seen_valence_two) last_distortion = 0;
    REQUIRE(c.distortion >= last_distortion);  // by distortion within each group
    last_distortion = c.distortion;
    seen_valence_two = seen_valence_two || low;
    ++(low ? with_valence_two : without);
  }
  REQUIRE(with_valence_two > 0);  // the second harmonics: four extrema of valence 2
  REQUIRE(without > 0);
  REQUIRE_FALSE(has_valence_two_node(selection.winner));
}

TEST_CASE("with a patch target, primal and quasi-dual complexes share the places to relax", "[select]") {
  // The quasi-dual has half the patches of its primal: by closeness to the
  // target alone, every place would go to primal complexes.
  const mesh::TriMesh torus = mesh::make_torus(40, 40);
  const spectral::EigenFile eigs = test::smallest_eigen_file(torus, 34);
  select::SelectOptions options;
  for (int i = 20; i < 34; ++i) options.vectors.push_back(i);
  options.threads = 2;
  options.max_candidates = 4;
  int largest_primal = 0;
  for (int i : options.vectors)
    largest_primal = std::max(largest_primal, static_cast<int>(morse::morse_smale_complex(torus, test::column(eigs.vectors, i))
                                                                   .patches.size()));
  options.target_patches = largest_primal;
  const select::Selection selection = select::select_complex(torus, eigs, "torus eigs", options);
  int primal = 0, dual = 0;
  for (const select::Candidate& c : selection.ranking)
    if (c.relaxed) ++(c.kind == complex::ComplexKind::Dual ? dual : primal);
  REQUIRE(primal == 2);
  REQUIRE(dual == 2);
}
