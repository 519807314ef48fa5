// Complex selection (§5.4): ranking by distortion after one relaxation step,
// complexes with valence-2 nodes after all others.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "morse/morse_fixtures.h"
#include "remesh/remesh_relaxed.h"
#include "ssq/complex/quasi_dual.h"
#include "ssq/mesh/generate.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/quality/quad_quality.h"
#include "ssq/select/select_complex.h"
#include "ssq/util/errors.h"

using namespace ssq;

namespace {

bool has_valence_two_node(const complex::Complex& c) {
  for (int valence : c.node_valences())
    if (valence < 3) return true;
  return false;
}

// An icosphere with distinct axes: no degenerate eigenspaces, so the
// candidates do not depend on the BLAS.
mesh::TriMesh ellipsoid_of_axes(double x, double y, double z) {
  const mesh::TriMesh sphere = mesh::make_icosphere(3);
  mesh::Vertices V = sphere.V();
  V.col(0) *= x;
  V.col(1) *= y;
  V.col(2) *= z;
  return mesh::TriMesh(V, sphere.F());
}

// Eigenvectors 4 to 15: from the second harmonics on, all have saddles.
select::SelectOptions second_harmonics_on() {
  select::SelectOptions options;
  for (int i = 4; i < 16; ++i) options.vectors.push_back(i);
  options.threads = 2;
  return options;
}

}  // namespace

TEST_CASE("complexes with a valence-2 node rank after every other relaxed one", "[select]") {
  const mesh::TriMesh ellipsoid = ellipsoid_of_axes(1.0, 0.9, 0.8);
  const spectral::EigenFile eigs = test::smallest_eigen_file(ellipsoid, 16);
  const select::SelectOptions options = second_harmonics_on();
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

TEST_CASE("gradient alignment: a linear function's gradient follows its direction exactly", "[select]") {
  // f = z restricted to the vertices interpolates z exactly on each flat
  // triangle: its gradient there is e_z projected onto the triangle's plane,
  // the very direction alignment compares it with.
  const mesh::TriMesh sphere = mesh::make_icosphere(3);
  const Eigen::VectorXd z = sphere.V().col(2);
  const Eigen::MatrixX3d up = Eigen::RowVector3d(0, 0, 1);
  REQUIRE(select::gradient_alignment(sphere, z, up) == Approx(1).epsilon(1e-12));

  // Per vertex: the same direction everywhere gives the same figure, and a
  // line field's signs do not matter.
  Eigen::MatrixX3d field = up.replicate(sphere.num_vertices(), 1);
  REQUIRE(select::gradient_alignment(sphere, z, field) == Approx(1).epsilon(1e-12));
  for (int v = 0; v < field.rows(); v += 3) field.row(v) *= -2.5;
  REQUIRE(select::gradient_alignment(sphere, z, field) == Approx(1).epsilon(1e-12));

  // Round the z axis (parallels), across the gradient (meridians): nearly 0.
  Eigen::MatrixX3d parallels(sphere.num_vertices(), 3);
  for (int v = 0; v < sphere.num_vertices(); ++v)
    parallels.row(v) = Eigen::RowVector3d(-sphere.V()(v, 1), sphere.V()(v, 0), 0);
  const double across = select::gradient_alignment(sphere, z, parallels);
  CHECK(across < 0.05);

  // A direction field with no preference anywhere counts nothing; one of the wrong size is refused.
  REQUIRE(select::gradient_alignment(sphere, z, Eigen::MatrixX3d::Zero(sphere.num_vertices(), 3)) == 0);
  REQUIRE_THROWS_AS(select::gradient_alignment(sphere, z, Eigen::MatrixX3d::Zero(5, 3)), InputError);

  // f = x against e_x equally, and against e_z about as an isotropic surface
  // predicts: the mean |cos| of two tangent directions is not 1.
  const Eigen::VectorXd x = sphere.V().col(0);
  REQUIRE(select::gradient_alignment(sphere, x, Eigen::RowVector3d(1, 0, 0)) == Approx(1).epsilon(1e-12));
  const double oblique = select::gradient_alignment(sphere, x, up);
  CHECK(oblique > 0.1);
  CHECK(oblique < 0.9);
}

TEST_CASE("with a direction, the ranking prefers the aligned among candidates near the best distortion", "[select]") {
  const mesh::TriMesh ellipsoid = ellipsoid_of_axes(2.0, 0.9, 1.0);
  const spectral::EigenFile eigs = test::smallest_eigen_file(ellipsoid, 16);
  const select::SelectOptions plain = second_harmonics_on();
  const select::Candidate unaligned_winner = select::select_complex(ellipsoid, eigs, "ellipsoid eigs", plain).ranking.front();
  auto valence_two = [&](const select::Candidate& c) {
    const complex::Complex primal = morse::morse_smale_complex(ellipsoid, test::column(eigs.vectors, c.vector));
    return has_valence_two_node(c.kind == complex::ComplexKind::Dual ? complex::quasi_dual_complex(ellipsoid, primal)
                                                                      : primal);
  };

  for (const Eigen::RowVector3d& direction : {Eigen::RowVector3d(1, 0, 0), Eigen::RowVector3d(0, 0, 1)}) {
    INFO("direction " << direction);
    select::SelectOptions aligned = plain;
    aligned.align = Eigen::MatrixX3d(direction);
    const select::Selection selection = select::select_complex(ellipsoid, eigs, "ellipsoid eigs", aligned);
    double best = std::numeric_limits<double>::infinity();
    for (const select::Candidate& c : selection.ranking)
      if (c.relaxed) best = std::min(best, c.distortion);
    // Relaxed complexes free of valence-2 nodes first (as without a
    // direction); within each group, those within the slack of the best
    // distortion first, by alignment, then the others by distortion.
    bool seen_valence_two = false, seen_outside = false;
    double last_alignment = 2;
    int near = 0;
    for (const select::Candidate& c : selection.ranking) {
      REQUIRE(c.alignment >= 0);
      REQUIRE(c.alignment <= 1);
      if (!c.relaxed) continue;
      INFO("vector " << c.vector << (c.kind == complex::ComplexKind::Dual ? " dual" : " primal"));
      const bool low = valence_two(c);
      REQUIRE((!seen_valence_two || low));
      if (low != seen_valence_two) seen_outside = false, last_alignment = 2;
      seen_valence_two = seen_valence_two || low;
      const bool inside = c.distortion <= aligned.align_distortion_slack * best;
      REQUIRE((inside ? !seen_outside : true));
      if (!inside) {
        seen_outside = true;
        continue;
      }
      REQUIRE(c.alignment <= last_alignment);
      last_alignment = c.alignment;
      ++near;
    }
    REQUIRE(near >= 2);  // the direction had a choice to make
    // The least distorted complex (the winner without a direction) is near,
    // so the winner follows the direction at least as well.
    if (unaligned_winner.distortion == best && !valence_two(unaligned_winner)) {
      const double followed = select::gradient_alignment(
          ellipsoid, Eigen::VectorXd(eigs.vectors.col(unaligned_winner.vector)), *aligned.align);
      REQUIRE(selection.ranking.front().alignment >= followed);
    }
  }
}
