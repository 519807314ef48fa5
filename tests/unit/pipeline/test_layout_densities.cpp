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
