#include <catch2/catch.hpp>

#include "morse/morse_fixtures.h"
#include "ssq/mesh/generate.h"
#include "ssq/select/band.h"
#include "ssq/util/errors.h"

using namespace ssq;

TEST_CASE("band rows obey the Euler relation and grow with frequency", "[select]") {
  for (const auto& m : {mesh::make_icosphere(3), mesh::make_genus_surface(2, 4)}) {
    const auto eigs = test::smallest_eigen_file(m, 31);
    const auto table = select::band_table(m, eigs, "test", 1.0);
    REQUIRE(table.rows.size() == 30);
    for (const auto& row : table.rows) {
      CHECK(row.counts.min + row.counts.max - row.counts.saddle == m.euler_characteristic());
      CHECK(row.primal_patches == 2 * row.counts.saddle);
      CHECK(row.mass_adjusted_eigenvalue == row.eigenvalue);
    }
    // Courant/Weyl: the last rows have clearly more critical points than the first.
    CHECK(table.rows.back().critical_points > 2 * table.rows.front().critical_points);
    const auto& chosen = select::choose_band(table, 40, false);
    for (const auto& row : table.rows) CHECK(std::abs(row.primal_patches - 40) >= std::abs(chosen.primal_patches - 40));
    // Built on 3 threads, the same rows in the same order.
    const auto parallel = select::band_table(m, eigs, "test", 1.0, 1, {}, 3);
    REQUIRE(parallel.rows.size() == table.rows.size());
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      CHECK(parallel.rows[i].index == table.rows[i].index);
      CHECK(parallel.rows[i].critical_points == table.rows[i].critical_points);
      CHECK(parallel.rows[i].threshold == table.rows[i].threshold);
    }
  }
}

TEST_CASE("an eigen file of another mesh is refused from any thread", "[select]") {
  const auto m = mesh::make_icosphere(3);
  const auto eigs = test::smallest_eigen_file(mesh::make_icosphere(2), 9);
  CHECK_THROWS_AS(select::band_table(m, eigs, "test", 1.0, 1, {}, 3), InputError);
}

TEST_CASE("standard-problem eigenvalues are mass-adjusted by the vertex fraction", "[select]") {
  const auto m = mesh::make_icosphere(2);
  auto eigs = test::smallest_eigen_file(m, 5);
  eigs.problem = "standard";
  const auto table = select::band_table(m, eigs, "test", 0.25);
  for (const auto& row : table.rows) CHECK(row.mass_adjusted_eigenvalue == Approx(0.25 * row.eigenvalue));
}

TEST_CASE("on a genus-3 surface the target is raised to complexes of balanced valence", "[select]") {
  const auto m = mesh::make_genus_surface(3, 6);
  const int chi = m.euler_characteristic();
  REQUIRE(chi == -4);
  // A small face target: 1800 quads at 8 × 8 per patch would be 28 patches.
  const int faces = 1800;
  const int target = select::target_patches(faces, 8, chi, false);
  CHECK(target == 72);  // 2S with S = −9χ saddles
  CHECK(select::target_patches(faces, 8, 2, false) == 28);  // genus 0: faces / d²
  CHECK(select::target_patches(faces, 8, chi, true) == 36);
  CHECK(select::target_patches(500, 8, chi, false) == 20);  // capped at 5 × 5 quads per patch
  // The chosen complex's extrema have a mean valence 4S/(#min + #max) near
  // 4.5, where the plain target's complex has far more.
  const auto eigs = test::smallest_eigen_file(m, 61);
  const auto table = select::band_table(m, eigs, "test", 1.0);
  auto mean_extremum_valence = [](const select::BandRow& r) {
    return 4.0 * r.counts.saddle / (r.counts.min + r.counts.max);
  };
  const auto& balanced = select::choose_band(table, target, false);
  const auto& plain = select::choose_band(table, 28, false);
  CHECK(mean_extremum_valence(balanced) <= 4.5 * 1.15);
  CHECK(mean_extremum_valence(plain) > mean_extremum_valence(balanced));
}
