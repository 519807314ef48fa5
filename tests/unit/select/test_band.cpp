#include <catch2/catch.hpp>

#include "morse/morse_fixtures.h"
#include "ssq/mesh/generate.h"
#include "ssq/select/band.h"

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
  }
}

TEST_CASE("standard-problem eigenvalues are mass-adjusted by the vertex fraction", "[select]") {
  const auto m = mesh::make_icosphere(2);
  auto eigs = test::smallest_eigen_file(m, 5);
  eigs.problem = "standard";
  const auto table = select::band_table(m, eigs, "test", 0.25);
  for (const auto& row : table.rows) CHECK(row.mass_adjusted_eigenvalue == Approx(0.25 * row.eigenvalue));
}
