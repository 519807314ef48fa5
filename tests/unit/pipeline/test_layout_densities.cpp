#include <catch2/catch.hpp>

#include "ssq/pipeline/quadrangulate.h"

using ssq::pipeline::layout_densities;

TEST_CASE("layouts of smaller patches: d shrinks by 0.62 each time, down to 2", "[pipeline]") {
  CHECK(layout_densities(8, 2) == std::vector<int>{8, 5, 3});
  CHECK(layout_densities(8, 4) == std::vector<int>{8, 5, 3, 2});  // not below 2
  CHECK(layout_densities(8, 0) == std::vector<int>{8});
  CHECK(layout_densities(12, 2) == std::vector<int>{12, 7, 4});
  CHECK(layout_densities(3, 2) == std::vector<int>{3, 2});
  CHECK(layout_densities(2, 2) == std::vector<int>{2});
  // Each layout has at least twice the patches of the one before (d² at least halves).
  const std::vector<int> d = layout_densities(64, 4);
  for (std::size_t i = 1; i < d.size(); ++i) CHECK(2 * d[i] * d[i] <= d[i - 1] * d[i - 1]);
}

TEST_CASE("layouts between the chosen one and its neighbours: geometric means, the smaller d first", "[pipeline]") {
  using ssq::pipeline::in_between_densities;
  CHECK(in_between_densities({8, 5, 3}, 3) == std::vector<int>{4});
  CHECK(in_between_densities({8, 5, 3}, 5) == std::vector<int>{4, 6});
  CHECK(in_between_densities({8, 5, 3}, 8) == std::vector<int>{6});
  CHECK(in_between_densities({8, 5, 3, 4}, 3).empty());  // 4 already searched
  CHECK(in_between_densities({3, 2}, 3).empty());        // sqrt(6) rounds to 2
  CHECK(in_between_densities({8}, 8).empty());
  CHECK(in_between_densities({8, 5}, 3).empty());  // not a searched layout
  // Each lies strictly between the chosen d and a neighbour.
  for (const int d : in_between_densities({12, 7, 4}, 7)) CHECK((d > 4 && d < 12 && d != 7));
}
