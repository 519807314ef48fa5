#include <catch2/catch.hpp>

#include "ssq/util/inscribed_disc.h"

using namespace ssq;

namespace {

std::vector<util::HalfPlane> box(double x0, double x1, double y0, double y1) {
  return {{{1, 0}, -x0}, {{-1, 0}, x1}, {{0, 1}, -y0}, {{0, -1}, y1}};
}

}  // namespace

TEST_CASE("the largest inscribed disc of a square, a triangle and an empty intersection", "[util]") {
  // A 2 × 1 box: radius 1/2, centred on the short axis (any x in [0.5, 1.5]).
  const auto rectangle = util::largest_inscribed_disc(box(0, 2, 0, 1));
  REQUIRE(rectangle);
  CHECK(rectangle->radius == Approx(0.5));
  CHECK(rectangle->centre.y() == Approx(0.5));
  CHECK(rectangle->centre.x() >= 0.5 - 1e-12);
  CHECK(rectangle->centre.x() <= 1.5 + 1e-12);
  // The right triangle (0,0), (1,0), (0,1): inradius (2 − √2)/2 at (r, r).
  std::vector<util::HalfPlane> triangle = {{{1, 0}, 0}, {{0, 1}, 0}};
  triangle.push_back(*util::half_plane({-1, -1}, 1));
  const auto incircle = util::largest_inscribed_disc(triangle);
  REQUIRE(incircle);
  const double r = (2 - std::sqrt(2.0)) / 2;
  CHECK(incircle->radius == Approx(r));
  CHECK((incircle->centre - Eigen::Vector2d(r, r)).norm() < 1e-12);
  // x ≥ 1 and x ≤ 0 in a box of y: no common point; the best place is half way, 1/2 outside both.
  std::vector<util::HalfPlane> apart = {{{1, 0}, -1}, {{-1, 0}, 0}, {{0, 1}, 0}, {{0, -1}, 10}};
  const auto between = util::largest_inscribed_disc(apart);
  REQUIRE(between);
  CHECK(between->radius == Approx(-0.5));
  CHECK(between->centre.x() == Approx(0.5));
}

TEST_CASE("the largest inscribed disc is refused when it is unbounded or undefined", "[util]") {
  // A wedge opening to the right: every point further right is further from both lines.
  CHECK_FALSE(util::largest_inscribed_disc({*util::half_plane({1, 1}, 0), *util::half_plane({1, -1}, 0),
                                            *util::half_plane({1, 0}, 0)}));
  // Parallel lines only.
  CHECK_FALSE(util::largest_inscribed_disc({{{1, 0}, 0}, {{-1, 0}, 1}, {{1, 0}, 2}}));
  CHECK_FALSE(util::largest_inscribed_disc({{{1, 0}, 0}, {{-1, 0}, 1}}));
  CHECK_FALSE(util::half_plane({0, 0}, 1));
}
