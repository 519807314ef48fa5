// Complex selection (§5.4): ranking by distortion after one relaxation step,
// complexes with valence-2 nodes after all others.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "morse/morse_fixtures.h"
#include "remesh/remesh_relaxed.h"
#include "ssq/complex/quasi_dual.h"
#include "ssq/mesh/generate.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/quality/quad_quality.h"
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

TEST_CASE("on a torus of revolution, rotated copies do not crowd out the well-shaped layout", "[select]") {
  // R / r = 5: the lowest pairs are cos kθ, sin kθ (constant round the tube)
  // and g(φ) cos kθ, g(φ) sin kθ; each pair's complexes are the same layout
  // turned about the axis. With copies taking places, the places went to
  // sheared layouts (the winner's quads had an angle σ of 41°); the quasi-dual
  // of a tube mode with four extrema round the ring has rectangular patches.
  const mesh::TriMesh exact = mesh::make_torus(60, 30, 1.0, 0.2);
  // The same with noise of 0.3 % of its tube radius: each pair is split by
  // about 0.2 %, a tenth of its gap to the next.
  mesh::Vertices noisy = exact.V();
  for (int v = 0; v < noisy.rows(); ++v)
    for (int k = 0; k < 3; ++k) noisy(v, k) += 6e-4 * std::sin(12.9898 * v + 78.233 * k);
  const bool with_noise = GENERATE(false, true);
  const mesh::TriMesh torus = with_noise ? mesh::TriMesh(noisy, exact.F()) : exact;
  INFO((with_noise ? "with noise" : "exact"));
  const spectral::EigenFile eigs = test::smallest_eigen_file(torus, 21);
  select::SelectOptions options;
  for (int i = 1; i <= 20; ++i) options.vectors.push_back(i);
  options.threads = 2;
  options.target_patches = 17;
  const select::Selection selection = select::select_complex(torus, eigs, "torus eigs", options);
  std::vector<select::Candidate> relaxed;
  for (const select::Candidate& c : selection.ranking)
    if (c.relaxed) relaxed.push_back(c);
  REQUIRE(relaxed.size() == 8);
  for (std::size_t i = 0; i < relaxed.size(); ++i)
    for (std::size_t j = i + 1; j < relaxed.size(); ++j) {
      INFO("vectors " << relaxed[i].vector << " and " << relaxed[j].vector);
      const bool same_kind = relaxed[i].kind == relaxed[j].kind;
      const bool same_layout = relaxed[i].patches == relaxed[j].patches && relaxed[i].nodes == relaxed[j].nodes;
      const bool same_value = std::abs(relaxed[i].eigenvalue - relaxed[j].eigenvalue) <= 0.01 * relaxed[i].eigenvalue;
      CHECK_FALSE((same_kind && same_layout && same_value));
    }

  const param::RelaxResult winner = param::relax(torus, selection.winner);
  const remesh::RemeshResult quads = test::remesh_relaxed(torus, winner, 8);
  const quality::QualityReport report = quality::measure_quality(torus, quads.quads);
  INFO("winner: vector " << selection.ranking.front().vector << ", angle sigma " << report.angle_sigma);
  REQUIRE(report.valid());
  REQUIRE(report.extraordinary_vertices == 0);
  CHECK(report.angle_sigma < 10);
}
